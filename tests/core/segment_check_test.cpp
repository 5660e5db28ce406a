#include "core/collision/segment_check.h"

#include <gtest/gtest.h>

#include <random>

#include "collision_fixtures.h"
#include "core/model/configuration.h"
#include "core/model/kinematics.h"

namespace glissade::collision {
namespace {

bool collidesAt(const CollisionModel& cm, model::RobotData& rd, CollisionData& cd,
                const Eigen::VectorXd& q) {
  model::forwardKinematics(cm.robot(), rd, q);
  updatePlacements(cm, rd, cd);
  return inCollision(cm, cd);
}

// The one-link arm swinging j1 from 0 to pi past a 5 mm plate centred at (0, plate_y, 0).
struct PlateSweep {
  explicit PlateSweep(double plate_y)
      : arm(test::planarArm(false)),
        cm(arm, {test::boxObstacle("plate", {0.3, 0.005, 0.3}, {0, plate_y, 0})}),
        rd(*arm),
        cd(cm) {}
  Eigen::VectorXd at(double j1) const { return Eigen::VectorXd::Constant(1, j1); }
  SegmentCheckResult check() { return checkSegment(cm, rd, cd, at(0), at(M_PI)); }
  model::RobotModelPtr arm;
  CollisionModel cm;
  model::RobotData rd;
  CollisionData cd;
};

TEST(SegmentCheck, ArmSweepingThroughAThinPlateIsCaught) {
  // At y = 0.6 the link crosses the plate only near j1 = pi/2.
  PlateSweep sweep(0.6);
  // Endpoints and coarse samples are free: a sampled check would pass.
  for (double t : {0.0, 1.0 / 3, 2.0 / 3, 1.0})
    EXPECT_FALSE(collidesAt(sweep.cm, sweep.rd, sweep.cd, sweep.at(t * M_PI))) << t;
  const SegmentCheckResult r = sweep.check();
  EXPECT_FALSE(r.free);
  EXPECT_EQ(r.contact.second, "plate");
  EXPECT_LT(r.t, 0.5);
  EXPECT_GT(r.t, 0.3);
}

// The same sweep as 200 small segments: caught in the right segment, and far from the plate
// the pair is measured far fewer times than there are segments.
TEST(SegmentCheck, TrajectoryOfSmallSegmentsIsCertifiedAsAWhole) {
  std::vector<Eigen::VectorXd> qs;
  PlateSweep near(0.6), far(3.0);
  for (int i = 0; i <= 200; ++i) qs.push_back(near.at(M_PI * i / 200));
  const SegmentCheckResult hit = checkTrajectory(near.cm, near.rd, near.cd, qs);
  EXPECT_FALSE(hit.free);
  EXPECT_EQ(hit.contact.second, "plate");
  EXPECT_GT(hit.t, 0.3 * 200);
  EXPECT_LT(hit.t, 0.5 * 200);
  const SegmentCheckResult ok = checkTrajectory(far.cm, far.rd, far.cd, qs);
  EXPECT_TRUE(ok.free);
  EXPECT_EQ(ok.t, 200);
  EXPECT_LT(ok.steps, 20);
}

TEST(SegmentCheck, FreeSweepIsCertified) {
  PlateSweep sweep(1.2);  // beyond the 1 m link
  const SegmentCheckResult r = sweep.check();
  EXPECT_TRUE(r.free);
  EXPECT_EQ(r.t, 1.0);
  EXPECT_GT(r.steps, 1);
}

TEST(SegmentCheck, CertifiedSegmentsAreFreeAtEveryDenseSample) {
  const auto arm = test::planarArm(true);
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-1, 1);
  std::vector<Obstacle> boxes;
  for (int i = 0; i < 6; ++i)
    boxes.push_back(test::boxObstacle("b" + std::to_string(i), {0.1, 0.1, 0.3},
                                      {1.4 * u(rng), 1.4 * u(rng), 0}));
  const CollisionModel cm(arm, boxes);
  model::RobotData rd(*arm);
  CollisionData cd(cm);
  int certified = 0, refused_with_dense_hit = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const Eigen::VectorXd q0 =
        model::randomConfiguration(*arm, rng, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
    const Eigen::VectorXd q1 =
        model::randomConfiguration(*arm, rng, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
    if (collidesAt(cm, rd, cd, q0) || collidesAt(cm, rd, cd, q1)) continue;
    bool dense_hit = false;
    for (int k = 0; k <= 2000 && !dense_hit; ++k)
      dense_hit = collidesAt(cm, rd, cd, model::interpolate(*arm, q0, q1, k / 2000.0));
    const bool free = checkSegment(cm, rd, cd, q0, q1).free;
    if (free) {
      ++certified;
      EXPECT_FALSE(dense_hit) << "certified a colliding segment at trial " << trial;
    }
    if (dense_hit) ++refused_with_dense_hit;
  }
  EXPECT_GT(certified, 10);
  EXPECT_GT(refused_with_dense_hit, 10);
}

TEST(SegmentCheck, DisplacementBoundCoversActualMotion) {
  const auto arm = test::planarArm(true);
  const CollisionModel cm(arm, {});
  Eigen::VectorXd q0(2), q1(2);
  q0 << 0.2, -0.4;
  q1 << 1.0, 0.9;
  const auto bounds = displacementBounds(cm, model::difference(*arm, q0, q1));
  model::RobotData a(*arm), b(*arm);
  model::forwardKinematics(*arm, a, q0);
  model::forwardKinematics(*arm, b, q1);
  // Tip of link 2 (0.6 m beyond j2, at z = 0.1): moves less than the bound.
  const Eigen::Vector3d tip(0.6, 0, 0.1);
  EXPECT_LE(((b.oMl[2] * tip) - (a.oMl[2] * tip)).norm(), bounds[1]);
}

// A free-flying body with an arm whose hand carries two fingers 4 mm apart, the second
// mimicking the first: the whole robot turning and the arm swinging move them together, so their
// pair is certified in a few measurements; only the finger joint can close the gap.
model::RobotModelPtr twoFingerHand() {
  auto box = [](double x) {
    return "<collision><origin xyz=\"" + std::to_string(x) +
           " 0 -0.05\"/><geometry><box size=\"0.02 0.02 0.1\"/></geometry></collision>";
  };
  const std::string urdf = R"(<robot name="hand"><link name="body"/>
    <link name="arm"><collision><origin xyz="0 0 -0.3"/><geometry><box size="0.05 0.05 0.4"/>
      </geometry></collision></link>
    <joint name="shoulder" type="revolute"><parent link="body"/><child link="arm"/>
      <origin xyz="0 0.3 0"/><axis xyz="0 1 0"/><limit lower="-3" upper="3" effort="1" velocity="1"/></joint>
    <link name="f1">)" + box(0) +
                           R"(</link><link name="f2">)" + box(0.024) + R"(</link>
    <joint name="grip" type="revolute"><parent link="arm"/><child link="f1"/><origin xyz="0 0 -0.6"/>
      <axis xyz="1 0 0"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
    <joint name="grip2" type="revolute"><parent link="arm"/><child link="f2"/><origin xyz="0 0 -0.6"/>
      <axis xyz="0 1 0"/><limit lower="-1" upper="1" effort="1" velocity="1"/>
      <mimic joint="grip" multiplier="1" offset="0"/></joint></robot>)";
  return std::make_shared<model::RobotModel>(
      model::parseUrdf(urdf, "hand.urdf", model::ResourceLocator("."), true));
}

