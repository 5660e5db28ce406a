#include "core/walk/scene_replan.h"

#include <gtest/gtest.h>

#include <limits>

#include "core/walk/walk_check.h"
#include "test_util.h"

namespace glissade::walk {
namespace {

const planning::Termination stop(std::numeric_limits<double>::infinity());
// The repair gets a share of the scene's timeout, by the clock: on a loaded or sanitized machine
// the scene's 30 s left it too little, and the edit was planned whole. Tests check what the
// replan does, not how fast.
constexpr double kNoClock = 3600;

ScenePlan plan(const scene::Scene& s) {
  return planScene(s, collision::CollisionModel(s.robot, s.obstacles), true, stop);
}

// After a chair is moved, the plan is repaired, not planned whole, and the new walk is sound
// in the edited scene; in the unedited one, the old walk would not be.
TEST(SceneReplan, AChairMovedIsFollowedByARepairedWalkThatVerifies) {
  scene::Scene s = scene::loadScene(test::sourcePath("scenes/chairs.yaml"));
  s.planner.seed = 2;
  s.planner.timeout = kNoClock;
  const ScenePlan before = plan(s);
  ASSERT_TRUE(before.ok(true));
  for (auto& o : s.obstacles)
    if (o.name.find("chair_left") != std::string::npos)
      o.pose.pretranslate(Eigen::Vector3d(0, -0.1, 0));
  const collision::CollisionModel cm(s.robot, s.obstacles);
  EXPECT_FALSE(checkWalk(s, cm, before.walk->trajectory).ok);
  const Replan r = replanScene(s, cm, before, stop);
  ASSERT_TRUE(r.plan.ok(true)) << r.plan.sliding.message;
  EXPECT_TRUE(r.repaired);
  EXPECT_GT(r.replanned, 0);
  EXPECT_LE(r.path_seconds, r.walk_seconds);
  const WalkCheck check = checkWalk(s, cm, r.plan.walk->trajectory);
  EXPECT_TRUE(check.ok) << check.violation;
}

// A path repaired in its middle: its first three and last three configurations kept, the one
// between replaced by two (the stretch 0.4 longer).
TEST(SceneReplan, MapsAStrideProfileOntoARepairedPath) {
  auto path = [](std::vector<double> s) {
    planning::SlidingPath p;
    for (double x : s) p.configurations.push_back(Eigen::VectorXd::Constant(1, x));
    p.s = s;
    return p;
  };
  const planning::SlidingPath before = path({0, 1, 2, 3, 4, 5, 6});
  planning::SlidingPath after = path({0, 1, 2, 2.6, 3.3, 4.4, 5.4, 6.4});
  for (int k = 0; k < 3; ++k)  // shared to the end
    after.configurations[5 + k] = before.configurations[4 + k];
  const std::vector<StrideSpan> profile = {{0, 1.5, 1}, {1.5, 3, 0.5}, {3, 4.5, 0.25}, {4.5, 6, 1}};
  const std::vector<StrideSpan> mapped = mapProfile(profile, before, after);
  ASSERT_EQ(mapped.size(), 3u);
  EXPECT_EQ(mapped[0].b, 1.5);  // within the shared start
  // The spans over the replaced stretch become one, at the shortest strides.
  EXPECT_EQ(mapped[1].a, 1.5);
  EXPECT_NEAR(mapped[1].b, 4.9, 1e-12);
  EXPECT_EQ(mapped[1].scale, 0.25);
  EXPECT_NEAR(mapped[2].a, 4.9, 1e-12);  // moved with the shared end
  EXPECT_NEAR(mapped[2].b, 6.4, 1e-12);
  EXPECT_EQ(mapped[2].scale, 1);
  // Nothing shared: nothing to start from.
  EXPECT_TRUE(mapProfile(profile, before, path({0.5, 7})).empty());
}

// After an edit the walk before is walked again on the repaired path with its strides:
// certified, it is the walk, at a fraction of a cold stage 2's work.
TEST(SceneReplan, ASmallEditIsWalkedWithTheStridesOfTheWalkBefore) {
  scene::Scene s = scene::loadScene(test::sourcePath("scenes/cluttered.yaml"));
  s.planner.seed = 4;             // a walk Algorithm 1 cuts once
  s.planner.max_samples = 50000;  // by work, not the clock
  s.planner.timeout = kNoClock;
  const ScenePlan before = plan(s);
  ASSERT_TRUE(before.ok(true));
  ASSERT_GT(before.walk->cuts, 0);  // cold, the walk was cut to find its strides
  for (auto& o : s.obstacles)
    if (o.name == "box_left") o.pose.pretranslate(Eigen::Vector3d(0, -0.06, 0));
  const collision::CollisionModel cm(s.robot, s.obstacles);
  planning::Progress warm_work, cold_work;
  const Replan r = replanScene(
      s, cm, before,
      planning::Termination(std::numeric_limits<double>::infinity(), nullptr, &warm_work));
  ASSERT_TRUE(r.plan.ok(true)) << r.plan.sliding.message;
  ASSERT_GT(r.replanned, 0);  // the path changed where the box came closer
  EXPECT_TRUE(r.plan.walk->warm);
  EXPECT_TRUE(checkWalk(s, cm, r.plan.walk->trajectory).ok);
  const WalkPlan cold =
      planWalk(cm, r.plan.sliding.path, r.plan.sliding.start, s.walk, sceneWalkOptions(s, cm),
               planning::Termination(std::numeric_limits<double>::infinity(), nullptr, &cold_work));
  ASSERT_TRUE(cold.ok);
  EXPECT_LT(warm_work.samples.load(), cold_work.samples.load());
}

// An edit the path holds through keeps the walk before as it is, certified again in the
// edited scene; one it does not hold through walks anew.
TEST(SceneReplan, AWalkStillCertifiedAfterTheEditIsKept) {
  scene::Scene s = scene::loadScene(test::sourcePath("scenes/chairs.yaml"));
  s.planner.seed = 2;
  s.planner.timeout = kNoClock;
  const ScenePlan before = plan(s);
  ASSERT_TRUE(before.ok(true));
  for (auto& o : s.obstacles) o.pose.pretranslate(Eigen::Vector3d(0.01, 0, 0));
  const collision::CollisionModel cm(s.robot, s.obstacles);
  const Replan r = replanScene(s, cm, before, stop);
  ASSERT_TRUE(r.plan.ok(true)) << r.plan.sliding.message;
  ASSERT_EQ(r.replanned, 0);
  EXPECT_TRUE(r.walk_kept);
  EXPECT_EQ(r.plan.walk->trajectory.samples.size(), before.walk->trajectory.samples.size());
  EXPECT_TRUE(checkWalk(s, cm, r.plan.walk->trajectory).ok);
  // The chair 10 cm into the way: the walk before collides, and is not kept.
  for (auto& o : s.obstacles)
    if (o.name.find("chair_left") != std::string::npos)
      o.pose.pretranslate(Eigen::Vector3d(0, -0.1, 0));
  const collision::CollisionModel closer(s.robot, s.obstacles);
  const Replan moved = replanScene(s, closer, r.plan, stop);
  ASSERT_TRUE(moved.plan.ok(true));
  EXPECT_FALSE(moved.walk_kept);
  EXPECT_TRUE(checkWalk(s, closer, moved.plan.walk->trajectory).ok);
}

}  // namespace
}  // namespace glissade::walk
