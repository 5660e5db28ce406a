#include "core/planning/face_travel.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/constraints/stability.h"
#include "core/model/configuration.h"
#include "core/planning/path_check.h"
#include "test_util.h"

namespace glissade::planning {
namespace {

// hrp2c crossing `length` of floor sideways (yaw pi/2 while it moves along x), its
// configurations 5 cm apart and projected onto the stability manifold; `extra` adds obstacles.
struct Sideways {
  Sideways(const std::string& name, double length, const std::string& extra = "") {
    const std::string end = std::to_string(length);
    const std::string dir = test::tempDir(name);
    scene = scene::loadScene(test::writeFile(
        dir + "/floor.yaml", "robot: " + test::robotProfile() +
                                 "\nstart: {base: [0, 0, 1.5707963]}\n"
                                 "goal: {base: [" +
                                 end + ", 0, 1.5707963]}\n" + "planner: {bounds: [-0.5, -1, " +
                                 std::to_string(length + 0.5) + ", 1]}\n" + extra));
    cm = std::make_unique<collision::CollisionModel>(scene.robot, scene.obstacles);
    const model::RobotModel& m = *scene.robot;
    mf = std::make_unique<Manifold>(
        *cm, std::vector<constraints::Level>{
                 {constraints::staticStability(m, scene.start_configuration), true}});
    const int n = static_cast<int>(std::lround(length / 0.05));
    for (int i = 0; i <= n; ++i) {
      Eigen::VectorXd q = m.halfSittingAt(0.05 * i, 0, M_PI / 2);
      EXPECT_TRUE(mf->project(q));
      path.configurations.push_back(q);
    }
    path.configurations.front() = scene.start_configuration;
    path.configurations.back() = m.halfSittingAt(length, 0, M_PI / 2);
    EXPECT_TRUE(mf->project(path.configurations.back()));
  }
  double yawAt(double x) const {  // of the configuration nearest x
    return model::baseYaw(path.configurations[static_cast<size_t>(std::lround(x / 0.05))]);
  }
  // Largest yaw change between neighbours over the base's travel between them (rad/m).
  double largestTurnRate() const {
    double rate = 0;
    for (size_t k = 1; k < path.size(); ++k) {
      const auto &a = path.configurations[k - 1], &b = path.configurations[k];
      const double turn = std::remainder(model::baseYaw(b) - model::baseYaw(a), 2 * M_PI);
      rate = std::max(rate, std::abs(turn) / (b.head<2>() - a.head<2>()).norm());
    }
    return rate;
  }
  PathCheck check() {
    computeParameter(*scene.robot, path);
    return checkSlidingPath(scene, *cm, path);
  }
  scene::Scene scene;
  std::unique_ptr<collision::CollisionModel> cm;
  std::unique_ptr<Manifold> mf;
  SlidingPath path;
};

// On an open floor the middle turns to face +x; the ends stay; the path stays stable and
// collision-free under the independent check; the quarter turn at each end ramps in at no more
// than turn_rate over the base's way (1.05 m of it).
TEST(FaceTravel, TurnsASidewaysPathToFaceItsWay) {
  Sideways p("face_open", 3.2);
  const auto before = p.path.configurations;
  ASSERT_TRUE(p.check().ok);
  const int turned = faceTravel(*p.mf, p.path.configurations, {}, Termination(INFINITY));
  EXPECT_GT(turned, 50);
  EXPECT_EQ(p.path.configurations.front(), before.front());
  EXPECT_EQ(p.path.configurations.back(), before.back());
  for (double x : {1.2, 1.6, 2.0}) EXPECT_NEAR(p.yawAt(x), 0.0, 0.02) << "x " << x;
  EXPECT_GT(p.yawAt(0.5), 0.5);  // still ramping in
  EXPECT_LE(p.largestTurnRate(), FaceTravelOptions{}.turn_rate + 1e-6);
  const PathCheck c = p.check();
  EXPECT_TRUE(c.ok) << c.violation;
  EXPECT_LE(c.max_residual, 1e-4);
  for (size_t k = 1; k < p.path.size(); ++k) {  // nothing but the yaw changes
    EXPECT_NEAR(p.path.configurations[k][0], before[k][0], 1e-12);
    EXPECT_EQ(p.path.configurations[k].tail(p.scene.robot->nq - 7),
              before[k].tail(p.scene.robot->nq - 7));
  }
}

// A post at shoulder height beside the middle of the way: turned to face +x there, the robot's
// shoulders (0.59 m across) would reach it, so the robot stays sideways beside it and comes no
// closer to it than it was or than room; away from it, it turns.
TEST(FaceTravel, StaysSidewaysWhereTurningWouldApproachAnObstacle) {
  Sideways p(
      "face_post", 4.8,
      "environment:\n  - {name: post, box: [0.2, 0.1, 1.8], pose: {xyz: [2.4, 0.32, 0.9]}}\n");
  const double before = test::obstacleClearance(*p.cm, p.path.configurations);
  ASSERT_GT(before, 0.08);
  ASSERT_TRUE(p.check().ok);
  faceTravel(*p.mf, p.path.configurations, {}, Termination(INFINITY));
  EXPECT_GT(p.yawAt(2.4), 1.2);
  auto least = [&](double from, double to) {
    double y = INFINITY;
    for (double x = from; x <= to; x += 0.05) y = std::min(y, std::abs(p.yawAt(x)));
    return y;
  };
  EXPECT_LT(least(0.6, 1.6), 0.3);
  EXPECT_LT(least(3.2, 4.2), 0.3);
  EXPECT_LE(p.largestTurnRate(), FaceTravelOptions{}.turn_rate + 1e-6);
  EXPECT_GE(test::obstacleClearance(*p.cm, p.path.configurations),
            std::min(FaceTravelOptions{}.room, before) - 1e-9);
  const PathCheck c = p.check();
  EXPECT_TRUE(c.ok) << c.violation;
}

// Disabled, or a path too short to have a middle: unchanged.
TEST(FaceTravel, LeavesThePathAloneWhenDisabled) {
  Sideways p("face_off", 1.0);
  const auto before = p.path.configurations;
  FaceTravelOptions o;
  o.enabled = false;
  EXPECT_EQ(faceTravel(*p.mf, p.path.configurations, o, Termination(INFINITY)), 0);
  EXPECT_EQ(p.path.configurations, before);
  std::vector<Eigen::VectorXd> two(before.begin(), before.begin() + 2);
  EXPECT_EQ(faceTravel(*p.mf, two, {}, Termination(INFINITY)), 0);
}

}  // namespace
}  // namespace glissade::planning
