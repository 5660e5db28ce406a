// Runs the real glissade-cli binary and checks what it prints.
#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "cli_run.h"
#include "test_util.h"

namespace {

// The shipped robot from the origin to (goal_x, 0) past one environment object.
std::string sceneWithObject(const std::string& path, const std::string& object, double goal_x) {
  return glissade::test::writeFile(path, "robot: " + glissade::test::robotProfile() +
                                             "\nenvironment:\n  - " + object +
                                             "\nstart: {base: [0, 0, 0]}\ngoal: {base: [" +
                                             std::to_string(goal_x) + ", 0, 0]}\n");
}

TEST(Cli, CheckRobotReportsTheShippedHumanoid) {
  const CliRun r = run("check-robot --json " + glissade::test::robotProfile());
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["actuated_joints"], 30);
  EXPECT_EQ(j["nv"], 36);
  EXPECT_NEAR(j["mass"].get<double>(), 58, 2);
  EXPECT_NEAR(j["com_height"].get<double>(), 0.81, 0.01);
  EXPECT_NEAR(j["feet"]["left"]["lowest_z"].get<double>(), 0, 1e-3);
  EXPECT_NEAR(j["feet"]["right"]["lowest_z"].get<double>(), 0, 1e-3);
  EXPECT_TRUE(j["self_collisions"].empty());
  EXPECT_GT(j["load_seconds"].get<double>(), 0);
  // Its generated half-sitting has the CoM 9.5 mm off the support centre: projected, reported.
  EXPECT_NEAR(j["stance"]["before"]["com_offset"].get<double>(), 0.0095, 1e-3);
  EXPECT_TRUE(j["stance"]["projected"].get<bool>());
  EXPECT_NEAR(j["stance"]["com_moved"].get<double>(), 0.0095, 1e-3);
  EXPECT_LT(j["stance"]["point_moved"].get<double>(), 0.05);
  EXPECT_LT(j["stance"]["sole_moved"].get<double>(), 1e-4);
  const CliRun text = run("check-robot " + glissade::test::robotProfile());
  EXPECT_NE(text.out.find("projected onto the stance"), std::string::npos) << text.out;
}

TEST(Cli, CheckSceneReportsValidStartsOnEveryScene) {
  for (const char* s : {"chairs", "cluttered", "apartment"}) {
    const CliRun r = run("check-scene --json " +
                         glissade::test::sourcePath(std::string("scenes/") + s + ".yaml"));
    ASSERT_EQ(r.code, 0) << s << ": " << r.err;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_TRUE(j["start_valid"].get<bool>()) << s;
    EXPECT_TRUE(j["goal_valid"].get<bool>()) << s;
    EXPECT_TRUE(j["start_collisions"].empty());
    EXPECT_GT(j["start_clearance"].get<double>(), 0);
    EXPECT_GT(j["objects"].get<int>(), 0);
    EXPECT_GT(j["triangles"].get<int>(), 0);
  }
}

TEST(Cli, CheckSceneWritesItsReport) {
  const std::string out = glissade::test::tempDir("cli_out") + "/report.json";
  const CliRun r =
      run("check-scene " + glissade::test::sourcePath("scenes/chairs.yaml") + " --out " + out);
  ASSERT_EQ(r.code, 0) << r.err;
  std::ifstream in(out);
  const auto j = nlohmann::json::parse(in);
  EXPECT_TRUE(j["start_valid"].get<bool>());
  EXPECT_FALSE(std::filesystem::exists(out + ".tmp"));
}

TEST(Cli, BadInputExitsOneWithOneLine) {
  const std::string dir = glissade::test::tempDir("cli_bad");
  const std::string bad = glissade::test::writeFile(dir + "/bad.yaml", "robot: [\n");
  const CliRun r = run("check-scene " + bad);
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("bad.yaml"), std::string::npos);
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  const std::string goal_hit = glissade::test::writeFile(
      dir + "/hit.yaml",
      "robot: " + glissade::test::robotProfile() +
          "\nenvironment:\n  - {name: pillar, box: [0.3, 0.3, 2], pose: {xyz: [2, 0, 1]}}\n"
          "start: {base: [0, 0, 0]}\ngoal: {base: [2, 0, 0]}\n");
  const CliRun g = run("check-scene " + goal_hit);
  EXPECT_EQ(g.code, 1);
  EXPECT_NE(g.err.find("pillar"), std::string::npos) << g.err;
}

