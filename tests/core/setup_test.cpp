#include "core/setup/robot_setup.h"

#include <gtest/gtest.h>

#include <algorithm>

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
