#include "core/scene/scene.h"
#include "core/scene/scene_writer.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/collision/queries.h"
#include "core/model/errors.h"
#include "core/model/kinematics.h"
#include "test_util.h"

namespace glissade::scene {
namespace {

using ::testing::HasSubstr;

class ShippedScene : public ::testing::TestWithParam<const char*> {};

TEST_P(ShippedScene, LoadsWithAValidStart) {
  const Scene s = loadScene(test::sourcePath(std::string("scenes/") + GetParam() + ".yaml"));
  EXPECT_GT(s.obstacles.size(), 0u);
  EXPECT_GT(s.visuals.size(), 0u);
  const collision::CollisionModel cm(s.robot, s.obstacles);
  EXPECT_GT(cm.obstacleTriangles(), 0u);  // environments are meshes
  model::RobotData rd(*s.robot);
  collision::CollisionData cd(cm);
  model::forwardKinematics(*s.robot, rd, s.start_configuration);
  collision::updatePlacements(cm, rd, cd);
  std::vector<collision::Contact> contacts;
  EXPECT_FALSE(collision::inCollision(cm, cd, &contacts))
      << (contacts.empty() ? "" : contacts[0].first + " vs " + contacts[0].second);
  EXPECT_GT(collision::minimumDistance(cm, cd).distance, 0.01);
}

INSTANTIATE_TEST_SUITE_P(Scenes, ShippedScene,
                         ::testing::Values("chairs", "cluttered", "apartment"));

TEST(Scene, ChairsGapIsNarrowerThanTheRobotWithArmsDown) {
  const Scene s = loadScene(test::sourcePath("scenes/chairs.yaml"));
  const collision::CollisionModel cm(s.robot, s.obstacles);
  model::RobotData rd(*s.robot);
  collision::CollisionData cd(cm);
  // Half-sitting, arms down, standing between the chairs: the arms hit the armrests.
  model::forwardKinematics(*s.robot, rd, s.robot->halfSittingAt(0, 0, 0));
  collision::updatePlacements(cm, rd, cd);
  std::vector<collision::Contact> contacts;
  EXPECT_TRUE(collision::inCollision(cm, cd, &contacts));
  bool arm = false;
  for (const auto& c : contacts) arm = arm || c.first.find("ARM") != std::string::npos;
  EXPECT_TRUE(arm);
}

TEST(Scene, HandGoalAndUrdfJointsAreRead) {
  const Scene s = loadScene(test::sourcePath("scenes/apartment.yaml"));
  EXPECT_EQ(s.goal.kind, Goal::Kind::kHand);
  EXPECT_EQ(s.goal.hand, "right");
  EXPECT_NEAR(s.goal.position.z(), 0.93, 1e-12);
}

class BadScene : public ::testing::Test {
 protected:
  std::string error(const std::string& body) {
    const std::string dir = test::tempDir("bad_scene");
    const std::string path =
        test::writeFile(dir + "/s.yaml", "robot: " + test::robotProfile() + "\n" + body);
    try {
      loadScene(path);
    } catch (const LoadError& e) {
      return e.what();
    }
    return "no error";
  }
  const std::string ok_ = "start: {base: [0, 0, 0]}\ngoal: {base: [1, 0, 0]}\n";
};

TEST_F(BadScene, ErrorsNameTheKeyAndWhatWasExpected) {
  EXPECT_EQ(error(ok_), "no error");
  EXPECT_THAT(error(ok_ + "planer: {}\n"), HasSubstr("one of the keys"));
  EXPECT_THAT(error("start: {base: [0, 0]}\ngoal: {base: [1, 0, 0]}\n"),
              HasSubstr("list of 3 finite numbers"));
  EXPECT_THAT(error(ok_ + "environment:\n  - {name: x, mesh: nowhere.obj}\n"),
              HasSubstr("nowhere.obj"));
  EXPECT_THAT(error(ok_ + "environment:\n  - {name: x, box: [1, -1, 1]}\n"), HasSubstr("positive"));
  EXPECT_THAT(error(ok_ + "environment:\n  - {name: x}\n"), HasSubstr("one of urdf, box"));
  EXPECT_THAT(error("start: {base: [0, 0, 0]}\ngoal: {hand: third, position: [1, 0, 1]}\n"),
              HasSubstr("third"));
  EXPECT_THAT(error("start: {configuration: {NOT_A_JOINT: 1}}\ngoal: {base: [1, 0, 0]}\n"),
              HasSubstr("NOT_A_JOINT"));
  EXPECT_THAT(error(ok_ + "environment:\n  - {name: c, urdf: " +
                    test::sourcePath("scenes/chairs/chairs.urdf") + ", joints: {door: 1}}\n"),
              HasSubstr("door"));
  EXPECT_THAT(error("goal: {base: [1, 0, 0]}\n"), HasSubstr("'start'"));
  // yaml-cpp alone would keep the first `walk:` and drop the second.
  EXPECT_THAT(
      error(ok_ + "walk: {duck: 0}\nwalk: {duck: 0.05}\n"),
      HasSubstr("s.yaml:5: 'walk': expected each key once in a map (it is also at line 4)"));
  EXPECT_THAT(error(ok_ + "walk: {duck: 0, duck: 0.05}\n"), HasSubstr(":4: 'duck'"));
}

// Impossible numbers are refused at load, naming the key and what was expected.
TEST_F(BadScene, ImpossibleNumbersAreRefused) {
  const std::string box = "environment:\n  - {name: x, box: [1, 1, 1], ";
  EXPECT_THAT(error(ok_ + box + "pose: {xyz: [.nan, 0, 0]}}\n"),
              HasSubstr("'xyz': expected a list of 3 finite numbers, got '.nan'"));
  EXPECT_THAT(error(ok_ + box + "pose: {xyz: [1e308, 0, 0]}}\n"), HasSubstr("within 1000 m"));
  EXPECT_THAT(error(ok_ + box + "pose: {rpy: [0, .inf, 0]}}\n"), HasSubstr("finite"));
  EXPECT_THAT(error(ok_ + box + "color: [2, 0, 0, 1]}\n"), HasSubstr("[0, 1]"));
  EXPECT_THAT(error(ok_ + "environment:\n  - {name: x, sphere: 0}\n"), HasSubstr("radius"));
  EXPECT_THAT(error(ok_ + "environment:\n  - {name: x, mesh: m.obj, scale: [1, 0, 1]}\n"),
              HasSubstr("non-zero"));
  EXPECT_THAT(error(ok_ + "planner: {timeout: -1}\n"),
              HasSubstr("'timeout': expected a positive number of seconds, got -1"));
  EXPECT_THAT(error(ok_ + "planner: {timeout: .inf}\n"), HasSubstr("'timeout'"));
  EXPECT_THAT(error(ok_ + "planner: {seed: -3}\n"), HasSubstr("'seed'"));
  EXPECT_THAT(error(ok_ + "planner: {seed: 1.5}\n"), HasSubstr("whole number"));
  EXPECT_THAT(error(ok_ + "planner: {margin: 0}\n"), HasSubstr("'margin'"));
  EXPECT_THAT(error(ok_ + "planner: {clearance: -0.1}\n"), HasSubstr("'clearance'"));
  EXPECT_THAT(error(ok_ + "planner: {bounds: [1, 0, -1, 2]}\n"), HasSubstr("xmin < xmax"));
  EXPECT_THAT(error(ok_ + "walk: {dt: 0}\n"), HasSubstr("'dt'"));
  EXPECT_THAT(error(ok_ + "walk: {single_support: .nan}\n"), HasSubstr("'single_support'"));
  EXPECT_THAT(error(ok_ + "walk: {dt: 0.05}\n"), HasSubstr("quarter of each support phase"));
  EXPECT_THAT(error("start: {base: [.nan, 0, 0]}\ngoal: {base: [1, 0, 0]}\n"), HasSubstr("finite"));
  EXPECT_THAT(error("start: {base: [0, 0, 0]}\ngoal: {hand: right, position: [1, .nan, 1]}\n"),
              HasSubstr("finite"));
  EXPECT_THAT(error("start: {configuration: {root_qx: 0, root_qy: 0, root_qz: 0, root_qw: 0}}\n"
                    "goal: {base: [1, 0, 0]}\n"),
              HasSubstr("zero length"));
  EXPECT_THAT(error(ok_ + "environment:\n  - {name: c, urdf: " +
                    test::sourcePath("scenes/chairs/chairs.urdf") + ", joints: {door: 1}}\n"),
              HasSubstr("door"));
  EXPECT_THAT(error(ok_ + "planner: {[a, b]: 1}\n"), HasSubstr("a name, not a list or map"));
}

TEST(Scene, EnvironmentUrdfJointsMoveTheirLinks) {
  const std::string dir = test::tempDir("drawer");
  test::writeFile(dir + "/cabinet.urdf", R"(<robot name="cabinet"><link name="body"/>
    <link name="drawer"><collision><geometry><box size="0.4 0.4 0.1"/></geometry></collision></link>
    <joint name="slide" type="prismatic"><parent link="body"/><child link="drawer"/>
      <origin xyz="0 0 0.5"/><axis xyz="1 0 0"/><limit lower="0" upper="0.4" effort="1" velocity="1"/>
    </joint></robot>)");
  auto load = [&](const std::string& joints) {
    return loadScene(test::writeFile(
        dir + "/s.yaml",
        "robot: " + test::robotProfile() +
            "\nenvironment:\n  - {name: cab, urdf: cabinet.urdf, pose: {xyz: [3, 0, 0]}" + joints +
            "}\nstart: {base: [0, 0, 0]}\ngoal: {base: [1, 0, 0]}\n"));
  };
  const Scene closed = load("");
  EXPECT_THROW(load(", joints: {slide: 0.5}"), LoadError);  // past its upper limit, 0.4
  const Scene open = load(", joints: {slide: 0.3}");
  ASSERT_EQ(closed.obstacles.size(), 1u);
  EXPECT_EQ(closed.obstacles[0].name, "cab/drawer");
  EXPECT_NEAR(closed.obstacles[0].pose.translation().x(), 3.0, 1e-12);
  EXPECT_NEAR(open.obstacles[0].pose.translation().x(), 3.3, 1e-12);
  EXPECT_NEAR(open.obstacles[0].pose.translation().z(), 0.5, 1e-12);
}

TEST(Scene, MissingRobotProfileIsNamed) {
  const std::string dir = test::tempDir("bad_robot");
  const std::string path = test::writeFile(
      dir + "/s.yaml", "robot: nothere.yaml\nstart: {base: [0, 0, 0]}\ngoal: {base: [1, 0, 0]}\n");
  try {
    loadScene(path);
    FAIL();
  } catch (const LoadError& e) {
    EXPECT_THAT(e.what(), HasSubstr("nothere.yaml"));
  }
}

}  // namespace
}  // namespace glissade::scene