// A sliding path over a sill passes its feet through it, as stage 1 planned it; verify checks
// it so, and the walk against everything.
TEST(Cli, VerifiesAPathAndAWalkOverWhatTheFeetStepOver) {
  const std::string dir = glissade::test::tempDir("cli_step_over");
  const std::string scene = glissade::test::sourcePath("scenes/doorstep.yaml");
  ASSERT_EQ(run("plan " + scene + " --out " + dir + kByWork).code, 0);
  const CliRun path = run("verify " + scene + " " + dir + "/sliding_path.csv");
  EXPECT_EQ(path.code, 0) << path.err;
  const CliRun walk = run("verify " + scene + " " + dir + "/walk.csv --json");
  ASSERT_EQ(walk.code, 0) << walk.err;
  const auto j = nlohmann::json::parse(walk.out);
  EXPECT_GE(j["step_over_clearance"]["distance"].get<double>(), 0.02);
  EXPECT_EQ(j["step_over_clearance"]["obstacle"], "sill");
}

TEST(Cli, PlanThenVerifyASlidingPath) {
  const std::string dir = glissade::test::tempDir("cli_plan");
  const std::string scene = glissade::test::sourcePath("scenes/chairs.yaml");
  const CliRun r = run("plan " + scene + " --stage sliding --seed 2 --json --out " + dir + kByWork);
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["status"], "solved");
  EXPECT_EQ(j["seed"], 2);
  for (const char* k :
       {"message", "stage1_seconds", "path_length", "max_residual", "min_clearance", "stats"})
    EXPECT_TRUE(j.contains(k)) << k;
  EXPECT_LE(j["max_residual"].get<double>(), 1e-4);
  EXPECT_GT(j["min_clearance"].get<double>(), 0);
  std::ifstream report(dir + "/report.json");
  EXPECT_EQ(nlohmann::json::parse(report)["status"], "solved");
  std::ifstream csv(dir + "/sliding_path.csv");
  std::string header;
  std::getline(csv, header);
  EXPECT_EQ(header.rfind("s,root_x,root_y,root_z,root_qx,root_qy,root_qz,root_qw,", 0), 0u)
      << header;
  const CliRun v = run("verify " + scene + " " + dir + "/sliding_path.csv --json");
  ASSERT_EQ(v.code, 0) << v.err;
  EXPECT_TRUE(nlohmann::json::parse(v.out)["ok"].get<bool>());

  // Lift one configuration 5 mm off the floor: verify names the constraint (reached between
  // rows 5 and 6 already, where interpolation starts to lift) and exits 1.
  std::ifstream in(dir + "/sliding_path.csv");
  std::string line, text;
  for (int n = 0; std::getline(in, line); ++n) {
    if (n == 5) {
      std::vector<std::string> cells;
      std::stringstream ss(line);
      for (std::string c; std::getline(ss, c, ',');) cells.push_back(c);
      cells[3] = std::to_string(std::stod(cells[3]) + 0.005);  // root_z
      line.clear();
      for (size_t i = 0; i < cells.size(); ++i) line += (i ? "," : "") + cells[i];
    }
    text += line + "\n";
  }
  const std::string bad = glissade::test::writeFile(dir + "/lifted.csv", text);
  const CliRun b = run("verify " + scene + " " + bad);
  EXPECT_EQ(b.code, 1);
  EXPECT_NE(b.err.find("sole on floor"), std::string::npos) << b.err;
}

TEST(Cli, PlanReportsAnInvalidGoalAndWritesTheReport) {
  const std::string dir = glissade::test::tempDir("cli_goal");
  const std::string scene = sceneWithObject(
      dir + "/hit.yaml", "{name: pillar, box: [0.3, 0.3, 2], pose: {xyz: [2, 0, 1]}}", 2);
  const CliRun r = run("plan " + scene + " --out " + dir + "/out");
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("invalid_goal"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("pillar"), std::string::npos) << r.err;
  std::ifstream report(dir + "/out/report.json");
  EXPECT_EQ(nlohmann::json::parse(report)["status"], "invalid_goal");
  EXPECT_FALSE(std::filesystem::exists(dir + "/out/sliding_path.csv"));
}

