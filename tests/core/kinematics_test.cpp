#include "core/model/kinematics.h"

#include <gtest/gtest.h>

#include "core/model/configuration.h"
#include "core/model/lie.h"
#include "core/model/robot_loader.h"
#include "test_util.h"

namespace glissade::model {
namespace {

// Finite-difference Jacobian of a frame through integrate (matches the analytic convention).
Matrix6Xd numericFrameJacobian(const RobotModel& m, const Eigen::VectorXd& q, int frame,
                               ReferenceFrame rf) {
  const double eps = 1e-7;
  RobotData d0(m), d1(m);
  forwardKinematics(m, d0, q);
  const Eigen::Isometry3d f0 = d0.oMf[frame];
  Matrix6Xd J(6, m.nv);
  for (int i = 0; i < m.nv; ++i) {
    Eigen::VectorXd v = Eigen::VectorXd::Zero(m.nv);
    v[i] = eps;
    forwardKinematics(m, d1, integrate(m, q, v));
    const Eigen::Isometry3d& f1 = d1.oMf[frame];
    Eigen::Vector3d lin = (f1.translation() - f0.translation()) / eps;
    Eigen::Vector3d ang = logSO3(f1.linear() * f0.linear().transpose()) / eps;
    if (rf == ReferenceFrame::kLocal) {
      lin = f0.linear().transpose() * lin;
      ang = logSO3(f0.linear().transpose() * f1.linear()) / eps;
    }
    J.col(i) << lin, ang;
  }
  return J;
}

Eigen::VectorXd randomQ(const RobotModel& m, std::mt19937_64& rng) {
  return randomConfiguration(m, rng, Eigen::Vector3d::Constant(-1), Eigen::Vector3d::Constant(1));
}

void expectJacobiansMatch(const RobotModel& m, std::mt19937_64& rng) {
  RobotData d(m);
  for (int trial = 0; trial < 3; ++trial) {
    const Eigen::VectorXd q = randomQ(m, rng);
    forwardKinematics(m, d, q);
    for (int f = 0; f < static_cast<int>(m.frames.size()); ++f) {
      for (auto rf : {ReferenceFrame::kWorldAligned, ReferenceFrame::kLocal}) {
        Matrix6Xd J;
        frameJacobian(m, d, f, rf, J);
        const Matrix6Xd Jn = numericFrameJacobian(m, q, f, rf);
        EXPECT_LT((J - Jn).cwiseAbs().maxCoeff(), 1e-5)
            << "frame " << m.frames[f].name << (rf == ReferenceFrame::kLocal ? " local" : " world");
      }
    }
  }
}

TEST(Kinematics, FrameJacobiansMatchFiniteDifferencesOnShippedRobot) {
  const RobotModelPtr m = loadRobot(test::robotProfile());
  std::mt19937_64 rng(1);
  expectJacobiansMatch(*m, rng);
}

TEST(Kinematics, FrameJacobiansMatchFiniteDifferencesOnRandomTrees) {
  std::mt19937_64 rng(2);
  for (int t = 0; t < 6; ++t) expectJacobiansMatch(test::randomTree(rng, 12, t % 2 == 0), rng);
}

TEST(Kinematics, CenterOfMassIsTheMassWeightedSum) {
  std::mt19937_64 rng(3);
  for (int t = 0; t < 5; ++t) {
    const RobotModel m = test::randomTree(rng, 10, true);
    RobotData d(m);
    const Eigen::VectorXd q = randomQ(m, rng);
    forwardKinematics(m, d, q);
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    double mass = 0;
    for (size_t i = 0; i < m.links.size(); ++i) {
      sum += m.links[i].mass * (d.oMl[i] * m.links[i].com);
      mass += m.links[i].mass;
    }
    EXPECT_LT((centerOfMass(m, d) - sum / mass).norm(), 1e-12);
    EXPECT_NEAR(d.mass, m.totalMass(), 1e-12);
  }
}

TEST(Kinematics, ComJacobianMatchesFiniteDifferences) {
  std::mt19937_64 rng(4);
  const RobotModelPtr hrp = loadRobot(test::robotProfile());
  std::vector<RobotModel> models = {*hrp, test::randomTree(rng, 10, true),
                                    test::randomTree(rng, 10, false)};
  for (const auto& m : models) {
    RobotData d(m), d1(m);
    const Eigen::VectorXd q = randomQ(m, rng);
    forwardKinematics(m, d, q);
    const Eigen::Vector3d c0 = centerOfMass(m, d);
    Eigen::Matrix3Xd J;
    comJacobian(m, d, J);
    for (int i = 0; i < m.nv; ++i) {
      Eigen::VectorXd v = Eigen::VectorXd::Zero(m.nv);
      v[i] = 1e-7;
      forwardKinematics(m, d1, integrate(m, q, v));
      const Eigen::Vector3d col = (centerOfMass(m, d1) - c0) / 1e-7;
      EXPECT_LT((J.col(i) - col).norm(), 1e-5) << "column " << i;
    }
  }
}

TEST(Kinematics, PointJacobianIsTheLinearPartOfTheFrameJacobian) {
  const RobotModelPtr m = loadRobot(test::robotProfile());
  RobotData d(*m);
  std::mt19937_64 rng(5);
  forwardKinematics(*m, d, randomQ(*m, rng));
  const int frame = m->feet[kLeft].frame;
  Matrix6Xd J6;
  frameJacobian(*m, d, frame, ReferenceFrame::kWorldAligned, J6);
  Eigen::Matrix3Xd J3;
  pointJacobian(*m, d, m->frames[frame].link, d.oMf[frame].translation(), J3);
  EXPECT_LT((J6.topRows<3>() - J3).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(Kinematics, WrongSizeThrowsInvalidArgument) {
  const RobotModelPtr m = loadRobot(test::robotProfile());
  RobotData d(*m);
  EXPECT_THROW(forwardKinematics(*m, d, Eigen::VectorXd::Zero(m->nq - 1)), std::invalid_argument);
}

}  // namespace
}  // namespace glissade::model