namespace glissade::scene {
namespace {

// Everything the planner uses, compared to 1e-12.
void expectSameScene(const Scene& a, const Scene& b) {
  ASSERT_EQ(a.obstacles.size(), b.obstacles.size());
  for (size_t i = 0; i < a.obstacles.size(); ++i) {
    EXPECT_EQ(a.obstacles[i].name, b.obstacles[i].name);
    EXPECT_TRUE(a.obstacles[i].pose.isApprox(b.obstacles[i].pose, 1e-12)) << a.obstacles[i].name;
    EXPECT_TRUE(a.obstacles[i].geometry.size.isApprox(b.obstacles[i].geometry.size));
  }
  ASSERT_EQ(a.visuals.size(), b.visuals.size());
  for (size_t i = 0; i < a.visuals.size(); ++i) {
    EXPECT_EQ(a.visuals[i].object, b.visuals[i].object);
    EXPECT_EQ(a.visuals[i].geometry.color, b.visuals[i].geometry.color);
  }
  EXPECT_TRUE(a.start_configuration.isApprox(b.start_configuration, 1e-12));
  EXPECT_EQ(static_cast<int>(a.goal.kind), static_cast<int>(b.goal.kind));
  EXPECT_TRUE(a.goal.position.isApprox(b.goal.position));
  EXPECT_EQ(a.goal.base.yaw, b.goal.base.yaw);
  EXPECT_EQ(a.planner.seed, b.planner.seed);
  EXPECT_EQ(a.planner.clearance, b.planner.clearance);
  EXPECT_EQ(a.planner.bounds_hi, b.planner.bounds_hi);
  EXPECT_EQ(a.planner.yaw_lo, b.planner.yaw_lo);
  EXPECT_EQ(a.walk.single_support, b.walk.single_support);
  EXPECT_EQ(a.walk.step_x, b.walk.step_x);
  EXPECT_EQ(a.walk.step_y, b.walk.step_y);
  EXPECT_EQ(a.walk.step_yaw, b.walk.step_yaw);
  EXPECT_EQ(a.walk.zmp_edge, b.walk.zmp_edge);
}

TEST_P(ShippedScene, SavesAndReloadsElsewhereUnchanged) {
  const Scene s = loadScene(test::sourcePath(std::string("scenes/") + GetParam() + ".yaml"));
  const std::string file = test::tempDir("save") + "/sub/" + GetParam() + ".yaml";
  std::filesystem::create_directories(std::filesystem::path(file).parent_path());
  saveScene(s, file);
  const Scene t = loadScene(file);  // paths were rewritten for the new folder
  expectSameScene(s, t);
  EXPECT_EQ(sceneYaml(t, file), sceneYaml(s, file));  // a second save changes nothing
}

TEST(SceneEdit, MovedAndAddedObjectsRebuildTheEnvironment) {
  Scene s = loadScene(test::sourcePath("scenes/cluttered.yaml"));
  const size_t n = s.obstacles.size();
  ObjectSpec box;
  box.name = "added";
  box.geometry.shape = model::Geometry::Shape::Box;
  box.geometry.size = Eigen::Vector3d(0.2, 0.3, 0.4);
  box.pose.translation() = Eigen::Vector3d(1, 2, 0.2);
  box.pose.linear() = Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  s.objects.push_back(box);
  s.objects[0].pose.translation().x() += 0.5;
  rebuildEnvironment(s);
  ASSERT_EQ(s.obstacles.size(), n + 1);
  EXPECT_EQ(s.visuals.back().object, static_cast<int>(s.objects.size()) - 1);
  EXPECT_TRUE(s.obstacles.back().pose.isApprox(box.pose));
  const std::string file = test::tempDir("edit") + "/edited.yaml";
  saveScene(s, file);
  expectSameScene(s, loadScene(file));
}

}  // namespace
}  // namespace glissade::scene

