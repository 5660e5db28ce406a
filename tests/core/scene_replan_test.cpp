#include "core/walk/scene_replan.h"

#include <gtest/gtest.h>

#include <limits>

#include "core/walk/walk_check.h"
#include "test_util.h"

namespace glissade::walk {
namespace {

// After a chair is moved, the plan is repaired, not planned whole, and the new walk is sound
// in the edited scene; in the unedited one, the old walk would not be.
TEST(SceneReplan, AChairMovedIsFollowedByARepairedWalkThatVerifies) {
  scene::Scene s = scene::loadScene(test::sourcePath("scenes/chairs.yaml"));
  s.planner.seed = 2;
  const planning::Termination stop(std::numeric_limits<double>::infinity());
  const collision::CollisionModel before_cm(s.robot, s.obstacles);
  const ScenePlan before = planScene(s, before_cm, true, stop);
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

}  // namespace
}  // namespace glissade::walk
