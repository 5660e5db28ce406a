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

TEST(SegmentCheck, ArmSweepingThroughAThinPlateIsCaught) {
  const auto arm = test::planarArm(false);
  // A 5 mm plate at y = 0.6 that the link crosses only near j1 = pi/2.
  const CollisionModel cm(arm, {test::boxObstacle("plate", {0.3, 0.005, 0.3}, {0, 0.6, 0})});
  model::RobotData rd(*arm);
  CollisionData cd(cm);
  Eigen::VectorXd q0(1), q1(1);
  q0 << 0;
  q1 << M_PI;
  // Endpoints and coarse samples are free: a sampled check would pass.
  for (double t : {0.0, 1.0 / 3, 2.0 / 3, 1.0}) {
    Eigen::VectorXd q(1);
    q << t * M_PI;
    EXPECT_FALSE(collidesAt(cm, rd, cd, q)) << t;
  }
  const SegmentCheckResult r = checkSegment(cm, rd, cd, q0, q1);
  EXPECT_FALSE(r.free);
  EXPECT_EQ(r.contact.second, "plate");
  EXPECT_LT(r.t, 0.5);
  EXPECT_GT(r.t, 0.3);
}

TEST(SegmentCheck, FreeSweepIsCertified) {
  const auto arm = test::planarArm(false);
  const CollisionModel cm(arm, {test::boxObstacle("plate", {0.3, 0.005, 0.3}, {0, 1.2, 0})});
  model::RobotData rd(*arm);
  CollisionData cd(cm);
  Eigen::VectorXd q0(1), q1(1);
  q0 << 0;
  q1 << M_PI;
  const SegmentCheckResult r = checkSegment(cm, rd, cd, q0, q1);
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
    const Eigen::VectorXd q0 = model::randomConfiguration(*arm, rng, {}, {});
    const Eigen::VectorXd q1 = model::randomConfiguration(*arm, rng, {}, {});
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

}  // namespace
}  // namespace glissade::collision
