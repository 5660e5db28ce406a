// A published half-sitting a little off the stance is projected onto it when the robot loads.
#include "core/constraints/stance.h"

#include <gtest/gtest.h>

#include "core/model/kinematics.h"
#include "core/model/robot_loader.h"
#include "test_util.h"

namespace glissade::constraints {
namespace {

// hrp2c with its half-sitting as a published one might be: ankles rolled, ankles pitched.
std::string offProfile(const std::string& dir) {
  const std::string hrp = test::sourcePath("resources/robots/hrp2c");
  return test::writeFile(
      dir + "/off.yaml",
      "name: off\nurdf: " + hrp + "/urdf/hrp2c.urdf\nsrdf: " + hrp +
          "/srdf/hrp2c.srdf\npackages: {hrp2c: " + hrp +
          "}\nfeet:\n  left: {link: LLEG_LINK5, sole_center: [0.01, 0, -0.105], sole_size: "
          "[0.24, 0.14]}\n  right: {link: RLEG_LINK5, sole_center: [0.01, 0, -0.105], "
          "sole_size: [0.24, 0.14]}\nlocked_joints: [RARM_JOINT6, LARM_JOINT6]\n"
          "half_sitting: {LLEG_JOINT5: 0.02, RLEG_JOINT5: 0.015, LLEG_JOINT4: -0.44, "
          "RLEG_JOINT4: -0.44}\n");
}

double tilt(const Eigen::Isometry3d& f) {
  return std::acos(std::min(1.0, f.linear()(2, 2)));
}

TEST(Stance, AnOffManifoldHalfSittingIsProjectedAndReported) {
  StanceReport r;
  const model::RobotModelPtr m = loadRobotOnStance(offProfile(test::tempDir("stance")), &r);
  const model::RobotModelPtr published = model::loadRobot(offProfile(test::tempDir("stance_p")));
  // Before: what was published (ankle roll, and pitch 0.0211 rad off the knees-bent stance).
  EXPECT_NEAR(r.sole_tilt[model::kLeft], std::hypot(0.02, 0.0211), 3e-3);
  EXPECT_NEAR(r.sole_tilt[model::kRight], std::hypot(0.015, 0.0211), 3e-3);
  EXPECT_GT(r.com_offset, 0.01);
  ASSERT_TRUE(r.projected);
  ASSERT_FALSE(r.failed) << r.failure;
  // After: soles flat on z = 0, the CoM over their centre.
  model::RobotData d(*m);
  model::forwardKinematics(*m, d, m->half_sitting);
  for (int s : {model::kLeft, model::kRight}) {
    const Eigen::Isometry3d& sole = d.oMf[m->feet[s].frame];
    EXPECT_NEAR(sole.translation().z(), 0, 1e-6);
    EXPECT_LT(tilt(sole), 1e-5);
  }
  const Eigen::Vector2d mid =
      0.5 *
      (d.oMf[m->feet[0].frame].translation() + d.oMf[m->feet[1].frame].translation()).head<2>();
  EXPECT_LT((model::centerOfMass(*m, d).head<2>() - mid).norm(), 1e-5);
  // What moved: the CoM by about its offset, every point by less than a few centimetres, the
  // report's largest joint change as measured here.
  EXPECT_NEAR(r.com_moved, r.com_offset, 0.01);
  EXPECT_LT(r.point_moved, 0.05);
  EXPECT_GE(r.point_moved, r.com_moved * 0.5);
  double most = 0;
  for (int i = 7; i < m->nq; ++i)
    most = std::max(most, std::abs(m->half_sitting[i] - published->half_sitting[i]));
  EXPECT_NEAR(r.joint_change, most, 1e-12);
  EXPECT_LT(most, 0.1);
  // Locked joints are not moved.
  for (int l : m->locked_joints)
    EXPECT_NEAR(m->half_sitting[m->links[l].idx_q], published->half_sitting[m->links[l].idx_q],
                1e-6);
}

TEST(Stance, AStanceAlreadyOnTheManifoldIsLeftAsItIs) {
  StanceReport r;
  const model::RobotModelPtr m = loadRobotOnStance(test::robotProfile(), &r);
  StanceReport again;
  model::RobotModel copy = *m;
  again = projectStance(copy);
  EXPECT_FALSE(again.projected);
  EXPECT_EQ(copy.half_sitting, m->half_sitting);
}

}  // namespace
}  // namespace glissade::constraints
