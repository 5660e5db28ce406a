#include "core/model/robot_loader.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/collision/queries.h"
#include "core/model/errors.h"
#include "core/model/kinematics.h"
#include "test_util.h"

namespace glissade::model {
namespace {

using ::testing::HasSubstr;

std::string loadError(const std::string& profile) {
  try {
    loadRobot(profile);
  } catch (const LoadError& e) {
    return e.what();
  }
  return "no error";
}

TEST(ShippedRobot, MatchesTheHrp2Figures) {
  const RobotModelPtr m = loadRobot(test::robotProfile());
  EXPECT_EQ(m->actuatedJoints(), 30);
  EXPECT_EQ(m->nv, 36);
  EXPECT_EQ(m->nq, 37);
  EXPECT_NEAR(m->totalMass(), 58, 2);
  RobotData d(*m);
  forwardKinematics(*m, d, m->half_sitting);
  EXPECT_NEAR(centerOfMass(*m, d).z(), 0.81, 0.01);
  EXPECT_NEAR(m->half_sitting[2], 0.6487, 1e-3);
  for (int s : {kLeft, kRight}) {
    const Eigen::Isometry3d& sole = d.oMf[m->feet[s].frame];
    EXPECT_NEAR(sole.translation().z(), 0, 1e-9);
    EXPECT_NEAR(sole.linear()(2, 2), 1, 1e-9);  // flat
    EXPECT_NEAR(m->feet[s].sole_size.x(), 0.24, 1e-9);
  }
  EXPECT_EQ(m->q_names[0], "root_x");
  EXPECT_EQ(m->q_names[6], "root_qw");
  EXPECT_EQ(m->locked_joints.size(), 2u);
}

TEST(ShippedRobot, HasNoSelfCollisionInHalfSitting) {
  const RobotModelPtr m = loadRobot(test::robotProfile());
  const collision::CollisionModel cm(m, {});
  RobotData d(*m);
  collision::CollisionData cd(cm);
  forwardKinematics(*m, d, m->half_sitting);
  collision::updatePlacements(cm, d, cd);
  std::vector<collision::Contact> contacts;
  EXPECT_FALSE(collision::inCollision(cm, cd, &contacts));
  EXPECT_TRUE(contacts.empty());
  // Every collision shape is a mesh, so the BVH path is the one exercised.
  for (const auto& l : m->links)
    for (const auto& g : l.collisions) EXPECT_EQ(g.shape, Geometry::Shape::Mesh);
}

TEST(ShippedRobot, AdjacentLinksAreNeverPaired) {
  const RobotModelPtr m = loadRobot(test::robotProfile());
  const int thigh = m->linkIndex("LLEG_LINK2"), shank = m->linkIndex("LLEG_LINK3");
  EXPECT_TRUE(collisionPairDisabled(*m, thigh, shank));
  EXPECT_TRUE(collisionPairDisabled(*m, m->linkIndex("BODY"), thigh));  // from the SRDF
  EXPECT_FALSE(collisionPairDisabled(*m, thigh, m->linkIndex("RLEG_LINK2")));
}

class BadProfile : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = test::tempDir("bad_profile");
    test::writeFile(dir_ + "/ok.urdf", R"(<robot name="r">
      <link name="base"/><link name="foot_l"/><link name="foot_r"/>
      <joint name="jl" type="revolute"><parent link="base"/><child link="foot_l"/>
        <axis xyz="0 1 0"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
      <joint name="jr" type="revolute"><parent link="base"/><child link="foot_r"/>
        <axis xyz="0 1 0"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
    </robot>)");
  }
  std::string profile(const std::string& urdf, const std::string& extra = "") {
    return test::writeFile(dir_ + "/p.yaml",
                           "name: r\nurdf: " + urdf +
                               "\nfeet:\n  left: {link: foot_l, sole_center: [0,0,0], "
                               "sole_size: [0.2, 0.1]}\n  right: {link: foot_r, "
                               "sole_center: [0,0,0], sole_size: [0.2, 0.1]}\n" +
                               extra);
  }
  std::string dir_;
};

TEST_F(BadProfile, GoodMinimalProfileLoads) {
  const RobotModelPtr m = loadRobot(profile("ok.urdf"));
  EXPECT_EQ(m->nq, 9);
}