// OMPL's atlas space as stage 1's search: its path is re-checked by the certified check, and a
// path that fails it is a failure that says so; the report names the planner.
TEST(Cli, PlanWithAnOmplConstrainedSpaceChecksItsPath) {
  const std::string out = glissade::test::tempDir("cli_ompl");
  const CliRun r = run("plan " + glissade::test::sourcePath("scenes/apartment.yaml") +
                       " --planner ompl-atlas --stage sliding --out " + out + kByWork);
  const auto j = nlohmann::json::parse(std::ifstream(out + "/report.json"));
  EXPECT_EQ(j["planner"], "ompl-atlas");
  if (r.code == 0) {
    EXPECT_EQ(j["status"], "solved");
    EXPECT_EQ(run("verify " + glissade::test::sourcePath("scenes/apartment.yaml") + " " + out +
                  "/sliding_path.csv")
                  .code,
              0);
  } else {
    const std::string message = j["message"];
    EXPECT_TRUE(message.find("fails the certified check") != std::string::npos ||
                message.find("no sliding path") != std::string::npos)
        << message;
  }
  EXPECT_EQ(run("plan --planner rrt x.yaml").code, 1);
}

TEST(Cli, BenchPrintsOneRowPerScene) {
  const CliRun r = run("bench " + glissade::test::sourcePath("scenes/chairs.yaml") +
                       " --trials 2 --json" + kByWork);
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j.size(), 1u);
  EXPECT_EQ(j[0]["scene"], "chairs");
  EXPECT_EQ(j[0]["successes"], 2);
  EXPECT_GT(j[0]["median_path_length"].get<double>(), 2.4);  // at least the 2.4 m walked
  EXPECT_LE(j[0]["min_stage1_seconds"].get<double>(), j[0]["median_stage1_seconds"].get<double>());
  EXPECT_GT(j[0]["median_walk_duration"].get<double>(), 10);
  EXPECT_GT(j[0]["median_real_time_factor"].get<double>(), 1);
}

// bench --edits: a plan followed through small edits, each new walk verified in its scene;
// the path comes before the walk, and the keys the issue names are there.
TEST(Cli, BenchEditsReportsTheLatencyOfFollowingEdits) {
  const CliRun r = run("bench " + glissade::test::sourcePath("scenes/chairs.yaml") +
                       " --edits 4 --json" + kByWork);
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["edits"], 4);
  EXPECT_EQ(j["unsound"], 0);
  EXPECT_EQ(j["repaired"].get<int>() + j["failed"].get<int>(), 4 - j["fell_back"].get<int>());
  EXPECT_GT(j["edit_path_seconds_median"].get<double>(), 0);
  EXPECT_LE(j["edit_path_seconds_median"].get<double>(),
            j["edit_walk_seconds_median"].get<double>());
  EXPECT_LE(j["edit_path_seconds_median"].get<double>(), j["edit_path_seconds_p95"].get<double>());
  EXPECT_LE(j["edit_walk_seconds_median"].get<double>(), j["edit_walk_seconds_p95"].get<double>());
}

