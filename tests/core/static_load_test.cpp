#include "core/model/static_load.h"

#include <gtest/gtest.h>

#include <random>

#include "core/model/configuration.h"
#include "core/model/kinematics.h"
#include "core/model/robot_loader.h"
#include "test_util.h"

namespace glissade::model {
namespace {

double potential(const RobotModel& m, RobotData& d, const Eigen::VectorXd& q) {
  forwardKinematics(m, d, q);
  const double z = centerOfMass(m, d).z();
  return d.mass * 9.81 * z;
}

// Off the legs, a joint moves only what lies beyond it, so the torque holding it still is the
// derivative of the robot's potential energy along that joint (virtual work).
void expectLoadIsTheWeightsGradient(const std::string& profile) {
  const RobotModelPtr m = loadRobot(profile);
  RobotData d(*m), e(*m);
  std::mt19937_64 rng(3);
  const std::vector<bool> leg = m->onFootChains();
  for (int trial = 0; trial < 3; ++trial) {
    const Eigen::VectorXd q =
        randomConfiguration(*m, rng, Eigen::Vector3d::Constant(-1), Eigen::Vector3d::Constant(1));
    forwardKinematics(*m, d, q);
    centerOfMass(*m, d);
    const Eigen::VectorXd tau = upperBodyLoad(*m, d);
    int checked = 0;
    for (size_t l = 0; l < m->links.size(); ++l) {
      const int dof = m->links[l].idx_v;
      if (dof < 0 || leg[l] || m->links[l].joint_type == JointType::FreeFlyer) continue;
      Eigen::VectorXd v = Eigen::VectorXd::Zero(m->nv);
      v[dof] = 1e-6;
      const double fd =
          (potential(*m, e, integrate(*m, q, v)) - potential(*m, e, integrate(*m, q, -v))) / 2e-6;
      EXPECT_NEAR(tau[dof], fd, 1e-5 + 1e-4 * std::abs(fd)) << m->links[l].joint_name;
      ++checked;
    }
    EXPECT_GT(checked, 5);
    for (size_t l = 0; l < m->links.size(); ++l) {
      if (leg[l] && m->links[l].idx_v >= 0) {
        EXPECT_EQ(tau[m->links[l].idx_v], 0);
      }
    }
  }
}

TEST(StaticLoad, UpperBodyTorquesAreThePotentialsGradient) {
  expectLoadIsTheWeightsGradient(test::robotProfile());
  expectLoadIsTheWeightsGradient(test::sourcePath("resources/robots/kestrel/kestrel.yaml"));
}

TEST(StaticLoad, BendingTheChestForwardLoadsItsPitch) {
  const RobotModelPtr m = loadRobot(test::sourcePath("resources/robots/kestrel/kestrel.yaml"));
  RobotData d(*m);
  Eigen::VectorXd q = m->half_sitting;
  forwardKinematics(*m, d, q);
  centerOfMass(*m, d);
  const double upright = upperBodyLoadRatio(*m, d);
  const int pitch = m->links[m->jointLink("torso_pitch")].idx_q;
  ASSERT_GE(pitch, 0);
  q[pitch] = 0.9;
  forwardKinematics(*m, d, q);
  centerOfMass(*m, d);
  int worst = -1;
  const double bent = upperBodyLoadRatio(*m, d, &worst);
  EXPECT_GT(bent, upright + 0.3);
  EXPECT_EQ(worst, m->links[m->jointLink("torso_pitch")].idx_v);
}

}  // namespace
}  // namespace glissade::model
