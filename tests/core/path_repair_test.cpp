#include "core/planning/path_repair.h"

#include <gtest/gtest.h>

#include <limits>

#include "core/collision/collision_model.h"
#include "core/constraints/stability.h"
#include "core/model/configuration.h"
#include "core/planning/path_check.h"
#include "core/scene/scene.h"
#include "test_util.h"

namespace glissade::planning {
namespace {

const Termination kNoLimit(std::numeric_limits<double>::infinity());

struct Edited {
  scene::Scene before = scene::loadScene(test::sourcePath("scenes/chairs.yaml"));
  scene::Scene after = before;
  SlidingPath path;
  Edited() {
    before.planner.seed = after.planner.seed = 2;
    const collision::CollisionModel cm(before.robot, before.obstacles);
    const SlidingResult r = planSliding(before, cm, {}, kNoLimit);
    EXPECT_EQ(r.status, Status::kSolved) << r.message;
    path = r.path;
  }
  // The obstacle named `name` moved by (dx, dy) in the edited scene.
  void move(const std::string& name, double dx, double dy) {
    for (auto& o : after.obstacles)
      if (o.name.find(name) != std::string::npos) o.pose.pretranslate(Eigen::Vector3d(dx, dy, 0));
  }
  PathHold hold() const {
    const collision::CollisionModel cm(after.robot, after.obstacles);
    Manifold mf(cm, {{constraints::staticStability(*after.robot, after.start_configuration), true}},
                slidingManifold(after, *after.robot, {}));
    return checkHold(mf, after, path.configurations);
  }
};

TEST(PathRepair, AnUneditedPathHoldsAsItWas) {
  Edited e;
  EXPECT_TRUE(e.hold().holds());
  const collision::CollisionModel cm(e.after.robot, e.after.obstacles);
  int replanned = -1;
  const SlidingResult r = repairSliding(e.after, cm, e.path, {}, kNoLimit, &replanned);
  ASSERT_EQ(r.status, Status::kSolved) << r.message;
  EXPECT_EQ(replanned, 0);
  EXPECT_EQ(r.path.configurations, e.path.configurations);
}

// A chair moved into the path breaks a stretch of it; only that stretch is planned again, the
// configurations before and after it are kept, and the whole passes the independent check.
TEST(PathRepair, AChairMovedIntoThePathIsPlannedAroundKeepingTheRest) {
  Edited e;
  e.move("chair_left", 0, -0.06);
  const PathHold h = e.hold();
  ASSERT_FALSE(h.holds());
  ASSERT_GT(h.first, 0);
  ASSERT_LT(h.last, static_cast<int>(e.path.size()) - 1);
  const collision::CollisionModel cm(e.after.robot, e.after.obstacles);
  int replanned = 0;
  const SlidingResult r = repairSliding(e.after, cm, e.path, {}, kNoLimit, &replanned);
  ASSERT_EQ(r.status, Status::kSolved) << r.message;
  EXPECT_EQ(replanned, h.last - h.first + 1);
  const auto& a = e.path.configurations;
  const auto& b = r.path.configurations;
  for (int k = 0; k < h.first; ++k) EXPECT_EQ(b[k], a[k]) << k;
  const int tail = static_cast<int>(a.size()) - h.last - 1;
  for (int k = 1; k < tail; ++k) EXPECT_EQ(b[b.size() - k], a[a.size() - k]) << k;
  const PathCheck check = checkSlidingPath(e.after, cm, r.path);
  EXPECT_TRUE(check.ok) << check.violation;
  // Same scene, same path, same seed: the same repair.
  EXPECT_EQ(repairSliding(e.after, cm, e.path, {}, kNoLimit).path.configurations, b);
}

// A goal moved: the path keeps its beginning and ends at the new goal.
TEST(PathRepair, AMovedGoalKeepsTheWayThereAndEndsAtTheNewGoal) {
  Edited e;
  e.after.goal.base.x -= 0.15;
  e.after.goal.base.y += 0.1;
  const PathHold h = e.hold();
  ASSERT_FALSE(h.ends);
  const collision::CollisionModel cm(e.after.robot, e.after.obstacles);
  const SlidingResult r = repairSliding(e.after, cm, e.path, {}, kNoLimit);
  ASSERT_EQ(r.status, Status::kSolved) << r.message;
  EXPECT_GT(h.first, 0);
  for (int k = 0; k < h.first; ++k) EXPECT_EQ(r.path.configurations[k], e.path.configurations[k]);
  const PathCheck check = checkSlidingPath(e.after, cm, r.path);
  EXPECT_TRUE(check.ok) << check.violation;
}

}  // namespace
}  // namespace glissade::planning