// Width and height from a PNG's IHDR chunk, or {0, 0} if the file is not a PNG.
std::pair<int, int> pngSize(const std::string& file) {
  std::ifstream in(file, std::ios::binary);
  std::array<unsigned char, 24> h{};
  in.read(reinterpret_cast<char*>(h.data()), h.size());
  const unsigned char sig[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  if (!in || !std::equal(sig, sig + 8, h.begin())) return {0, 0};
  auto be = [&](int i) { return (h[i] << 24) | (h[i + 1] << 16) | (h[i + 2] << 8) | h[i + 3]; };
  return {be(16), be(20)};
}

// Splits a CSV line, applies f to its cells, joins them again.
std::string editCells(const std::string& line,
                      const std::function<void(std::vector<std::string>&)>& f) {
  std::vector<std::string> cells;
  std::stringstream ss(line);
  for (std::string c; std::getline(ss, c, ',');) cells.push_back(c);
  f(cells);
  std::string out;
  for (size_t i = 0; i < cells.size(); ++i) out += (i ? "," : "") + cells[i];
  return out;
}

// The paper's table: one Markdown row per scene and method, each with its successes and times
// (stage 1 here; Baselines.* walk them).
TEST(Cli, BenchTableComparesMethodsAsMarkdown) {
  const std::string apartment = glissade::test::sourcePath("scenes/apartment.yaml");
  const CliRun r =
      run("bench " + glissade::test::sourcePath("scenes/chairs.yaml") + " " + apartment +
          " --trials 1 --stage sliding --methods glissade,footsteps --table" + kByWork);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.out.rfind("| scene | method | solved | stage 1 mean s |", 0), 0u) << r.out;
  EXPECT_NE(r.out.find("| chairs | glissade | 1/1 |"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("| chairs | footsteps | 1/1 |"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("| apartment | footsteps | 0/1 | - | - |"), std::string::npos) << r.out;
  EXPECT_NE(r.err.find("apartment footsteps seed 1: invalid_goal"), std::string::npos) << r.err;
  const std::string out = glissade::test::tempDir("cli_footsteps");
  const CliRun p = run("plan " + glissade::test::sourcePath("scenes/chairs.yaml") +
                       " --method footsteps --stage sliding --out " + out);
  EXPECT_EQ(p.code, 0) << p.err;
  const auto j = nlohmann::json::parse(std::ifstream(out + "/report.json"));
  EXPECT_EQ(j["method"], "footsteps");
  EXPECT_TRUE(std::filesystem::exists(out + "/sliding_path.csv"));
  const CliRun bad = run("bench " + glissade::test::sourcePath("scenes/chairs.yaml") +
                         " --methods glissade,astar");
  EXPECT_EQ(bad.code, 1);
  EXPECT_NE(bad.err.find("'astar'"), std::string::npos) << bad.err;
}

// Both stages on the chairs: the walk is sound by verify's own checks, faces forward, and a
// stance foot moved by 1 mm in one row is caught.
TEST(Cli, PlanThenVerifyAWalk) {
  const std::string dir = glissade::test::tempDir("cli_walk");
  const std::string scene = glissade::test::sourcePath("scenes/chairs.yaml");
  const CliRun r = run("plan " + scene + " --seed 2 --json --out " + dir + " --screenshot " + dir +
                       "/s.png" + kByWork);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(pngSize(dir + "/s.png"), std::make_pair(1280, 720));
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["status"], "solved");
  for (const char* k : {"stage2_seconds", "walk_duration", "footsteps", "cuts", "max_task_residual",
                        "min_zmp_margin", "min_clearance", "path_min_clearance"})
    EXPECT_TRUE(j.contains(k)) << k;
  for (const char* task : {"feet", "com_xy", "com_z", "waist"})
    EXPECT_LE(j["max_task_residual"][task].get<double>(), 1e-5) << task;
  EXPECT_GT(j["min_zmp_margin"].get<double>(), 0);
  EXPECT_GT(j["min_clearance"].get<double>(), 0);
  EXPECT_GE(j["footsteps"].get<int>(), 12);  // 2.4 m in strides of at most 0.2 m

  std::ifstream in(dir + "/walk.csv");
  std::string walk_header;
  std::getline(in, walk_header);
  EXPECT_EQ(walk_header.rfind("t,root_x,root_y,root_z,root_qx,root_qy,root_qz,root_qw,", 0), 0u);
  const std::string tail =
      "com_x,com_y,com_z,zmp_ref_x,zmp_ref_y,zmp_cart_x,zmp_cart_y,zmp_x,zmp_y,support";
  ASSERT_GT(walk_header.size(), tail.size());
  EXPECT_EQ(walk_header.substr(walk_header.size() - tail.size()), tail);
  std::vector<std::string> rows;
  for (std::string line; std::getline(in, line);) rows.push_back(line);
  ASSERT_GT(rows.size(), 1000u);
  // Facing its direction of motion (+x) all along: yaw from the base quaternion.
  double max_yaw = 0;
  for (const auto& row : rows)
    editCells(row, [&](std::vector<std::string>& c) {
      const double qx = std::stod(c[4]), qy = std::stod(c[5]), qz = std::stod(c[6]),
                   qw = std::stod(c[7]);
      max_yaw = std::max(
          max_yaw, std::abs(std::atan2(2 * (qw * qz + qx * qy), 1 - 2 * (qy * qy + qz * qz))));
    });
  EXPECT_LT(max_yaw, 0.36);
  std::ifstream steps(dir + "/footsteps.csv");
  std::string steps_header;
  std::getline(steps, steps_header);
  EXPECT_EQ(steps_header, "step,foot,x,y,yaw,s,t_lift,t_land,height,rise");

  // The paper's figures, offscreen.
  const CliRun plots = run("plot " + dir);
  ASSERT_EQ(plots.code, 0) << plots.err;
  for (const char* name : {"com_zmp_x", "com_zmp_y", "top_view"}) {
    EXPECT_EQ(pngSize(dir + "/plots/" + name + ".png"), std::make_pair(1200, 600)) << name;
    std::ifstream svg(dir + "/plots/" + name + ".svg");
    const std::string text((std::istreambuf_iterator<char>(svg)), std::istreambuf_iterator<char>());
    EXPECT_NE(text.find("<svg"), std::string::npos) << name;
    EXPECT_NE(text.find(name[0] == 't' ? "x (m)" : "time (s)"), std::string::npos) << name;
  }
  // A (tiny) video of it, and a clear error where ffmpeg cannot be found.
  const CliRun mp4 =
      run("video " + scene + " " + dir + "/walk.csv --size 160x90 --fps 1 --out " + dir + "/w.mp4");
  ASSERT_EQ(mp4.code, 0) << mp4.err;
  std::ifstream video(dir + "/w.mp4", std::ios::binary);
  std::string box(8, '\0');
  video.read(box.data(), 8);
  EXPECT_EQ(box.substr(4), "ftyp");
  const CliRun none =
      run("video " + scene + " " + dir + "/walk.csv --out " + dir + "/x.mp4", "PATH=/nonexistent ");
  EXPECT_EQ(none.code, 1);
  EXPECT_NE(none.err.find("ffmpeg"), std::string::npos) << none.err;
  EXPECT_FALSE(std::filesystem::exists(dir + "/x.mp4"));

  const CliRun v = run("verify " + scene + " " + dir + "/walk.csv --json");
  ASSERT_EQ(v.code, 0) << v.err;
  const auto jv = nlohmann::json::parse(v.out);
  EXPECT_TRUE(jv["ok"].get<bool>());
  EXPECT_EQ(jv["kind"], "walk");
  EXPECT_GT(jv["min_zmp_margin"].get<double>(), 0);

  // Replayed in MuJoCo, beside the walk (its folder by default): it stays up, touches nothing,
  // and its measured CoP joins the figures and the stills.
  const CliRun sim = run("simulate " + scene + " " + dir + "/walk.csv --json");
  ASSERT_EQ(sim.code, 0) << sim.err;
  const auto js = nlohmann::json::parse(sim.out);
  EXPECT_TRUE(js["ok"].get<bool>());
  EXPECT_TRUE(js["obstacle_contacts"].empty());
  EXPECT_LT(js["cop_zmp_rms"].get<double>(), 0.05);
  EXPECT_EQ(nlohmann::json::parse(std::ifstream(dir + "/simulation.json")), js);
  std::ifstream sim_csv(dir + "/simulation.csv");
  std::string sim_header;
  std::getline(sim_csv, sim_header);
  EXPECT_EQ(sim_header.rfind("t,root_x,", 0), 0u);
  EXPECT_NE(sim_header.find(",cop_x,cop_y,zmp_x,zmp_y,force_left,force_right"), std::string::npos);
  ASSERT_EQ(run("plot " + dir).code, 0);
  std::ifstream svg_y(dir + "/plots/com_zmp_y.svg");
  const std::string text_y((std::istreambuf_iterator<char>(svg_y)),
                           std::istreambuf_iterator<char>());
  EXPECT_NE(text_y.find("measured CoP"), std::string::npos);
  const CliRun still = run("render " + scene + " --trajectory " + dir + "/walk.csv --simulation " +
                           dir + "/simulation.csv --time 5 --size 320x180 --out " + dir + "/g.png");
  ASSERT_EQ(still.code, 0) << still.err;
  EXPECT_EQ(pngSize(dir + "/g.png"), std::make_pair(320, 180));
  const std::string no_support =
      glissade::test::writeFile(dir + "/nosupport.csv", "t,root_x\n0,0\n");
  const CliRun bad_sim = run("simulate " + scene + " " + no_support);
  EXPECT_EQ(bad_sim.code, 1);
  EXPECT_NE(bad_sim.err.find("nosupport.csv"), std::string::npos) << bad_sim.err;
  EXPECT_NE(bad_sim.err.find("'support'"), std::string::npos) << bad_sim.err;

  // Shift the whole robot 1 mm sideways in one row of single support: its stance foot slips.
  size_t row = 0;
  while (row < rows.size() && rows[row].substr(rows[row].rfind(',') + 1) == "double") ++row;
  ASSERT_LT(row + 5, rows.size());
  row += 5;
  rows[row] = editCells(rows[row], [](std::vector<std::string>& c) {
    c[2] = std::to_string(std::stod(c[2]) + 0.001);  // root_y
  });
  std::string text = walk_header + "\n";
  for (const auto& line : rows) text += line + "\n";
  const std::string bad = glissade::test::writeFile(dir + "/slipping.csv", text);
  const CliRun b = run("verify " + scene + " " + bad);
  EXPECT_EQ(b.code, 1);
  EXPECT_NE(b.err.find("slips"), std::string::npos) << b.err;
  EXPECT_NE(b.err.find("line " + std::to_string(row + 2)), std::string::npos) << b.err;
}

TEST(Cli, PreviewGainsFollowTheParameters) {
  const CliRun a = run("preview-gains --json");
  ASSERT_EQ(a.code, 0) << a.err;
  const auto ja = nlohmann::json::parse(a.out);
  EXPECT_EQ(ja["preview_gains"], 320);
  EXPECT_EQ(ja["Kx"].size(), 3u);
  EXPECT_LT(ja["riccati_residual"].get<double>(), 1e-12);
  const CliRun b = run("preview-gains --zc 0.6 --dt 0.01 --preview 1.0 --json");
  ASSERT_EQ(b.code, 0) << b.err;
  const auto jb = nlohmann::json::parse(b.out);
  EXPECT_EQ(jb["preview_gains"], 100);
  EXPECT_NE(jb["Ks"].get<double>(), ja["Ks"].get<double>());
  EXPECT_EQ(run("preview-gains --dt -1").code, 1);
}

TEST(Cli, WalkInPlaceWritesATrajectoryWithinEpsilon) {
  const std::string dir = glissade::test::tempDir("cli_wip");
  const CliRun r = run("walk-in-place --epsilon 0.005 --json --out " + dir);
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_LE(j["max_abs_com_y"].get<double>(), 0.005 + 1e-12);
  EXPECT_GT(j["min_zmp_margin"].get<double>(), 0);
  std::ifstream csv(dir + "/walk_in_place.csv");
  std::string header, row;
  std::getline(csv, header);
  EXPECT_EQ(header, "t,com_y,zmp_y,support");
  EXPECT_EQ(pngSize(dir + "/walk_in_place.png"), std::make_pair(1200, 600));
  EXPECT_TRUE(static_cast<bool>(std::getline(csv, row)));
  EXPECT_EQ(run("walk-in-place --epsilon 0.5 --out " + dir).code, 1);  // beyond the feet
}

TEST(Cli, RenderWritesAPngWithoutADisplay) {
  const std::string dir = glissade::test::tempDir("cli_render");
  const std::string scene = glissade::test::sourcePath("scenes/cluttered.yaml");
  const CliRun r = run("render " + scene + " --size 320x200 --out " + dir + "/still.png");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(pngSize(dir + "/still.png"), std::make_pair(320, 200));
  const CliRun bad = run("render " + scene + " --size 3x2 --out " + dir + "/bad.png");
  EXPECT_EQ(bad.code, 1);
  EXPECT_NE(bad.err.find("--size"), std::string::npos) << bad.err;
  const CliRun overlay = run("render " + scene + " --overlays com,feet --out " + dir + "/o.png");
  EXPECT_EQ(overlay.code, 1);
  EXPECT_NE(overlay.err.find("'feet'"), std::string::npos) << overlay.err;
}

TEST(Cli, RenderWarnsOfAnUnreadableTextureAndStillDraws) {
  const std::string dir = glissade::test::tempDir("cli_render_texture");
  glissade::test::writeFile(dir + "/box.mtl", "newmtl m\nKd 0.2 0.7 0.2\nmap_Kd wood.jpg\n");
  glissade::test::writeFile(dir + "/wood.jpg", "not a JPEG");
  glissade::test::writeFile(
      dir + "/box.obj",
      "mtllib box.mtl\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 0 1\nvt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\n"
      "usemtl m\nf 1/1 2/2 3/3\nf 1/1 2/2 4/4\nf 1/1 3/3 4/4\nf 2/2 3/3 4/4\n");
  const std::string scene =
      sceneWithObject(dir + "/s.yaml", "{name: crate, mesh: box.obj, pose: {xyz: [2, 0, 0]}}", 1);
  const CliRun r = run("render " + scene + " --size 160x100 --out " + dir + "/still.png");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(pngSize(dir + "/still.png"), std::make_pair(160, 100));
  EXPECT_NE(r.err.find("warning: " + dir + "/wood.jpg: cannot read as an image"), std::string::npos)
      << r.err;
}

// setup-robot on the second robot's URDF alone: a profile check-robot accepts as written (no
// self-collision, soles on z = 0 within 1 mm), never overwritten without --force.
TEST(Cli, SetupRobotWritesAProfileCheckRobotAccepts) {
  const std::string urdf = glissade::test::sourcePath("resources/robots/kestrel/urdf/kestrel.urdf");
  const std::string out = glissade::test::tempDir("setup_cli") + "/kestrel.yaml";
  CliRun r = run("setup-robot " + urdf + " --out " + out + " --samples 300");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("left foot l_foot: sole 0.2 x 0.08 m"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("never in collision over 300 random configurations"), std::string::npos);
  const CliRun check = run("check-robot --json " + out);
  ASSERT_EQ(check.code, 0) << check.err;
  const auto j = nlohmann::json::parse(check.out);
  EXPECT_TRUE(j["self_collisions"].empty());
  for (const char* side : {"left", "right"})
    EXPECT_NEAR(j["feet"][side]["sole_center"][2].get<double>(), 0, 1e-3) << side;
  EXPECT_FALSE(j["stance"]["failed"].get<bool>());
  // A second run refuses to replace the file; --force replaces it.
  std::ofstream(out, std::ios::app) << "# edited by hand\n";
  r = run("setup-robot " + urdf + " --out " + out + " --samples 10");
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find(out + " exists: pass --force"), std::string::npos) << r.err;
  std::ifstream kept(out);
  const std::string text((std::istreambuf_iterator<char>(kept)), {});
  EXPECT_NE(text.find("# edited by hand"), std::string::npos);
  r = run("setup-robot " + urdf + " --out " + out + " --samples 10 --force");
  EXPECT_EQ(r.code, 0) << r.err;
}

