// The gait: profile walk: keys over values scaled from the robot's own dimensions.
#include "core/model/gait.h"

#include <gtest/gtest.h>

#include "core/model/errors.h"
#include "core/model/robot_loader.h"
#include "core/scene/scene.h"
#include "test_util.h"

namespace glissade::model {
namespace {

// hrp2c's profile without its walk: keys (and `extra` appended).
std::string profileWithout(const std::string& dir, const std::string& extra = "") {
  const std::string hrp = test::sourcePath("resources/robots/hrp2c");
  return test::writeFile(
      dir + "/p.yaml",
      "name: p\nurdf: " + hrp + "/urdf/hrp2c.urdf\nsrdf: " + hrp + "/srdf/hrp2c.srdf\n" +
          "packages: {hrp2c: " + hrp +
          "}\nfeet:\n  left: {link: LLEG_LINK5, sole_center: [0.01, 0, -0.105], sole_size: "
          "[0.24, 0.14]}\n  right: {link: RLEG_LINK5, sole_center: [0.01, 0, -0.105], "
          "sole_size: [0.24, 0.14]}\n" +
          extra);
}

TEST(Gait, DefaultsScaleWithTheRobotsLegsFeetAndCom) {
  const RobotModelPtr m = loadRobot(profileWithout(test::tempDir("gait")));
  const double L = legLength(*m);
  EXPECT_NEAR(L, 0.705, 1e-3);  // hip joint to sole, legs straight: 0.3 + 0.3 + 0.105
  const Gait& g = m->gait;
  EXPECT_NEAR(g.step_x[1], 0.28 * L, 1e-12);
  EXPECT_NEAR(g.step_x[0], -0.28 * L, 1e-12);
  // Feet 0.19 m apart in half-sitting: the right foot lands 0.19 -+ 0.06 m to the right.
  EXPECT_NEAR(g.step_y[0], -0.25, 1e-3);
  EXPECT_NEAR(g.step_y[1], -0.13, 1e-3);
  EXPECT_NEAR(g.step_height, 0.07 * L, 1e-12);
  EXPECT_NEAR(g.single_support, 0.75, 0.01);  // 2.6 sqrt(zc / g) at zc = 0.81 m
  EXPECT_NEAR(g.double_support, 0.10, 0.01);
  EXPECT_NEAR(g.zmp_edge, 0.02, 1e-12);  // a seventh of the 0.14 m sole
  // The shipped profile states HRP-2's own figures instead.
  const RobotModelPtr hrp = loadRobot(test::robotProfile());
  EXPECT_EQ(hrp->gait.step_x, Eigen::Vector2d(-0.2, 0.2));
  EXPECT_EQ(hrp->gait.single_support, 0.75);
}

TEST(Gait, ProfileAndSceneKeysOverrideAndBadOnesAreNamed) {
  const std::string dir = test::tempDir("gait_keys");
  const RobotModelPtr m =
      loadRobot(profileWithout(dir, "walk: {step_x: [-0.1, 0.15], single_support: 0.9}\n"));
  EXPECT_EQ(m->gait.step_x, Eigen::Vector2d(-0.1, 0.15));
  EXPECT_EQ(m->gait.single_support, 0.9);
  EXPECT_NEAR(m->gait.step_height, 0.07 * legLength(*m), 1e-12);  // not given: derived
  auto error = [&](const std::string& walk) {
    try {
      loadRobot(profileWithout(dir, walk));
    } catch (const LoadError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(error("walk: {step_y: [-0.2, 0.1]}\n").find("'step_y'"), std::string::npos);
  EXPECT_NE(error("walk: {step_x: [0.2, -0.2]}\n").find("'step_x'"), std::string::npos);
  EXPECT_NE(error("walk: {zmp_edge: 0.09}\n").find("half the sole width"), std::string::npos);
  EXPECT_NE(error("walk: {stride: 0.3}\n").find("stride"), std::string::npos);
  // A scene's walk: keys go over the robot's.
  const scene::Scene s = scene::loadScene(
      test::writeFile(dir + "/s.yaml", "robot: " + profileWithout(dir) +
                                           "\nstart: {base: [0, 0, 0]}\ngoal: {base: [1, 0, 0]}\n"
                                           "walk: {step_yaw: [-0.5, 0.05]}\n"));
  EXPECT_EQ(s.walk.step_yaw, Eigen::Vector2d(-0.5, 0.05));
  EXPECT_EQ(s.walk.step_x, s.robot->gait.step_x);
}

// Planner margins: the profile's walk: keys are a scene's defaults; its planner: keys win.
TEST(Gait, PlannerMarginsComeFromTheProfileUnlessTheSceneSetsThem) {
  const std::string dir = test::tempDir("gait_margins");
  const std::string profile = profileWithout(dir, "walk: {clearance: 0.008, margin: 0.002}\n");
  const std::string task = "\nstart: {base: [0, 0, 0]}\ngoal: {base: [1, 0, 0]}\n";
  const scene::Scene s =
      scene::loadScene(test::writeFile(dir + "/s.yaml", "robot: " + profile + task));
  EXPECT_EQ(s.planner.clearance, 0.008);
  EXPECT_EQ(s.planner.margin, 0.002);
  const scene::Scene t = scene::loadScene(test::writeFile(
      dir + "/t.yaml", "robot: " + profile + task + "planner: {clearance: 0.003}\n"));
  EXPECT_EQ(t.planner.clearance, 0.003);
  EXPECT_EQ(t.planner.margin, 0.002);
  try {
    loadRobot(profileWithout(dir, "walk: {margin: 0}\n"));
    FAIL() << "a zero margin was accepted";
  } catch (const LoadError& e) {
    EXPECT_NE(std::string(e.what()).find("walk.margin"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace glissade::model