namespace glissade::scene {
namespace {

// An object's collision key: its mesh checked as its hull, written back by saveScene; a bad
// value names the key.
TEST(Scene, AnObjectMayAskForItsMeshesAsHulls) {
  const std::string dir = test::tempDir("scene_collision");
  const std::string mesh = test::sourcePath("resources/robots/osprey/meshes/pelvis.dae");
  auto write = [&](const std::string& value) {
    return test::writeFile(dir + "/s.yaml",
                           "robot: " + test::robotProfile() +
                               "\nenvironment:\n  - { name: u, mesh: " + mesh +
                               ", pose: { xyz: [2, 0, 1] }, collision: " + value +
                               " }\nstart: { base: [0, 0, 0] }\ngoal: { base: [1, 0, 0] }\n");
  };
  const Scene exact = loadScene(write("exact"));
  const Scene hull = loadScene(write("hull"));
  ASSERT_EQ(hull.obstacles.size(), 1u);
  EXPECT_TRUE(exact.obstacles[0].geometry.pieces.empty());
  ASSERT_EQ(hull.obstacles[0].geometry.pieces.size(), 1u);
  EXPECT_EQ(hull.objects[0].collision, model::CollisionGeometry::Hull);
  // What is drawn stays the mesh as written.
  EXPECT_EQ(hull.visuals[0].geometry.mesh, exact.obstacles[0].geometry.mesh);
  saveScene(hull, dir + "/saved.yaml");
  EXPECT_EQ(loadScene(dir + "/saved.yaml").objects[0].collision, model::CollisionGeometry::Hull);
  try {
    loadScene(write("convex"));
    FAIL() << "expected a LoadError";
  } catch (const LoadError& e) {
    EXPECT_NE(std::string(e.what()).find("environment[0].collision"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace glissade::scene
