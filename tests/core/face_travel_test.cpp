#include "core/planning/face_travel.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/constraints/stability.h"
#include "core/model/configuration.h"
#include "core/planning/path_check.h"
#include "test_util.h"

namespace glissade::planning {
namespace {

// hrp2c crossing 2.4 m of floor sideways (yaw pi/2 while it moves along x), its configurations
// 5 cm apart and projected onto the stability manifold; `extra` adds obstacles to the scene.
struct Sideways {
  explicit Sideways(const std::string& name, const std::string& extra = "") {
    const std::string dir = test::tempDir(name);
    scene = scene::loadScene(
        test::writeFile(dir + "/floor.yaml", "robot: " + test::robotProfile() +
                                                 "\nstart: {base: [0, 0, 1.5707963]}\n"
                                                 "goal: {base: [2.4, 0, 1.5707963]}\n"
                                                 "planner: {bounds: [-0.5, -1, 3, 1]}\n" +
                                                 extra));
    cm = std::make_unique<collision::CollisionModel>(scene.robot, scene.obstacles);
    const model::RobotModel& m = *scene.robot;
    mf = std::make_unique<Manifold>(
        *cm, std::vector<constraints::Level>{
                 {constraints::staticStability(m, scene.start_configuration), true}});
    for (int i = 0; i <= 48; ++i) {
      Eigen::VectorXd q = m.halfSittingAt(0.05 * i, 0, M_PI / 2);
      EXPECT_TRUE(mf->project(q));
      path.configurations.push_back(q);
    }
    path.configurations.front() = scene.start_configuration;
    path.configurations.back() = m.halfSittingAt(2.4, 0, M_PI / 2);
    EXPECT_TRUE(mf->project(path.configurations.back()));
  }
  double yawAt(double x) const {  // of the configuration nearest x
    return model::baseYaw(path.configurations[static_cast<size_t>(std::lround(x / 0.05))]);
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

// On an open floor the whole middle turns to face +x; the ends stay; the path stays stable and
// collision-free under the independent check, and the quarter turn at each end is spread over
// the fade (0.3 m, six configurations): no step between neighbours above 0.4 rad.
TEST(FaceTravel, TurnsASidewaysPathToFaceItsWay) {
  Sideways p("face_open");
  const auto before = p.path.configurations;
  ASSERT_TRUE(p.check().ok);
  const int turned = faceTravel(*p.mf, p.path.configurations, {}, Termination(INFINITY));
  EXPECT_GT(turned, 30);
  EXPECT_EQ(p.path.configurations.front(), before.front());
  EXPECT_EQ(p.path.configurations.back(), before.back());
  for (double x : {0.8, 1.2, 1.6}) EXPECT_NEAR(p.yawAt(x), 0.0, 0.02) << "x " << x;
  const PathCheck c = p.check();
  EXPECT_TRUE(c.ok) << c.violation;
  EXPECT_LE(c.max_residual, 1e-4);
  for (size_t k = 1; k < p.path.size(); ++k) {
    const double step = std::remainder(
        model::baseYaw(p.path.configurations[k]) - model::baseYaw(p.path.configurations[k - 1]),
        2 * M_PI);
    EXPECT_LE(std::abs(step), 0.4) << "configuration " << k;
    // Nothing but the yaw changes.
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
      "face_post",
      "environment:\n  - {name: post, box: [0.2, 0.1, 1.8], pose: {xyz: [1.2, 0.32, 0.9]}}\n");
  const double before = test::obstacleClearance(*p.cm, p.path.configurations);
  ASSERT_GT(before, 0.08);
  ASSERT_TRUE(p.check().ok);
  faceTravel(*p.mf, p.path.configurations, {}, Termination(INFINITY));
  EXPECT_GT(p.yawAt(1.2), 1.2);
  EXPECT_LT(std::abs(p.yawAt(0.6)), 0.1);
  EXPECT_LT(std::abs(p.yawAt(1.9)), 0.1);
  EXPECT_GE(test::obstacleClearance(*p.cm, p.path.configurations),
            std::min(FaceTravelOptions{}.room, before) - 1e-9);
  const PathCheck c = p.check();
  EXPECT_TRUE(c.ok) << c.violation;
}

// Disabled, or a path too short to have a middle: unchanged.
TEST(FaceTravel, LeavesThePathAloneWhenDisabled) {
  Sideways p("face_off");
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