TEST_F(BadProfile, MalformedXmlNamesTheFile) {
  test::writeFile(dir_ + "/bad.urdf", "<robot name=\"r\"><link name=\"a\"></robot>");
  const std::string e = loadError(profile("bad.urdf"));
  EXPECT_THAT(e, HasSubstr("bad.urdf"));
  EXPECT_THAT(e, HasSubstr("not a valid URDF"));
}

TEST_F(BadProfile, JointWithoutLimitIsNamed) {
  test::writeFile(dir_ + "/nolimit.urdf",
                  R"(<robot name="r"><link name="base"/><link name="foot_l"/>
    <link name="foot_r"/><joint name="jl" type="fixed"><parent link="base"/><child link="foot_l"/></joint>
    <joint name="broken" type="revolute"><parent link="base"/><child link="foot_r"/></joint></robot>)");
  const std::string e = loadError(profile("nolimit.urdf"));
  EXPECT_THAT(e, HasSubstr("nolimit.urdf"));
  EXPECT_THAT(e, HasSubstr("broken"));
}

TEST_F(BadProfile, MissingMeshNamesTheUriAndTheRootsSearched) {
  test::writeFile(dir_ + "/mesh.urdf", R"(<robot name="r"><link name="base">
    <collision><geometry><mesh filename="package://nowhere/meshes/foot.stl"/></geometry></collision>
    </link><link name="foot_l"/><link name="foot_r"/>
    <joint name="jl" type="fixed"><parent link="base"/><child link="foot_l"/></joint>
    <joint name="jr" type="fixed"><parent link="base"/><child link="foot_r"/></joint></robot>)");
  const std::string e = loadError(profile("mesh.urdf", "packages: {nowhere: ./pkgroot}\n"));
  EXPECT_THAT(e, HasSubstr("package://nowhere/meshes/foot.stl"));
  EXPECT_THAT(e, HasSubstr("pkgroot"));
  EXPECT_THAT(e, HasSubstr("link 'base'"));
  EXPECT_THAT(e, HasSubstr("not found"));
  // The package exists but lacks the file: the file is named, not the package.
  std::filesystem::create_directories(dir_ + "/pkgroot/meshes");
  const std::string f = loadError(profile("mesh.urdf", "packages: {nowhere: ./pkgroot}\n"));
  EXPECT_THAT(f, HasSubstr("package 'nowhere' has no file 'meshes/foot.stl'"));
  EXPECT_THAT(f, HasSubstr("pkgroot/meshes/foot.stl"));
}

