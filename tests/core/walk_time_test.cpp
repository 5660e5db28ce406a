// The walking-time cost of stage 1 (walk_time.h) and the hand goals it orders.
#include <gtest/gtest.h>

#include <cmath>

#include "core/constraints/stability.h"
#include "core/model/configuration.h"
#include "core/planning/goals.h"
#include "core/planning/walk_time.h"
#include "test_util.h"

namespace glissade::planning {
namespace {

model::Gait gait() {
  model::Gait g;
  g.single_support = 0.75;
  g.double_support = 0.1;
  g.step_x = {-0.1, 0.2};
  g.step_y = {-0.25, -0.13};
  g.step_yaw = {-0.785, 0.1};
  return g;
}

Eigen::VectorXd pose(double x, double y, double yaw) {
  Eigen::VectorXd q = Eigen::VectorXd::Zero(8);
  q[6] = 1;  // identity quaternion (x, y, z, w)
  return model::withBasePose(q, x, y, yaw);
}

TEST(WalkTime, ForwardIsCheapestSidewaysAndBackwardDearerTurnsAtTheYawRate) {
  const WalkRates r = walkRates(gait());
  EXPECT_NEAR(r.forward, 0.2 / 0.85, 1e-12);
  EXPECT_NEAR(r.backward, 0.1 / 0.85, 1e-12);
  const double ahead = walkTime(r, pose(0, 0, 0), pose(1, 0, 0));
  const double aside = walkTime(r, pose(0, 0, 0), pose(0, 1, 0));
  const double back = walkTime(r, pose(0, 0, 0), pose(-1, 0, 0));
  EXPECT_NEAR(ahead, 0.85 / 0.2, 1e-9);
  EXPECT_GT(aside, 2 * ahead);
  EXPECT_NEAR(back, 2 * ahead, 1e-9);
  // Facing +y, a step along +y is forward.
  EXPECT_NEAR(walkTime(r, pose(0, 0, M_PI / 2), pose(0, 1, M_PI / 2)), ahead, 1e-9);
  EXPECT_NEAR(walkTime(r, pose(0, 0, 0), pose(0, 0, 1)), 1 / r.turn, 1e-9);
  // A path sums its segments.
  EXPECT_NEAR(walkTime(r, {pose(0, 0, 0), pose(0.5, 0, 0), pose(1, 0, 0)}), ahead, 1e-9);
}

// The feet land on the path: a step turning its foot toward the other turns it at most 0.1 rad,
// so full strides (0.2 m) turn up to 0.5 rad a metre; past that the inward steps shorten, and on
// the spot a step pair turns the whole 0.885 rad span.
TEST(WalkTime, TurningWalksShortenTheInwardStepsPastTheirBound) {
  const WalkRates r = walkRates(gait());
  const double ahead = walkTime(r, pose(0, 0, 0), pose(1, 0, 0));
  EXPECT_NEAR(walkTime(r, pose(0, 0, -0.25), pose(1, 0, 0.25)), ahead, 1e-9);
  // 1 rad over 1 m: inward steps of 0.1 m, outward ones of 0.2 m.
  EXPECT_NEAR(walkTime(r, pose(0, 0, -0.5), pose(1, 0, 0.5)), 2 * 0.85 / 0.3, 1e-9);
  EXPECT_NEAR(r.turn, 0.885 / (2 * 0.85), 1e-12);
  // Continuous as the way shrinks to a turn on the spot.
  EXPECT_NEAR(walkTime(r, pose(0, 0, -0.5), pose(1e-6, 0, 0.5)), 1 / r.turn, 1e-6);
}

// As the crow flies: turn, walk, turn, unless a sidestep is quicker.
TEST(WalkTime, DirectWalkTurnsToFaceAFarGoalAndSidestepsANearOne) {
  const WalkRates r = walkRates(gait());
  const double far = directWalkTime(r, pose(0, 0, 0), pose(0, 3, 0));
  EXPECT_NEAR(far, M_PI / r.turn + 3 / r.forward, 1e-9);
  EXPECT_LT(far, walkTime(r, pose(0, 0, 0), pose(0, 3, 0)));
  const double near = directWalkTime(r, pose(0, 0, 0), pose(0, 0.1, 0));
  EXPECT_NEAR(near, walkTime(r, pose(0, 0, 0), pose(0, 0.1, 0)), 1e-9);
}

// Hand goals stand mostly on the start's side of the target, and come quickest first: a crate in
// the open, reachable from every side.
TEST(HandGoals, StandOnTheStartsSideAndComeInWalkingTimeOrder) {
  const std::string dir = test::tempDir("hand_goals");
  const std::string file =
      test::writeFile(dir + "/crate.yaml", "robot: " + test::robotProfile() + R"(
environment:
  - { name: crate, box: [0.4, 0.4, 0.7], pose: { xyz: [1.0, 0.0, 0.35] } }
start: { base: [-1.5, 0.0, 0.0] }
goal: { hand: right, position: [1.0, 0.0, 0.85] }
planner: { bounds: [-2.5, -2.5, 2.5, 2.5] }
)");
  scene::Scene sc = scene::loadScene(file);
  const collision::CollisionModel cm(sc.robot, sc.obstacles);
  Manifold mf(cm, {{constraints::staticStability(*sc.robot, sc.start_configuration), true}});
  const WalkRates r = walkRates(sc.walk);
  const Eigen::Vector2d target = sc.goal.position.head<2>();
  const Eigen::Vector2d toward = (sc.start_configuration.head<2>() - target).normalized();
  auto facing = [&](double share) {
    std::mt19937_64 rng(7);
    const GoalSet g =
        makeGoals(sc, sc.start_configuration, mf, 8, 400, 0.5, rng, Termination(INFINITY), share);
    EXPECT_TRUE(g.ok) << g.message;
    double sum = 0;
    for (size_t k = 0; k < g.configurations.size(); ++k) {
      sum += (g.configurations[k].head<2>() - target).normalized().dot(toward);
      if (k > 0) {
        EXPECT_LE(directWalkTime(r, sc.start_configuration, g.configurations[k - 1]),
                  directWalkTime(r, sc.start_configuration, g.configurations[k]));
      }
    }
    return sum / g.configurations.size();
  };
  EXPECT_GT(facing(0.8), facing(0.0) + 0.3);
}

}  // namespace
}  // namespace glissade::planning