TEST(Cli, HelpOnEveryCommand) {
  for (const char* c :
       {"", "check-robot ", "check-scene ", "plan ", "verify ", "bench ", "preview-gains ",
        "render ", "setup-robot ", "simulate ", "video ", "plot "}) {
    const CliRun r = run(std::string(c) + "--help");
    EXPECT_EQ(r.code, 0) << c;
    EXPECT_NE(r.out.find("Usage"), std::string::npos) << c;
  }
}

}  // namespace

namespace {

// The four impossible inputs: each is exit 1 at once, naming what was wrong.
TEST(Cli, ImpossibleInputsAreRefusedNamingWhatWasExpected) {
  const std::string dir = glissade::test::tempDir("cli_impossible");
  const std::string robot = "robot: " + glissade::test::robotProfile() + "\n";
  const std::string file = glissade::test::writeFile(dir + "/a_file", "x");
  const std::string chairs = glissade::test::sourcePath("scenes/chairs.yaml");
  const CliRun out = run("plan " + chairs + " --out " + file);
  EXPECT_EQ(out.code, 1);
  EXPECT_NE(out.err.find("--out"), std::string::npos) << out.err;
  EXPECT_NE(out.err.find("is an existing file; expected a folder"), std::string::npos) << out.err;

  const std::string timeout = glissade::test::writeFile(
      dir + "/timeout.yaml", robot +
                                 "start: {base: [0, 0, 0]}\ngoal: {base: [1, 0, 0]}\n"
                                 "planner: {timeout: -1}\n");
  const CliRun t = run("plan " + timeout + " --out " + dir + "/t");
  EXPECT_EQ(t.code, 1);
  EXPECT_NE(t.err.find("timeout.yaml:4: 'timeout': expected a positive number of seconds"),
            std::string::npos)
      << t.err;

  glissade::test::writeFile(dir + "/nan.obj", "v 0 0 0\nv nan 0 0\nv 0 1 0\nf 1 2 3\n");
  const std::string nan = glissade::test::writeFile(
      dir + "/nan.yaml",
      robot +
          "environment:\n  - {name: shard, mesh: nan.obj, pose: {xyz: [2, 2, 0]}}\n"
          "start: {base: [0, 0, 0]}\ngoal: {base: [1, 0, 0]}\n");
  const CliRun n = run("check-scene " + nan);
  EXPECT_EQ(n.code, 1);
  EXPECT_NE(n.err.find("'shard'"), std::string::npos) << n.err;
  EXPECT_NE(n.err.find("nan.obj: vertex 1"), std::string::npos) << n.err;

  const std::string far = glissade::test::writeFile(
      dir + "/far.yaml", robot + "start: {base: [50, 0, 0]}\ngoal: {base: [1, 0, 0]}\n");
  const CliRun f = run("plan " + far + " --out " + dir + "/f" + kByWork);
  EXPECT_EQ(f.code, 1);
  EXPECT_NE(f.err.find("invalid_start: start base (50, 0) is outside planner.bounds"),
            std::string::npos)
      << f.err;
  const std::string hand = glissade::test::writeFile(
      dir + "/hand.yaml",
      robot + "start: {base: [0, 0, 0]}\ngoal: {hand: right, position: [100, 0.6, 0.9]}\n");
  const CliRun h = run("plan " + hand + " --out " + dir + "/h" + kByWork);
  EXPECT_EQ(h.code, 1);
  EXPECT_NE(h.err.find("invalid_goal: hand target (100, 0.6, 0.9) is"), std::string::npos) << h.err;
  EXPECT_NE(h.err.find("beyond the reach of hand 'right'"), std::string::npos) << h.err;
}

std::map<std::string, std::string> filesIn(const std::string& dir) {
  std::map<std::string, std::string> out;
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    std::ifstream in(e.path(), std::ios::binary);
    out[e.path().filename().string()] = std::string(std::istreambuf_iterator<char>(in), {});
  }
  return out;
}

