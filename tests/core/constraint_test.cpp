#include "core/constraints/constraint.h"

#include <gtest/gtest.h>

#include <random>

#include "core/model/configuration.h"
#include "core/model/kinematics.h"
#include "core/model/robot_loader.h"
#include "test_util.h"

namespace glissade::constraints {
namespace {

using model::kLeft;
using model::kRight;

void evaluate(const model::RobotModel& m, const Constraint& c, const Eigen::VectorXd& q,
              Eigen::VectorXd& e, Eigen::MatrixXd& J) {
  model::RobotData d(m);
  model::forwardKinematics(m, d, q);
  model::centerOfMass(m, d);
  e.resize(c.dim());
  J.resize(c.dim(), m.nv);
  c.compute(m, d, q, e, J);
}

void expectJacobianMatches(const model::RobotModel& m, const Constraint& c,
                           const Eigen::VectorXd& q) {
  Eigen::VectorXd e0, e1;
  Eigen::MatrixXd J, unused;
  evaluate(m, c, q, e0, J);
  const double eps = 1e-7;
  for (int i = 0; i < m.nv; ++i) {
    Eigen::VectorXd v = Eigen::VectorXd::Zero(m.nv);
    v[i] = eps;
    evaluate(m, c, model::integrate(m, q, v), e1, unused);
    EXPECT_LT(((e1 - e0) / eps - J.col(i)).cwiseAbs().maxCoeff(), 2e-5)
        << c.name() << ", column " << i;
  }
}

TEST(Constraints, JacobiansMatchFiniteDifferences) {
  const auto m = model::loadRobot(test::robotProfile());
  std::mt19937_64 rng(21);
  std::normal_distribution<double> n(0, 0.3);
  const int lsole = m->feet[kLeft].frame, rsole = m->feet[kRight].frame;
  for (int trial = 0; trial < 4; ++trial) {
    Eigen::VectorXd v(m->nv);
    for (int i = 0; i < m->nv; ++i) v[i] = n(rng);
    const Eigen::VectorXd q = model::integrate(*m, m->half_sitting, v);
    Eigen::Isometry3d rel = Eigen::Isometry3d::Identity();
    rel.translation() << 0.02, -0.19, 0.01;
    rel.linear() = Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
    const std::vector<ConstraintPtr> all = {
        soleOnFloor(lsole),
        frameVertical(0, "waist"),
        relativePose(lsole, rsole, rel),
        comOverMidpoint(lsole, rsole),
        comHeight(0.81),
        framePosition(m->hands[0].frame, {0.4, -0.3, 0.9}, "right hand"),
        frameOrientation(m->hands[0].frame,
                         Eigen::AngleAxisd(1.0, Eigen::Vector3d::UnitY()).toRotationMatrix(),
                         "hand"),
        lockedJoints(*m, m->locked_joints, m->half_sitting),
        comXY({0.1, -0.2})};
    for (const auto& c : all) expectJacobianMatches(*m, *c, q);
  }
}

TEST(Constraints, HalfSittingSatisfiesTheStabilityResiduals) {
  const auto m = model::loadRobot(test::robotProfile());
  const int lsole = m->feet[kLeft].frame, rsole = m->feet[kRight].frame;
  model::RobotData d(*m);
  model::forwardKinematics(*m, d, m->half_sitting);
  const Eigen::Isometry3d rel = d.oMf[lsole].inverse() * d.oMf[rsole];
  for (const auto& c : {soleOnFloor(lsole), soleOnFloor(rsole), frameVertical(0, "waist"),
                        relativePose(lsole, rsole, rel)}) {
    Eigen::VectorXd e;
    Eigen::MatrixXd J;
    evaluate(*m, *c, m->half_sitting, e, J);
    EXPECT_LT(e.cwiseAbs().maxCoeff(), 1e-9) << c->name();
  }
  // Moving the base breaks the floor contact: the residual sees it.
  Eigen::VectorXd q = m->half_sitting;
  q[2] += 0.01;
  Eigen::VectorXd e;
  Eigen::MatrixXd J;
  evaluate(*m, *soleOnFloor(lsole), q, e, J);
  EXPECT_NEAR(e[0], 0.01, 1e-9);
}

// A CoM band: no residual and nothing to correct inside it; outside, the distance to its nearer
// edge, with the CoM height's Jacobian (against finite differences); {lo, hi} reads back.
TEST(Constraints, AComHeightBandHoldsAnyHeightWithinIt) {
  const auto m = model::loadRobot(test::robotProfile());
  model::RobotData d(*m);
  model::forwardKinematics(*m, d, m->half_sitting);
  const double z = model::centerOfMass(*m, d).z();
  Eigen::VectorXd e;
  Eigen::MatrixXd J;
  evaluate(*m, *comHeight(z - 0.1, z + 0.01), m->half_sitting, e, J);
  EXPECT_EQ(e[0], 0);
  EXPECT_EQ(J.cwiseAbs().maxCoeff(), 0);
  const ConstraintPtr above = comHeight(z - 0.1, z - 0.05), below = comHeight(z + 0.02, z + 0.1);
  evaluate(*m, *above, m->half_sitting, e, J);
  EXPECT_NEAR(e[0], 0.05, 1e-12);
  expectJacobianMatches(*m, *above, m->half_sitting);
  evaluate(*m, *below, m->half_sitting, e, J);
  EXPECT_NEAR(e[0], -0.02, 1e-12);
  expectJacobianMatches(*m, *below, m->half_sitting);
  double lo = 0, hi = 0;
  ASSERT_TRUE(comHeightBand(*above, lo, hi));
  EXPECT_EQ(lo, z - 0.1);
  EXPECT_EQ(hi, z - 0.05);
  EXPECT_FALSE(comHeightBand(*comXY({0, 0}), lo, hi));
}

}  // namespace
}  // namespace glissade::constraints
