// verify and simulate against the robot's effort limits (issue 41), on the real binary.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>

#include "cli_run.h"
#include "test_util.h"

namespace {

std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Kestrel's walk between the chairs, and the same scene with Kestrel's published limits divided.
struct Weakened {
  std::string dir, scene, weak_scene;
};

Weakened weakened(double divide) {
  Weakened w;
  w.dir = glissade::test::tempDir("torque");
  w.scene = glissade::test::sourcePath("scenes/kestrel_chairs.yaml");
  const std::string robot = glissade::test::sourcePath("resources/robots/kestrel");
  std::string urdf = slurp(robot + "/urdf/kestrel.urdf"), out;
  const std::regex effort("effort=\"([0-9.]+)\"");
  std::sregex_iterator it(urdf.begin(), urdf.end(), effort), end;
  size_t last = 0;
  for (; it != end; ++it) {
    out += urdf.substr(last, it->position() - last);
    out += "effort=\"" + std::to_string(std::stod((*it)[1]) / divide) + "\"";
    last = it->position() + it->length();
  }
  out += urdf.substr(last);
  glissade::test::writeFile(w.dir + "/weak.urdf", out);
  std::string profile = slurp(robot + "/kestrel.yaml");
  profile = std::regex_replace(profile, std::regex("urdf: urdf/kestrel.urdf"),
                               "urdf: " + w.dir + "/weak.urdf");
  profile = std::regex_replace(profile, std::regex("kestrel_description: \\."),
                               "kestrel_description: " + robot);
  glissade::test::writeFile(w.dir + "/weak.yaml", profile);
  std::string scene = slurp(w.scene);
  scene = std::regex_replace(scene, std::regex("robot: .*"), "robot: " + w.dir + "/weak.yaml");
  scene = std::regex_replace(scene, std::regex("urdf: chairs/"),
                             "urdf: " + glissade::test::sourcePath("scenes/chairs/"));
  w.weak_scene = glissade::test::writeFile(w.dir + "/weak_chairs.yaml", scene);
  return w;
}

}  // namespace

// The same walk passes verify with Kestrel's published limits and fails, naming the joint and
// the limit, where they are a third; the peaks are in the JSON either way.
TEST(CliTorques, VerifyHoldsAWalkToPublishedEffortLimits) {
  const Weakened w = weakened(3);
  ASSERT_EQ(run("plan " + w.scene + " --out " + w.dir + kByWork).code, 0);
  const std::string walk = w.dir + "/walk.csv";
  const CliRun ok = run("verify " + w.scene + " " + walk);
  EXPECT_EQ(ok.code, 0) << ok.err;
  EXPECT_NE(ok.out.find("joint torques, peak against effort limit (published)"), std::string::npos)
      << ok.out;
  const CliRun weak = run("verify " + w.weak_scene + " " + walk);
  EXPECT_EQ(weak.code, 1);
  EXPECT_NE(weak.err.find("needs"), std::string::npos) << weak.err;
  EXPECT_NE(weak.err.find("effort limit (profile effort_limits: published)"), std::string::npos)
      << weak.err;
  const nlohmann::json j =
      nlohmann::json::parse(run("verify " + w.scene + " " + walk + " --json").out);
  ASSERT_FALSE(j["torques"].empty());
  EXPECT_LE(j["torques"][0]["ratio"].get<double>(), 1);
  EXPECT_GT(j["torques"][0]["peak"].get<double>(), 0);
  EXPECT_EQ(j["effort_limits"], "published");
}

// Where the walk would need more than a joint's published effort, stage 2 walks that stretch
// again with shorter, slower steps: with Kestrel's limits cut to 1 / 2.3 (its knee below what
// the chairs' walk asks), the plan still succeeds, takes longer, and verify finds every joint
// within its limit.
TEST(CliTorques, StageTwoSlowsTheWalkWhereAJointWouldExceedItsLimit) {
  const Weakened w = weakened(2.3);
  const std::string strong = w.dir + "/strong", weak = w.dir + "/weak";
  ASSERT_EQ(run("plan " + w.scene + " --out " + strong + kByWork).code, 0);
  const CliRun planned = run("plan " + w.weak_scene + " --out " + weak + kByWork);
  ASSERT_EQ(planned.code, 0) << planned.err;
  const CliRun before = run("verify " + w.weak_scene + " " + strong + "/walk.csv");
  EXPECT_EQ(before.code, 1) << "the unweakened walk should exceed the weakened limits";
  const CliRun after = run("verify " + w.weak_scene + " " + weak + "/walk.csv --json");
  ASSERT_EQ(after.code, 0) << after.err;
  const nlohmann::json j = nlohmann::json::parse(after.out);
  EXPECT_LE(j["torques"][0]["ratio"].get<double>(), 1);
  const auto duration = [](const std::string& dir) {
    return nlohmann::json::parse(slurp(dir + "/report.json"))["walk_duration"].get<double>();
  };
  EXPECT_GT(duration(weak), duration(strong));
}