// A package as published: the URDF in its urdf/ folder names meshes by package://, and the
// package is the folder above whose package.xml says so (its folder named otherwise).
TEST(ResourceLocator, FindsThePackageAFileSitsIn) {
  const std::string dir = test::tempDir("package_layout") + "/my_robot_description-1.2";
  test::writeFile(dir + "/package.xml",
                  "<package format=\"2\"><name>my_robot_description</name></package>\n");
  test::writeFile(dir + "/meshes/foot.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  const ResourceLocator in_urdf(dir + "/urdf");
  EXPECT_EQ(in_urdf.resolve("package://my_robot_description/meshes/foot.obj"),
            dir + "/meshes/foot.obj");
  EXPECT_THROW(in_urdf.resolve("package://other_description/meshes/foot.obj"), LoadError);
}

TEST_F(BadProfile, YamlSyntaxErrorNamesTheLine) {
  const std::string p =
      test::writeFile(dir_ + "/syntax.yaml", "name: r\nurdf: ok.urdf\nfeet: [unclosed\n");
  const std::string e = loadError(p);
  EXPECT_THAT(e, HasSubstr("syntax.yaml:"));
  EXPECT_THAT(e, HasSubstr("YAML syntax error"));
}

TEST_F(BadProfile, UnknownFootLinkIsNamed) {
  const std::string p =
      test::writeFile(dir_ + "/foot.yaml",
                      "name: r\nurdf: ok.urdf\nfeet:\n  left: {link: "
                      "NOPE, sole_center: [0,0,0], sole_size: [0.2, 0.1]}\n  right: "
                      "{link: foot_r, sole_center: [0,0,0], sole_size: [0.2, 0.1]}\n");
  const std::string e = loadError(p);
  EXPECT_THAT(e, HasSubstr("foot.yaml:4"));
  EXPECT_THAT(e, HasSubstr("NOPE"));
}

TEST_F(BadProfile, WrongShapesAndKeysAreExplained) {
  EXPECT_THAT(loadError(profile("ok.urdf", "half_sitting: {jl: abc}\n")),
              HasSubstr("expected a finite number"));
  EXPECT_THAT(loadError(profile("ok.urdf", "half_sitting: {nojoint: 0.1}\n")),
              HasSubstr("nojoint"));
  EXPECT_THAT(loadError(profile("ok.urdf", "hand: {}\n")), HasSubstr("one of the keys"));
  EXPECT_THAT(loadError(profile("ok.urdf", "half_sitting: {jl: 5}\n")),
              HasSubstr("outside its limits"));
  EXPECT_THAT(loadError(profile("missing.urdf")), HasSubstr("missing.urdf"));
  EXPECT_THAT(loadError(profile("ok.urdf", "half_sitting: {jl: .nan}\n")), HasSubstr("finite"));
  EXPECT_THAT(loadError(profile("ok.urdf", "locked_joints: [[jl]]\n")),
              HasSubstr("a name, not a list or map"));
}

// effort_limits says what the URDF's efforts are worth: placeholders unless it says published.
TEST_F(BadProfile, EffortLimitsArePlaceholdersUnlessPublished) {
  EXPECT_FALSE(loadRobot(profile("ok.urdf"))->effort_limits_published);
  EXPECT_FALSE(
      loadRobot(profile("ok.urdf", "effort_limits: placeholder\n"))->effort_limits_published);
  EXPECT_TRUE(loadRobot(profile("ok.urdf", "effort_limits: published\n"))->effort_limits_published);
  const std::string e = loadError(profile("ok.urdf", "effort_limits: real\n"));
  EXPECT_THAT(e, HasSubstr("effort_limits"));
  EXPECT_THAT(e, HasSubstr("published or placeholder"));
}

// A URDF's numbers must describe a possible robot: finite poses, masses that are not negative,
// inertias with non-negative principal moments, positive shapes, finite limits.
TEST_F(BadProfile, ImpossibleUrdfNumbersAreNamed) {
  auto urdf = [&](const std::string& base_link, const std::string& joint) {
    test::writeFile(dir_ + "/bad_numbers.urdf", "<robot name=\"r\">" + base_link +
                                                    R"(<link name="foot_l"/><link name="foot_r"/>
      <joint name="jl" type="fixed"><parent link="base"/><child link="foot_l"/></joint>
      <joint name="jr" type="revolute"><parent link="base"/><child link="foot_r"/>)" +
                                                    joint + "</joint></robot>");
    return loadError(profile("bad_numbers.urdf"));
  };
  const std::string limit = R"(<limit lower="-1" upper="1" effort="1" velocity="1"/>)";
  const std::string inertia = R"(<inertia ixx="1" iyy="1" izz="1" ixy="0" ixz="0" iyz="0"/>)";
  EXPECT_THAT(
      urdf(R"(<link name="base"><inertial><mass value="-2"/>)" + inertia + "</inertial></link>",
           limit),
      HasSubstr("<mass>"));
  EXPECT_THAT(
      urdf(R"(<link name="base"><inertial><mass value="2"/>)"
           R"(<inertia ixx="1" iyy="-1" izz="1" ixy="0" ixz="0" iyz="0"/></inertial></link>)",
           limit),
      HasSubstr("positive semi-definite"));
  EXPECT_THAT(urdf(R"(<link name="base"><collision><geometry><box size="1 0 1"/></geometry>)"
                   "</collision></link>",
                   limit),
              HasSubstr("positive, finite dimensions"));
  EXPECT_THAT(urdf(R"(<link name="base"/>)",
                   R"(<limit lower="-1e300" upper="1" effort="1" velocity="1"/>)"),
              HasSubstr("within +-1e6"));
  const std::string e = urdf(R"(<link name="base"/>)", R"(<origin xyz="0 nan 0"/>)" + limit);
  EXPECT_THAT(e, HasSubstr("joint [jr]"));  // urdfdom itself refuses it, naming the joint
  EXPECT_THAT(e, HasSubstr("[nan]"));
}

}  // namespace
}  // namespace glissade::model
