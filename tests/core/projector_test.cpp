#include "core/constraints/projector.h"

#include <gtest/gtest.h>

#include <random>

#include "core/constraints/stability.h"
#include "core/model/configuration.h"
#include "core/model/kinematics.h"
#include "core/model/robot_loader.h"
#include "test_util.h"

namespace glissade::constraints {
namespace {

using model::kLeft;
using model::kRight;

struct Fixture {
  model::RobotModelPtr m = model::loadRobot(test::robotProfile());
  Eigen::VectorXd ref = m->halfSittingAt(0, 0, 0);
};

// The planner's kind of sample: base anywhere, yaw anywhere, joints spread around half-sitting.
Eigen::VectorXd randomSample(const model::RobotModel& m, std::mt19937_64& rng, double spread) {
  std::uniform_real_distribution<double> u(-1, 1);
  Eigen::VectorXd q = m.halfSittingAt(2 * u(rng), 2 * u(rng), M_PI * u(rng));
  model::perturbJoints(m, q, Eigen::VectorXd::Constant(m.nq, spread), rng);
  return q;
}

TEST(Projector, RandomConfigurationsReachTheStaticStabilityManifold) {
  Fixture f;
  const model::RobotModel& m = *f.m;
  Projector p(f.m, {{staticStability(m, f.ref), true}});
  model::RobotData d(m);
  model::forwardKinematics(m, d, f.ref);
  const double com_z = model::centerOfMass(m, d).z();
  const Eigen::Isometry3d rel = d.oMf[m.feet[kLeft].frame].inverse() * d.oMf[m.feet[kRight].frame];
  std::mt19937_64 rng(3);
  int ok = 0;
  const int n = 60;
  for (int i = 0; i < n; ++i) {
    Eigen::VectorXd q = randomSample(m, rng, 0.5);
    const ProjectionResult r = p.project(q);
    EXPECT_TRUE(model::withinLimits(m, q, 1e-12));  // whatever the outcome
    if (!r.success) continue;
    ++ok;
    EXPECT_LE(r.residual, 1e-6);
    model::forwardKinematics(m, d, q);
    const Eigen::Vector3d com = model::centerOfMass(m, d);
    const Eigen::Isometry3d& l = d.oMf[m.feet[kLeft].frame];
    const Eigen::Isometry3d& rr = d.oMf[m.feet[kRight].frame];
    for (const auto* sole : {&l, &rr}) {
      EXPECT_NEAR(sole->translation().z(), 0, 5e-6);    // on the floor (right: through the
      EXPECT_NEAR(sole->linear().col(2).z(), 1, 1e-9);  // relative pose), flat
    }
    const Eigen::Vector3d mid = 0.5 * (l.translation() + rr.translation());
    EXPECT_LT((com - mid).head<2>().norm(), 1e-6);  // over the support centre
    EXPECT_NEAR(com.z(), com_z, 1e-6);
    EXPECT_LT(((l.inverse() * rr).translation() - rel.translation()).norm(), 1e-5);  // feet fixed
    EXPECT_NEAR(d.oMl[0].linear().col(2).z(), 1, 1e-9);  // waist vertical
  }
  EXPECT_GE(ok, n * 9 / 10) << ok << "/" << n << " projected";
}

TEST(Projector, NearbyConfigurationsProjectInAFewIterations) {
  Fixture f;
  Projector p(f.m, {{staticStability(*f.m, f.ref), true}});
  std::mt19937_64 rng(5);
  std::normal_distribution<double> n(0, 0.02);
  for (int i = 0; i < 20; ++i) {
    Eigen::VectorXd v(f.m->nv);
    for (int k = 0; k < v.size(); ++k) v[k] = n(rng);
    Eigen::VectorXd q = model::integrate(*f.m, f.ref, v);
    const ProjectionResult r = p.project(q);
    EXPECT_TRUE(r.success);
    EXPECT_LE(r.iterations, 6);
  }
}

// A hand target 3 m up cannot be met with the CoM height fixed: the stability level above it
// must still hold exactly, and the report names the hand task.
TEST(Projector, LowerLevelNeverDisturbsTheOneAbove) {
  Fixture f;
  const model::RobotModel& m = *f.m;
  const auto stability = staticStability(m, f.ref);
  Projector p(f.m, {{stability, true}, {handTask(m, 0, {0.2, 0, 3}), true}});
  Eigen::VectorXd q = f.ref;
  const ProjectionResult r = p.project(q);
  EXPECT_FALSE(r.success);
  EXPECT_NE(r.worst.find("hand"), std::string::npos) << r.worst;
  EXPECT_GT(r.residual, 0.5);
  Projector only(f.m, {{stability, true}});
  EXPECT_LT(only.residual(q), 1e-6);
  EXPECT_TRUE(model::withinLimits(m, q, 1e-12));
}

TEST(Projector, ReachableHandTargetIsMetWithStability) {
  Fixture f;
  const model::RobotModel& m = *f.m;
  model::RobotData d(m);
  model::forwardKinematics(m, d, f.ref);
  const int hand = m.handIndex("right");
  const Eigen::Vector3d target =
      d.oMf[m.hands[hand].frame].translation() + Eigen::Vector3d(0.15, 0.05, 0.2);
  Projector p(f.m, {{staticStability(m, f.ref), true}, {handTask(m, hand, target), true}});
  Eigen::VectorXd q = f.ref;
  const ProjectionResult r = p.project(q);
  ASSERT_TRUE(r.success) << r.worst << " " << r.residual;
  model::forwardKinematics(m, d, q);
  EXPECT_LT((d.oMf[m.hands[hand].frame].translation() - target).norm(), 2e-6);
}

}  // namespace
}  // namespace glissade::constraints
