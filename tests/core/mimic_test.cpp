// URDF <mimic> joints: they follow their masters in kinematics, Jacobians, limits and scenes.
#include <gtest/gtest.h>

#include "core/model/configuration.h"
#include "core/model/errors.h"
#include "core/model/kinematics.h"
#include "core/model/lie.h"
#include "core/scene/scene.h"
#include "test_util.h"

namespace glissade::model {
namespace {

// A two-finger gripper: `b` mimics `a` at twice its angle plus 0.1 rad, `c` mirrors `a`.
std::string gripperUrdf(const std::string& b_mimic = "a") {
  return R"(<robot name="gripper">
  <link name="palm"><inertial><mass value="1"/><inertia ixx="0.01" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <link name="f1"><inertial><origin xyz="0.05 0 0"/><mass value="0.2"/><inertia ixx="0.001" iyy="0.001" izz="0.001" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <link name="f2"><inertial><origin xyz="0.04 0 0"/><mass value="0.1"/><inertia ixx="0.001" iyy="0.001" izz="0.001" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <link name="f3"><inertial><origin xyz="0 0.03 0"/><mass value="0.1"/><inertia ixx="0.001" iyy="0.001" izz="0.001" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="a" type="revolute"><parent link="palm"/><child link="f1"/><origin xyz="0.1 0 0"/>
    <axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="1" velocity="2"/></joint>
  <joint name="b" type="revolute"><parent link="f1"/><child link="f2"/><origin xyz="0.1 0 0"/>
    <axis xyz="0 1 0"/><limit lower="-1.5" upper="1.5" effort="1" velocity="3"/>
    <mimic joint=")" +
         b_mimic + R"(" multiplier="2" offset="0.1"/></joint>
  <joint name="c" type="prismatic"><parent link="palm"/><child link="f3"/><origin xyz="0 0.1 0"/>
    <axis xyz="0 1 0"/><limit lower="-0.5" upper="0.5" effort="1" velocity="1"/>
    <mimic joint="a" multiplier="-0.25"/></joint>
</robot>)";
}

RobotModel gripper() {
  return parseUrdf(gripperUrdf(), "gripper.urdf", ResourceLocator("."), false);
}

TEST(Mimic, OnlyIndependentJointsAreConfigurationVariables) {
  const RobotModel m = gripper();
  ASSERT_EQ(m.nq, 1);
  EXPECT_EQ(m.q_names, std::vector<std::string>{"a"});
  EXPECT_EQ(m.links[m.jointLink("b")].mimic, m.jointLink("a"));
}

TEST(Mimic, FollowsItsMasterInForwardKinematics) {
  const RobotModel m = gripper();
  RobotData d(m);
  Eigen::VectorXd q(1);
  q << 0.3;
  forwardKinematics(m, d, q);
  const int f1 = m.linkIndex("f1"), f2 = m.linkIndex("f2"), f3 = m.linkIndex("f3");
  const Eigen::Matrix3d rel = d.oMl[f1].linear().transpose() * d.oMl[f2].linear();
  EXPECT_LT((logSO3(rel) - Eigen::Vector3d(0, 2 * 0.3 + 0.1, 0)).norm(), 1e-12);
  EXPECT_NEAR(d.oMl[f3].translation().y(), 0.1 - 0.25 * 0.3, 1e-12);
}

TEST(Mimic, MasterRangeAndSpeedKeepEveryMimicWithinItsOwn) {
  const RobotModel m = gripper();
  // b = 2a + 0.1 in [-1.5, 1.5] -> a in [-0.8, 0.7]; c = -a/4 in [-0.5, 0.5] does not cut.
  EXPECT_NEAR(m.lower[0], -0.8, 1e-12);
  EXPECT_NEAR(m.upper[0], 0.7, 1e-12);
  EXPECT_NEAR(m.velocity_limit[0], 1.5, 1e-12);  // b's 3 rad/s at twice a's speed
  const auto [lo, hi] = m.jointRange(m.jointLink("b"));
  EXPECT_NEAR(lo, -1.5, 1e-12);
  EXPECT_NEAR(hi, 1.5, 1e-12);
}

TEST(Mimic, FrameAndComJacobiansMatchFiniteDifferences) {
  std::mt19937_64 rng(11);
  std::vector<RobotModel> models = {gripper()};
  int mimics = 0;
  for (int t = 0; t < 6; ++t) {
    models.push_back(test::randomTree(rng, 14, t % 2 == 0, /*mimics=*/true));
    for (const auto& l : models.back().links) mimics += l.mimic >= 0;
  }
  ASSERT_GT(mimics, 5);
  const double eps = 1e-7;
  for (const RobotModel& m : models) {
    RobotData d(m), d1(m);
    const Eigen::VectorXd q =
        randomConfiguration(m, rng, Eigen::Vector3d::Constant(-1), Eigen::Vector3d::Constant(1));
    forwardKinematics(m, d, q);
    const Eigen::Vector3d c0 = centerOfMass(m, d);
    Eigen::Matrix3Xd Jc;
    comJacobian(m, d, Jc);
    std::vector<Matrix6Xd> J(m.frames.size());
    for (size_t f = 0; f < m.frames.size(); ++f)
      frameJacobian(m, d, static_cast<int>(f), ReferenceFrame::kWorldAligned, J[f]);
    for (int i = 0; i < m.nv; ++i) {
      Eigen::VectorXd v = Eigen::VectorXd::Zero(m.nv);
      v[i] = eps;
      forwardKinematics(m, d1, integrate(m, q, v));
      for (size_t f = 0; f < m.frames.size(); ++f) {
        const Eigen::Vector3d lin = (d1.oMf[f].translation() - d.oMf[f].translation()) / eps;
        const Eigen::Vector3d ang =
            logSO3(d1.oMf[f].linear() * d.oMf[f].linear().transpose()) / eps;
        EXPECT_LT((J[f].col(i).head<3>() - lin).norm(), 1e-5) << m.frames[f].name << " col " << i;
        EXPECT_LT((J[f].col(i).tail<3>() - ang).norm(), 1e-5) << m.frames[f].name << " col " << i;
      }
      EXPECT_LT((Jc.col(i) - (centerOfMass(m, d1) - c0) / eps).norm(), 1e-5) << "com col " << i;
    }
  }
}

TEST(Mimic, BadMastersAreNamed) {
  auto error = [](const std::string& xml) {
    try {
      parseUrdf(xml, "gripper.urdf", ResourceLocator("."), false);
    } catch (const LoadError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(error(gripperUrdf("nope")).find("joint 'b': <mimic joint=\"nope\">: expected the name"),
            std::string::npos)
      << error(gripperUrdf("nope"));
  EXPECT_NE(error(gripperUrdf("c")).find("itself a mimic"), std::string::npos)
      << error(gripperUrdf("c"));
}

TEST(Mimic, AnEnvironmentDoorSetThroughJointsMovesItsMimic) {
  const std::string dir = test::tempDir("mimic_door");
  // Two leaves of a double door: the right one mirrors the left.
  test::writeFile(dir + "/doors.urdf", R"(<robot name="doors">
  <link name="frame"><collision><origin xyz="0 0 1"/><geometry><box size="0.1 0.1 2"/></geometry></collision></link>
  <link name="left"><collision><origin xyz="0.4 0 1"/><geometry><box size="0.8 0.04 2"/></geometry></collision></link>
  <link name="right"><collision><origin xyz="-0.4 0 1"/><geometry><box size="0.8 0.04 2"/></geometry></collision></link>
  <joint name="left_hinge" type="revolute"><parent link="frame"/><child link="left"/><origin xyz="-0.8 0 0"/>
    <axis xyz="0 0 1"/><limit lower="-2" upper="2" effort="1" velocity="1"/></joint>
  <joint name="right_hinge" type="revolute"><parent link="frame"/><child link="right"/><origin xyz="0.8 0 0"/>
    <axis xyz="0 0 1"/><limit lower="-2" upper="2" effort="1" velocity="1"/>
    <mimic joint="left_hinge" multiplier="-1"/></joint>
</robot>)");
  auto sceneWith = [&](const std::string& joint) {
    return test::writeFile(dir + "/s.yaml",
                           "robot: " + test::robotProfile() +
                               "\nenvironment:\n  - {name: doors, urdf: doors.urdf, pose: {xyz: "
                               "[3, 0, 0]}, joints: {" +
                               joint +
                               ": 1.5707963268}}\nstart: {base: [0, 0, 0]}\n"
                               "goal: {base: [1, 0, 0]}\n");
  };
  const scene::Scene s = scene::loadScene(sceneWith("left_hinge"));
  Eigen::Vector3d left, right;
  for (const auto& o : s.obstacles) {
    if (o.name == "doors/left") left = o.pose.translation();
    if (o.name == "doors/right") right = o.pose.translation();
  }
  // Opened by 90 degrees, the leaves swing to +y, mirror images about x = 3.
  EXPECT_NEAR(left.x(), 3 - 0.8, 1e-6);
  EXPECT_NEAR(left.y(), 0.4, 1e-6);
  EXPECT_NEAR(right.x(), 3 + 0.8, 1e-6);
  EXPECT_NEAR(right.y(), 0.4, 1e-6);
  try {
    scene::loadScene(sceneWith("right_hinge"));
    ADD_FAILURE() << "a mimic set through joints: was accepted";
  } catch (const LoadError& e) {
    EXPECT_NE(std::string(e.what()).find("set 'left_hinge' instead"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace glissade::model
