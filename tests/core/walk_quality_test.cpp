#include "core/walk/walk_quality.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "core/model/kinematics.h"
#include "core/walk/walk_planner.h"
#include "walk_fixtures.h"

namespace glissade::walk {
namespace {

struct StraightWalk : ::testing::Test {
  void SetUp() override {
    ASSERT_TRUE(sp.ok);
    const collision::CollisionModel cm(sp.m, {});
    plan = planWalk(cm, sp.path, sp.path.configurations.front(), wp, {},
                    planning::Termination(INFINITY));
    ASSERT_TRUE(plan.ok) << plan.message;
  }
  test::StraightPath sp{16};  // 0.8 m along x
  scene::WalkParameters wp = scene::walkParameters(*sp.m);
  WalkPlan plan;
};

TEST_F(StraightWalk, WalksItsDistanceWithoutStopping) {
  const WalkQuality& q = plan.quality;
  EXPECT_NEAR(q.straight_distance, 0.8, 1e-3);
  EXPECT_NEAR(q.base_path_length, q.straight_distance, 1e-3);
  EXPECT_DOUBLE_EQ(q.walk_speed, q.straight_distance / plan.trajectory.duration());
  EXPECT_EQ(q.stops, 0);
  EXPECT_GE(q.upper_body_motion, 0);
  EXPECT_DOUBLE_EQ(q.sideways_distance, 0);  // every step forward
}

// The same 0.8 m with the robot turned to its right: it sidesteps all the way to its left.
TEST(SidewaysWalk, CountsItsDistance) {
  test::StraightPath sp{16, 0, 0, -M_PI / 2};
  ASSERT_TRUE(sp.ok);
  const collision::CollisionModel cm(sp.m, {});
  const scene::WalkParameters wp = scene::walkParameters(*sp.m);
  const WalkPlan plan = planWalk(cm, sp.path, sp.path.configurations.front(), wp, {},
                                 planning::Termination(INFINITY));
  ASSERT_TRUE(plan.ok) << plan.message;
  EXPECT_GT(plan.trajectory.steps.size(), 12u);  // 5 cm a step, not 0.2 m
  EXPECT_NEAR(plan.quality.sideways_distance, 0.8, 0.01);
}

// A hold of two step periods mid-walk is a stop; one at either end is standing, not stopping.
TEST_F(StraightWalk, AHoldMidWalkIsOneStop) {
  WalkTrajectory w = plan.trajectory;
  auto& s = w.samples;
  size_t mid = s.size() / 2;
  while (s[mid].support != Support::kDouble) ++mid;
  const int hold = static_cast<int>(std::ceil(2 * (wp.single_support + wp.double_support) / w.dt));
  s.insert(s.begin() + static_cast<long>(mid), hold, s[mid]);
  for (size_t k = 1; k < s.size(); ++k) s[k].t = s[0].t + w.dt * static_cast<double>(k);
  EXPECT_EQ(measureQuality(*sp.m, sp.path, w, wp).stops, 1);
  s.insert(s.begin(), hold, s.front());
  for (size_t k = 1; k < s.size(); ++k) s[k].t = s[0].t + w.dt * static_cast<double>(k);
  EXPECT_EQ(measureQuality(*sp.m, sp.path, w, wp).stops, 1);
}

// The walk ends where nothing has more than end_still left to move: the generator's whole
// settling time is the same walk, longer, and moves no point farther than that after the end.
TEST_F(StraightWalk, EndsOnceNoPointHasFartherToMoveThanItsTolerance) {
  const collision::CollisionModel cm(sp.m, {});
  WalkPlanOptions whole;
  whole.algorithm.end_still = 0;
  const WalkPlan full = planWalk(cm, sp.path, sp.path.configurations.front(), wp, whole,
                                 planning::Termination(INFINITY));
  ASSERT_TRUE(full.ok) << full.message;
  const auto& cut = plan.trajectory.samples;
  const auto& all = full.trajectory.samples;
  ASSERT_LT(cut.size(), all.size());
  EXPECT_GT(full.trajectory.duration() - plan.trajectory.duration(), 0.05);
  for (size_t k = 0; k < cut.size(); k += 50) EXPECT_EQ(cut[k].q, all[k].q) << k;
  const double tolerance = WalkPlanOptions().algorithm.end_still;
  for (size_t k = cut.size() - 1; k < all.size(); k += 20)
    EXPECT_LE(model::largestPointMove(*sp.m, all[k].q, all.back().q), tolerance) << all[k].t;
  // One sample earlier, something still had farther to go.
  EXPECT_GT(model::largestPointMove(*sp.m, all[cut.size() - 2].q, all.back().q), tolerance);
  EXPECT_EQ(plan.quality.stops, 0);
}

// The walk comes to rest where the sliding path ends, the preview passes on the multibody
// ZMP's error run or not (here both always run): the CoM over the feet's centre, every point of
// the robot within a fraction of verify's 1 mm of the path's last configuration.
TEST_F(StraightWalk, ComesToRestWhereThePathEnds) {
  const collision::CollisionModel cm(sp.m, {});
  WalkPlanOptions corrected;
  corrected.algorithm.animation.zmp_correction_below = 1;
  const WalkPlan w = planWalk(cm, sp.path, sp.path.configurations.front(), wp, corrected,
                              planning::Termination(INFINITY));
  ASSERT_TRUE(w.ok) << w.message;
  for (const WalkPlan* p : {static_cast<const WalkPlan*>(&plan), &w}) {
    const WalkSample& end = p->trajectory.samples.back();
    EXPECT_LT((end.com.head<2>() - end.zmp_ref).norm(), 3e-4);
    EXPECT_LT(model::largestPointMove(*sp.m, end.q, sp.path.configurations.back()), 4e-4);
  }
}

// A leg joint's motion is the gait's; an arm's, the chest's or the head's is upper-body motion.
TEST_F(StraightWalk, UpperBodyMotionCountsJointsOffTheLegs) {
  const model::RobotModel& m = *sp.m;
  const std::vector<bool> on_legs = m.onFootChains();
  std::vector<int> legs;  // links with a joint dof on the legs
  for (size_t l = 0; l < m.links.size(); ++l)
    if (on_legs[l] && m.links[l].idx_q >= 0 && m.links[l].joint_type != model::JointType::FreeFlyer)
      legs.push_back(static_cast<int>(l));
  ASSERT_EQ(legs.size(), 12u);  // hrp2c: six a leg
  const double before = plan.quality.upper_body_motion;
  const size_t k = plan.trajectory.samples.size() / 2;
  for (size_t l = 0; l < m.links.size(); ++l) {
    const model::Link& link = m.links[l];
    if (link.idx_q < 0 || link.joint_type == model::JointType::FreeFlyer) continue;
    WalkTrajectory w = plan.trajectory;
    w.samples[k].q[link.idx_q] += 0.1;  // out and back: 0.2 rad more travel at most
    const double after = measureQuality(m, sp.path, w, wp).upper_body_motion;
    const bool leg = std::find(legs.begin(), legs.end(), static_cast<int>(l)) != legs.end();
    if (leg)
      EXPECT_DOUBLE_EQ(after, before) << link.name;
    else
      EXPECT_GT(after, before + 0.1) << link.name;
  }
}

}  // namespace
}  // namespace glissade::walk