TEST(SegmentCheck, SelfPairsMovingTogetherAreCertifiedQuickly) {
  const auto hand = twoFingerHand();
  CollisionModel cm(hand, {});
  model::RobotData rd(*hand);
  CollisionData cd(cm);
  Eigen::VectorXd q0 = model::neutral(*hand), q1 = q0;
  // Base turned half a turn and moved 2 m, the shoulder swung 2 rad; grip unchanged.
  q1.head<3>() << 2, 0, 0;
  q1.segment<4>(3) =
      Eigen::Quaterniond(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ())).coeffs();
  q1[hand->links[hand->jointLink("shoulder")].idx_q] = 2.0;
  SegmentCheckOptions self_only;
  const SegmentCheckResult r = checkSegment(cm, rd, cd, q0, q1, self_only);
  EXPECT_TRUE(r.free);
  EXPECT_LE(r.steps, 3);
  // Closing the grip turns f1 about x and f2 about y toward each other: caught.
  Eigen::VectorXd q2 = q1;
  q2[hand->links[hand->jointLink("grip")].idx_q] = 1.0;
  EXPECT_FALSE(checkSegment(cm, rd, cd, q1, q2, self_only).free);
}

// Random trees with mimic joints, a free flyer and a box on every link: a certified segment is
// free of self-collision at every dense sample.
TEST(SegmentCheck, CertifiedSelfMotionOfRandomTreesIsFreeAtEveryDenseSample) {
  std::mt19937_64 rng(5);
  int certified = 0, refused = 0;
  for (int tree = 0; tree < 6; ++tree) {
    auto m = std::make_shared<model::RobotModel>(test::randomTree(rng, 9, true, true));
    for (auto& l : m->links) {
      model::Geometry g;
      g.size = Eigen::Vector3d(0.12, 0.08, 0.1);
      l.collisions.push_back(g);
    }
    const CollisionModel cm(m, {});
    model::RobotData rd(*m);
    CollisionData cd(cm);
    std::uniform_real_distribution<double> u(-1, 1);
    for (int trial = 0; trial < 60; ++trial) {
      const Eigen::VectorXd q0 =
          model::randomConfiguration(*m, rng, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
      Eigen::VectorXd v(m->nv);
      for (int i = 0; i < m->nv; ++i) v[i] = u(rng);
      Eigen::VectorXd q1 = model::integrate(*m, q0, v);
      model::clampToLimits(*m, q1);
      if (collidesAt(cm, rd, cd, q0) || collidesAt(cm, rd, cd, q1)) continue;
      bool dense_hit = false;
      for (int k = 0; k <= 500 && !dense_hit; ++k)
        dense_hit = collidesAt(cm, rd, cd, model::interpolate(*m, q0, q1, k / 500.0));
      if (checkSegment(cm, rd, cd, q0, q1).free) {
        ++certified;
        EXPECT_FALSE(dense_hit) << "tree " << tree << " trial " << trial;
      } else {
        ++refused;
      }
    }
  }
  EXPECT_GT(certified, 10);
  EXPECT_GT(refused, 5);
}

}  // namespace
}  // namespace glissade::collision
