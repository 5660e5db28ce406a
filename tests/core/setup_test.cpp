#include "core/setup/robot_setup.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <sstream>

#include "core/collision/queries.h"
#include "core/constraints/stance.h"
#include "core/model/configuration.h"
#include "core/model/errors.h"
#include "core/model/kinematics.h"
#include "core/model/robot_loader.h"
#include "test_util.h"

namespace glissade::setup {
namespace {

std::vector<std::string> sorted(std::vector<std::string> v) {
  std::sort(v.begin(), v.end());
  return v;
}

// What setup-robot proposes from the URDF alone agrees with the profile shipped for the robot.
void expectMatchesProfile(const RobotProposal& p, const std::string& profile) {
  const model::RobotModelPtr m = model::loadRobot(profile);
  for (int s : {model::kLeft, model::kRight}) {
    EXPECT_EQ(p.feet[s].link, m->links[m->feet[s].link].name) << s;
    EXPECT_LT((p.feet[s].sole_center - m->feet[s].sole_center).norm(), 1e-6) << s;
    EXPECT_LT((p.feet[s].sole_size - m->feet[s].sole_size).norm(), 1e-6) << s;
  }
  ASSERT_EQ(p.hands.size(), m->hands.size());
  for (const auto& h : p.hands) {
    const int i = m->handIndex(h.name);
    ASSERT_GE(i, 0) << h.name;
    EXPECT_EQ(h.link, m->links[m->hands[i].link].name);
    EXPECT_LT((h.point - m->hands[i].point).norm(), 0.02) << h.name;  // the hand's middle
  }
  std::vector<std::string> locked;
  for (int l : m->locked_joints) locked.push_back(m->links[l].joint_name);
  EXPECT_EQ(sorted(p.locked_joints), sorted(locked));
}

TEST(SetupRobot, KestrelFromItsUrdfAloneMatchesItsProfile) {
  SetupOptions o;
  o.samples = 500;
  const RobotProposal p =
      proposeProfile(test::sourcePath("resources/robots/kestrel/urdf/kestrel.urdf"), "", o);
  expectMatchesProfile(p, test::sourcePath("resources/robots/kestrel/kestrel.yaml"));
  EXPECT_NE(p.half_sitting_source.find("solved"), std::string::npos);
  // The shipped pairs (MoveIt-style adjacency through links without geometry) are among the
  // proposed adjacent ones.
  const model::RobotModelPtr m =
      model::loadRobot(test::sourcePath("resources/robots/kestrel/kestrel.yaml"));
  for (const auto& [a, b] : m->disabled_collisions) {
    const LinkPair ab{m->links[a].name, m->links[b].name}, ba{ab.second, ab.first};
    EXPECT_TRUE(std::count(p.adjacent.begin(), p.adjacent.end(), ab) +
                std::count(p.adjacent.begin(), p.adjacent.end(), ba))
        << ab.first << " - " << ab.second;
  }
}

TEST(SetupRobot, Hrp2cWithItsSrdfMatchesItsProfile) {
  SetupOptions o;
  o.samples = 200;
  const RobotProposal p =
      proposeProfile(test::sourcePath("resources/robots/hrp2c/urdf/hrp2c.urdf"),
                     test::sourcePath("resources/robots/hrp2c/srdf/hrp2c.srdf"), o);
  expectMatchesProfile(p, test::robotProfile());
  EXPECT_EQ(p.half_sitting_source, "SRDF group state 'half_sitting'");
}

// The written profile loads as it is: soles on z = 0, on the stance, no self-collision; the
// solved half-sitting bends the knees and lowers the CoM by the crouch asked for.
TEST(SetupRobot, WrittenProfileLoadsOnTheStanceWithoutSelfCollision) {
  SetupOptions o;
  o.samples = 300;
  const std::string urdf = test::sourcePath("resources/robots/kestrel/urdf/kestrel.urdf");
  const RobotProposal p = proposeProfile(urdf, "", o);
  const std::string path = test::tempDir("setup") + "/kestrel.yaml";
  test::writeFile(path, profileYaml(p, path));
  constraints::StanceReport stance;
  const model::RobotModelPtr m = constraints::loadRobotOnStance(path, &stance);
  EXPECT_FALSE(stance.failed);
  EXPECT_LT(stance.com_offset, 1e-5);
  // A proposal cannot know what the URDF's efforts are worth: it says so, and holds none.
  EXPECT_NE(profileYaml(p, path).find("effort_limits: placeholder"), std::string::npos);
  EXPECT_FALSE(m->effort_limits_published);
  model::RobotData d(*m);
  model::forwardKinematics(*m, d, m->half_sitting);
  for (int s : {model::kLeft, model::kRight}) {
    EXPECT_NEAR(d.oMf[m->feet[s].frame].translation().z(), 0, 1e-3);
    EXPECT_NEAR(d.oMf[m->feet[s].frame].linear()(2, 2), 1, 1e-9);
  }
  EXPECT_GT(m->half_sitting[m->links[m->jointLink("l_knee")].idx_q], 0.3);
  const collision::CollisionModel cm(m, {});
  collision::CollisionData cd(cm);
  collision::updatePlacements(cm, d, cd);
  std::vector<collision::Contact> contacts;
  EXPECT_FALSE(collision::inCollision(cm, cd, &contacts))
      << contacts.front().first << " - " << contacts.front().second;
  // Standing straight the CoM is higher by the crouch (0.08 leg lengths).
  model::RobotData z(*m);
  Eigen::VectorXd straight = model::neutral(*m);
  model::forwardKinematics(*m, z, straight);
  const double floor = z.oMf[m->feet[model::kLeft].frame].translation().z();
  EXPECT_NEAR((model::centerOfMass(*m, z).z() - floor) - model::centerOfMass(*m, d).z(),
              0.08 * model::legLength(*m), 1e-4);
  EXPECT_EQ(p.samples, 300);
  EXPECT_GT(p.never.size(), 0u);
}

// A box humanoid whose arms have `arm_joints` joints in a chain, then (when `fork`) two fingers
// branching off the last link, else one finger joint.
std::string boxHumanoid(const std::string& dir, int arm_joints, bool fork) {
  std::ostringstream u;
  auto link = [&](const std::string& name, const std::string& size, const std::string& at) {
    u << "<link name=\"" << name << "\"><inertial><mass value=\"1\"/><inertia ixx=\"0.01\" "
      << "iyy=\"0.01\" izz=\"0.01\" ixy=\"0\" ixz=\"0\" iyz=\"0\"/></inertial><collision><origin "
         "xyz=\""
      << at << "\"/><geometry><box size=\"" << size << "\"/></geometry></collision></link>\n";
  };
  auto joint = [&](const std::string& name, const std::string& parent, const std::string& child,
                   const std::string& xyz, const std::string& axis) {
    u << "<joint name=\"" << name << "\" type=\"revolute\"><parent link=\"" << parent
      << "\"/><child link=\"" << child << "\"/><origin xyz=\"" << xyz << "\"/><axis xyz=\"" << axis
      << "\"/><limit lower=\"-1\" upper=\"1.5\" effort=\"1\" velocity=\"1\"/></joint>\n";
  };
  u << "<robot name=\"boxy\">\n";
  link("body", "0.2 0.3 0.4", "0 0 0.2");
  for (const auto& [side, y] : {std::pair{"l", 0.1}, std::pair{"r", -0.1}}) {
    const std::string s = side, yy = std::to_string(y), ay = std::to_string(3 * y);
    link(s + "_thigh", "0.08 0.08 0.3", "0 0 -0.15");
    joint(s + "_hip", "body", s + "_thigh", "0 " + yy + " 0", "0 1 0");
    link(s + "_shin", "0.07 0.07 0.3", "0 0 -0.15");
    joint(s + "_knee", s + "_thigh", s + "_shin", "0 0 -0.32", "0 1 0");
    link(s + "_foot", "0.18 0.09 0.04", "0.02 0 -0.04");
    joint(s + "_ankle", s + "_shin", s + "_foot", "0 0 -0.32", "0 1 0");
    std::string parent = "body";
    for (int j = 0; j < arm_joints; ++j) {
      const std::string name = s + "_arm" + std::to_string(j);
      link(name, "0.05 0.05 0.05", "0 0 -0.03");
      joint(name + "_joint", parent, name, j == 0 ? "0 " + ay + " 0.35" : "0 0 -0.06",
            j % 2 ? "1 0 0" : "0 1 0");
      parent = name;
    }
    for (int f = 0; f < (fork ? 2 : 1); ++f) {
      const std::string name = s + "_finger" + std::to_string(f);
      link(name, "0.01 0.01 0.04", "0 0 -0.02");
      joint(name + "_joint", parent, name, "0." + std::to_string(f) + "2 0 -0.05", "1 0 0");
    }
  }
  u << "</robot>\n";
  return test::writeFile(dir + "/boxy.urdf", u.str());
}

// Wrists: where the fingers fork, however many joints come before; without a fork, the link
// after six joints (the one-finger gripper of hrp2c).
TEST(SetupRobot, WristIsWhereTheFingersForkElseAfterSixJoints) {
  const std::string dir = test::tempDir("setup_wrist");
  SetupOptions o;
  o.samples = 50;
  const RobotProposal seven = proposeProfile(boxHumanoid(dir, 7, true), "", o);
  ASSERT_EQ(seven.hands.size(), 2u);
  EXPECT_EQ(seven.hands[0].link, "l_arm6");
  EXPECT_EQ(seven.feet[0].link, "l_foot");
  EXPECT_NEAR(seven.feet[0].sole_size.x(), 0.18, 1e-6);
  EXPECT_EQ(sorted(seven.locked_joints),
            sorted({"l_finger0_joint", "l_finger1_joint", "r_finger0_joint", "r_finger1_joint"}));
  const RobotProposal one = proposeProfile(boxHumanoid(dir, 6, false), "", o);
  ASSERT_EQ(one.hands.size(), 2u);
  EXPECT_EQ(one.hands[1].link, "r_arm5");
  EXPECT_EQ(sorted(one.locked_joints), sorted({"l_finger0_joint", "r_finger0_joint"}));
}

TEST(SetupRobot, OneLeggedRobotIsRefusedNamingTheFile) {
  const std::string dir = test::tempDir("setup_bad");
  const std::string urdf = test::writeFile(dir + "/peg.urdf", R"(<robot name="peg">
    <link name="body"><collision><geometry><box size="0.2 0.2 0.2"/></geometry></collision></link>
    <link name="leg"><collision><origin xyz="0 0 -0.3"/><geometry><box size="0.1 0.1 0.4"/>
      </geometry></collision></link>
    <joint name="hip" type="revolute"><parent link="body"/><child link="leg"/><axis xyz="0 1 0"/>
      <limit lower="-1" upper="1" effort="1" velocity="1"/></joint></robot>)");
  try {
    proposeProfile(urdf, "");
    FAIL() << "a one-legged robot was accepted";
  } catch (const LoadError& e) {
    EXPECT_NE(std::string(e.what()).find(urdf), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("two feet"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace glissade::setup
