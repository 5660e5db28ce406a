// The generated corpus (scripts/make_corpus.py) and bench over it: --corpus, --shard, --merge.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>

#include "cli_run.h"

namespace fs = std::filesystem;

namespace {

fs::path makeCorpus(const std::string& name, int count, int floor_count = 0) {
  const fs::path dir =
      fs::temp_directory_path() / ("glissade_corpus_" + name + "_" + std::to_string(getpid()));
  fs::remove_all(dir);
  const std::string cmd = "python3 " + std::string(GLISSADE_SOURCE_DIR) +
                          "/scripts/make_corpus.py --out " + dir.string() + " --count " +
                          std::to_string(count) + " --floor-count " + std::to_string(floor_count) +
                          " --cli " + GLISSADE_CLI + " >/dev/null";
  EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
  return dir;
}

nlohmann::json manifest(const fs::path& dir) {
  std::ifstream in(dir / "corpus.json");
  return nlohmann::json::parse(in);
}

std::string read(const fs::path& p) {
  std::ifstream in(p);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

}  // namespace

// Every kind of room for both robots in a block of 16; each scene loads and its start stands
// free of the room (check-scene), feasible or not; the same seed writes the same files.
TEST(Corpus, GeneratorWritesLoadableScenesOfEveryKindForBothRobots) {
  const fs::path a = makeCorpus("a", 16), b = makeCorpus("b", 16);
  const nlohmann::json m = manifest(a);
  ASSERT_EQ(m["scenes"].size(), 16u);
  std::set<std::string> kinds, robots;
  for (const auto& s : m["scenes"]) {
    kinds.insert(s["kind"]);
    robots.insert(s["robot"]);
    EXPECT_EQ(s["half"], "dev");
    const std::string file = (a / s["file"].get<std::string>()).string();
    EXPECT_EQ(read(file), read(b / s["file"].get<std::string>())) << file;
    const CliRun r = run("check-scene " + file + " --json");
    ASSERT_FALSE(r.out.empty()) << file << ": " << r.err;
    const nlohmann::json j = nlohmann::json::parse(r.out);
    EXPECT_TRUE(j["start_valid"].get<bool>()) << file << ": " << r.out;
    if (j["goal_kind"] == "base") {
      EXPECT_TRUE(j["goal_valid"].get<bool>()) << file;
    }
  }
  EXPECT_EQ(kinds.size(), 8u);
  EXPECT_EQ(robots, (std::set<std::string>{"hrp2c", "kestrel"}));
  fs::remove_all(a);
  fs::remove_all(b);
}

// The scenes with something on the floor: a block of 6, every kind for both robots; the
// generator's feasibility (it passes over what the legs cross, from check-robot's step_over)
// agrees with what the planner steps over (check-scene's steppable).
TEST(Corpus, FloorScenesStepOverWhatTheRobotsLegsCross) {
  const fs::path dir = makeCorpus("floor", 0, 12);
  const nlohmann::json m = manifest(dir);
  ASSERT_EQ(m["scenes"].size(), 12u);
  std::set<std::string> kinds;
  int feasible = 0;
  for (size_t i = 0; i < m["scenes"].size(); ++i) {
    const auto& s = m["scenes"][i];
    kinds.insert(s["kind"]);
    EXPECT_EQ(s["half"], i < 6 ? "dev" : "held");
    const std::string file = (dir / s["file"].get<std::string>()).string();
    const CliRun r = run("check-scene " + file + " --json");
    ASSERT_FALSE(r.out.empty()) << file << ": " << r.err;
    const nlohmann::json j = nlohmann::json::parse(r.out);
    EXPECT_TRUE(j["start_valid"].get<bool>()) << file;
    feasible += s["feasible"].get<bool>();
    EXPECT_EQ(s["feasible"].get<bool>(), !j["steppable"].empty()) << file << ": " << r.out;
  }
  EXPECT_EQ(kinds, (std::set<std::string>{"sill", "cable", "floor_board"}));
  EXPECT_GT(feasible, 6);
  fs::remove_all(dir);
}

// Two shards merged give the unsharded run's successes, paces and verdicts, trial by trial.
TEST(Corpus, ShardsMergedGiveTheUnshardedTable) {
  const fs::path dir = makeCorpus("shards", 2);
  const std::string bench = "bench --corpus " + dir.string() + kByWork;
  const std::string all = (dir / "all.jsonl").string();
  ASSERT_EQ(run(bench + " --jsonl " + all).code, 0);
  for (int k : {1, 2}) {
    const CliRun r = run(bench + " --shard " + std::to_string(k) + "/2 --jsonl " +
                         (dir / ("s" + std::to_string(k) + ".jsonl")).string());
    ASSERT_EQ(r.code, 0) << r.err;
  }
  const CliRun whole = run("bench --json --merge " + all);
  const CliRun merged = run("bench --json --merge " + (dir / "s1.jsonl").string() + " " +
                            (dir / "s2.jsonl").string());
  ASSERT_EQ(whole.code, 0) << whole.err;
  ASSERT_EQ(merged.code, 0) << merged.err;
  const nlohmann::json w = nlohmann::json::parse(whole.out), s = nlohmann::json::parse(merged.out);
  ASSERT_EQ(w.size(), s.size());
  for (const auto& [group, g] : w.items())
    for (const char* key :
         {"trials", "solved", "verified", "pace_p50", "open_pace_p50", "sideways_share_p50"})
      EXPECT_EQ(g[key], s[group][key]) << group << " " << key;
  // An empty room's pace and the model's along the path found (the gait's own standing start
  // and stop in both) lie below the gait's.
  std::ifstream lines(all);
  for (std::string line; std::getline(lines, line);)
    if (const auto t = nlohmann::json::parse(line); t["solved"].get<bool>())
      for (const char* key : {"open_pace", "model_pace"}) {
        EXPECT_GT(t[key].get<double>(), 0.05) << key << " " << line;
        EXPECT_LT(t[key].get<double>(), 1.0) << key << " " << line;
      }
  int trials = 0;
  for (const char* group : {"feasible", "infeasible"})
    if (w.contains(group)) trials += w[group]["trials"].get<int>();
  EXPECT_EQ(trials, 2);
  fs::remove_all(dir);
}

TEST(Corpus, BadShardAndMergeInputNameWhatWasExpected) {
  const CliRun shard =
      run("bench --corpus " + std::string(GLISSADE_SOURCE_DIR) + "/scenes --shard 3/2");
  EXPECT_NE(shard.code, 0);
  EXPECT_NE(shard.err.find("expected K/N with 1 <= K <= N"), std::string::npos) << shard.err;
  const fs::path bad =
      fs::temp_directory_path() / ("glissade_bad_" + std::to_string(getpid()) + ".jsonl");
  std::ofstream(bad) << "{\"solved\": true}\nnot json\n";
  const CliRun merge = run("bench --merge " + bad.string());
  EXPECT_NE(merge.code, 0);
  EXPECT_NE(merge.err.find(bad.string() + ":2: expected one JSON object a line"), std::string::npos)
      << merge.err;
  // A line of an older run, without the keys added since, still merges.
  std::ofstream(bad) << "{\"solved\": true, \"verified\": true, \"pace\": 0.5}\n";
  const CliRun old = run("bench --json --merge " + bad.string());
  ASSERT_EQ(old.code, 0) << old.err;
  EXPECT_EQ(nlohmann::json::parse(old.out)["feasible"]["solved"], 1);
  fs::remove(bad);
}