// A plan stopped by SIGINT or SIGTERM midway leaves what an earlier run wrote as it was: the
// signal cancels planning like the app's Cancel, and nothing is written.
TEST(Cli, InterruptedPlanLeavesThePreviousOutputs) {
  const std::string dir = glissade::test::tempDir("cli_interrupt");
  // A goal walled in on every side from the knees up: the floor under the walls leaves the
  // feet a way (no early failure), and the search can never finish on its own.
  const std::string pen = glissade::test::writeFile(
      dir + "/pen.yaml",
      "robot: " + glissade::test::robotProfile() +
          "\nenvironment:\n"
          "  - {name: n, box: [1.2, 0.1, 1.5], pose: {xyz: [2, 0.6, 1.25]}}\n"
          "  - {name: s, box: [1.2, 0.1, 1.5], pose: {xyz: [2, -0.6, 1.25]}}\n"
          "  - {name: e, box: [0.1, 1.2, 1.5], pose: {xyz: [2.6, 0, 1.25]}}\n"
          "  - {name: w, box: [0.1, 1.2, 1.5], pose: {xyz: [1.4, 0, 1.25]}}\n"
          "start: {base: [0, 0, 0]}\ngoal: {base: [2, 0, 0]}\nplanner: {timeout: 1000000}\n");
  const std::string out = dir + "/out";
  ASSERT_EQ(
      run("plan " + glissade::test::sourcePath("scenes/chairs.yaml") + " --out " + out + kByWork)
          .code,
      0);
  const auto before = filesIn(out);
  ASSERT_TRUE(before.count("walk.csv"));
  for (int sig : {SIGINT, SIGTERM}) {
    const pid_t pid = fork();
    if (pid == 0) {
      execl(GLISSADE_CLI, GLISSADE_CLI, "plan", pen.c_str(), "--out", out.c_str(), nullptr);
      _exit(127);
    }
    ASSERT_GT(pid, 0);
    usleep(1500 * 1000);  // loading, then searching: it cannot finish, however fast
    kill(pid, sig);
    int status = 0;
    ASSERT_EQ(waitpid(pid, &status, 0), pid);
    // Stopped by its handler (128 + signal), or by the signal itself if it came before.
    if (WIFEXITED(status))
      EXPECT_EQ(WEXITSTATUS(status), 128 + sig);
    else
      EXPECT_EQ(WTERMSIG(status), sig);
    EXPECT_EQ(filesIn(out), before) << "signal " << sig;
  }
}

}  // namespace
