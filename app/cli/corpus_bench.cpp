// bench --corpus DIR and bench --merge FILES (corpus_bench.h).
#include "app/cli/corpus_bench.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <stdexcept>

#include "app/cli/cli_util.h"
#include "core/planning/walk_time.h"
#include "core/walk/scene_planner.h"
#include "core/walk/walk_check.h"
#include "core/walk/walk_generator.h"

namespace glissade::cli {

namespace fs = std::filesystem;

void parseShard(const std::string& text, CorpusArgs& a) {
  int k = 0, n = 0;
  char slash = 0, extra = 0;
  if (std::sscanf(text.c_str(), "%d%c%d%c", &k, &slash, &n, &extra) != 3 || slash != '/' || n < 1 ||
      k < 1 || k > n)
    throw std::runtime_error("--shard: '" + text + "': expected K/N with 1 <= K <= N");
  a.shard = k;
  a.shards = n;
}

namespace {

// The manifest's scenes in the chosen half, and of those every shards-th from the shard-th.
std::vector<nlohmann::json> selectScenes(const CorpusArgs& a) {
  const fs::path manifest = fs::path(a.corpus) / "corpus.json";
  std::ifstream in(manifest);
  if (!in)
    throw std::runtime_error(manifest.string() +
                             ": cannot read (write it with "
                             "scripts/make_corpus.py --out " +
                             a.corpus + ")");
  nlohmann::json m;
  try {
    m = nlohmann::json::parse(in);
  } catch (const std::exception& e) {
    throw std::runtime_error(manifest.string() + ": not JSON: " + e.what());
  }
  if (!m.contains("scenes") || !m["scenes"].is_array())
    throw std::runtime_error(manifest.string() + ": expected a 'scenes' array");
  std::vector<nlohmann::json> chosen;
  for (const auto& s : m["scenes"])
    if (a.half == "all" || s.value("half", "") == a.half) chosen.push_back(s);
  std::vector<nlohmann::json> mine;
  for (size_t i = 0; i < chosen.size(); ++i)
    if (static_cast<int>(i % a.shards) == a.shard - 1) mine.push_back(chosen[i]);
  return mine;
}

// pace = walk speed over the gait's: its longest forward step per step time (issue 36).
double gaitSpeed(const scene::WalkParameters& w) {
  return w.step_x[1] / (w.single_support + w.double_support);
}

// Standing at the start and the end of a walk (s).
double stillTime() {
  const walk::AnimationOptions o;
  return o.start_hold + o.start_time + o.end_time + o.settle;
}

// The pace of the same ends in an empty room, by stage 1's cost model: turn to face the end,
// walk, turn to its yaw (or the quicker straight slide), with the walk's standing start and stop.
// What the problem itself leaves of the pace, before any obstacle: a start that faces away from
// its goal must turn. A reference, not a bound: a walk that turns as it goes can beat it.
double openPace(const scene::Scene& s, const Eigen::VectorXd& end, double straight) {
  const double t = stillTime() + planning::directWalkTime(planning::walkRates(s.walk),
                                                          s.start_configuration, end);
  return straight / t / gaitSpeed(s.walk);
}

// The pace the walk-time model gives the sliding path stage 1 returned: what stage 2 would
// make of it walking at the model's rates.
double modelPace(const scene::Scene& s, const planning::SlidingPath& path, double straight) {
  const double t =
      stillTime() + planning::walkTime(planning::walkRates(s.walk), path.configurations);
  return straight / t / gaitSpeed(s.walk);
}

// One trial's line; none when an interrupt stopped it.
std::optional<nlohmann::json> trial(const nlohmann::json& entry, const CorpusArgs& a,
                                    unsigned seed) {
  const std::string file = (fs::path(a.corpus) / entry["file"].get<std::string>()).string();
  nlohmann::json j{{"scene", entry["file"]},
                   {"kind", entry.value("kind", "")},
                   {"robot", entry.value("robot", "")},
                   {"half", entry.value("half", "")},
                   {"feasible", entry.value("feasible", true)},
                   {"seed", seed}};
  scene::Scene s = scene::loadScene(file);
  s.planner.seed = seed;
  if (a.timeout) s.planner.timeout = *a.timeout;
  if (a.max_samples) s.planner.max_samples = *a.max_samples;
  const collision::CollisionModel cm(s.robot, s.obstacles);
  const planning::Termination stop(s.planner.timeout, catchInterrupts());
  const walk::ScenePlan plan = walk::planScene(s, cm, true, stop, a.options);
  if (stop.cancelled()) return std::nullopt;
  j["stage1_seconds"] = plan.stage1_seconds;
  j["stage2_seconds"] = plan.stage2_seconds;
  j["total_seconds"] = plan.stage1_seconds + plan.stage2_seconds;
  j["solved"] = plan.ok(true);
  if (!plan.ok(true)) {
    const bool s1 = plan.sliding.status != planning::Status::kSolved;
    j["status"] = planning::statusName(s1 ? plan.sliding.status : plan.walk->status);
    j["message"] = s1 ? plan.sliding.message : "stage 2: " + plan.walk->message;
    return j;
  }
  const walk::WalkPlan& w = *plan.walk;
  const walk::WalkCheck check = walk::checkWalk(s, cm, w.trajectory);
  j["verified"] = check.ok;
  if (!check.ok) j["violation"] = check.violation;
  const auto& q = w.quality;
  j["walk_seconds"] = w.trajectory.duration();
  j["straight_distance"] = q.straight_distance;
  j["base_path_length"] = q.base_path_length;
  j["pace"] = q.walk_speed / gaitSpeed(s.walk);
  j["open_pace"] = openPace(s, w.trajectory.samples.back().q, q.straight_distance);
  j["model_pace"] = modelPace(s, plan.sliding.path, q.straight_distance);
  // Along the base's own way: what a corridor that turns or a U-turn leaves of the pace.
  j["path_pace"] = q.base_path_length / w.trajectory.duration() / gaitSpeed(s.walk);
  j["sideways_share"] = q.base_path_length > 0 ? q.sideways_distance / q.base_path_length : 0;
  j["stops"] = q.stops;
  j["cuts"] = w.cuts;
  return j;
}

nlohmann::json group(const std::vector<const nlohmann::json*>& trials) {
  std::map<std::string, std::vector<double>> v;
  int solved = 0, verified = 0;
  for (const nlohmann::json* t : trials) {
    if (!t->value("solved", false)) continue;
    ++solved;
    verified += t->value("verified", false);
    for (const char* k : {"pace", "path_pace", "open_pace", "sideways_share", "stops",
                          "stage1_seconds", "stage2_seconds", "total_seconds"})
      if (const auto it = t->find(k); it != t->end() && it->is_number())
        v[k].push_back(it->get<double>());  // lines of older runs may lack a key
  }
  auto num = [](double x) { return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(); };
  nlohmann::json g{{"trials", trials.size()}, {"solved", solved}, {"verified", verified}};
  g["success"] = trials.empty() ? nlohmann::json() : nlohmann::json(double(solved) / trials.size());
  for (const char* k : {"pace", "stage1_seconds", "stage2_seconds", "total_seconds"})
    for (int p : {10, 50, 90})
      g[std::string(k) + "_p" + std::to_string(p)] = num(percentile(v[k], p));
  g["path_pace_p50"] = num(percentile(v["path_pace"], 50));
  g["open_pace_p50"] = num(percentile(v["open_pace"], 50));
  g["sideways_share_p50"] = num(percentile(v["sideways_share"], 50));
  g["stops_p50"] = num(percentile(v["stops"], 50));
  return g;
}

void writeLines(const std::string& path, const std::vector<nlohmann::json>& lines) {
  std::string text;
  for (const auto& l : lines) text += l.dump() + "\n";
  writeFileAtomic(path, text);
}

}  // namespace

nlohmann::json corpusSummary(const std::vector<nlohmann::json>& trials) {
  std::map<std::string, std::vector<const nlohmann::json*>> groups;
  for (const auto& t : trials) {
    const bool feasible = t.value("feasible", true);
    groups[feasible ? "feasible" : "infeasible"].push_back(&t);
    if (!feasible) continue;
    groups["kind " + t.value("kind", "")].push_back(&t);
    groups["robot " + t.value("robot", "")].push_back(&t);
  }
  nlohmann::json out = nlohmann::json::object();
  for (const auto& [name, members] : groups) out[name] = group(members);
  return out;
}

void printCorpusTable(const nlohmann::json& summary) {
  std::printf("%-20s %7s %7s %6s %6s %6s %6s %6s %6s %6s %6s %7s %7s %7s %7s %7s %7s\n", "group",
              "solved", "of", "pace10", "pace50", "pace90", "way50", "open50", "side50", "stops",
              "sound", "s1 50", "s1 90", "s2 50", "s2 90", "all 50", "all 90");
  auto f = [&](const nlohmann::json& g, const char* k) {
    return g[k].is_null() ? NAN : g[k].get<double>();
  };
  std::vector<std::string> order{"feasible", "infeasible"};
  for (const auto& [name, g] : summary.items())
    if (name != "feasible" && name != "infeasible") order.push_back(name);
  for (const auto& name : order) {
    if (!summary.contains(name)) continue;
    const nlohmann::json& g = summary[name];
    std::printf(
        "%-20s %7d %7d %6.2f %6.2f %6.2f %6.2f %6.2f %5.0f%% %6.0f %6d %7.2f %7.2f %7.2f %7.2f "
        "%7.2f "
        "%7.2f\n",
        name.c_str(), g["solved"].get<int>(), g["trials"].get<int>(), f(g, "pace_p10"),
        f(g, "pace_p50"), f(g, "pace_p90"), f(g, "path_pace_p50"), f(g, "open_pace_p50"),
        100 * f(g, "sideways_share_p50"), f(g, "stops_p50"), g["verified"].get<int>(),
        f(g, "stage1_seconds_p50"), f(g, "stage1_seconds_p90"), f(g, "stage2_seconds_p50"),
        f(g, "stage2_seconds_p90"), f(g, "total_seconds_p50"), f(g, "total_seconds_p90"));
  }
}

namespace {

int report(const std::vector<nlohmann::json>& lines, bool json) {
  const nlohmann::json summary = corpusSummary(lines);
  if (json)
    printJson(summary);
  else
    printCorpusTable(summary);
  return 0;
}

}  // namespace

int runCorpus(const CorpusArgs& a) {
  const std::vector<nlohmann::json> scenes = selectScenes(a);
  if (scenes.empty()) throw std::runtime_error(a.corpus + ": no scene in this half and shard");
  std::vector<nlohmann::json> lines;
  for (const auto& entry : scenes)
    for (int seed = 1; seed <= a.trials; ++seed) {
      std::optional<nlohmann::json> line = trial(entry, a, static_cast<unsigned>(seed));
      if (!line) return interruptedExitCode();
      nlohmann::json& t = *line;
      if (!t["solved"].get<bool>())
        std::cerr << t["scene"].get<std::string>() << " seed " << seed << ": "
                  << t["status"].get<std::string>() << ": " << t["message"].get<std::string>()
                  << "\n";
      else if (!t["verified"].get<bool>())
        std::cerr << t["scene"].get<std::string>() << " seed " << seed
                  << ": verify: " << t["violation"].get<std::string>() << "\n";
      lines.push_back(std::move(t));
    }
  if (!a.jsonl.empty()) writeLines(a.jsonl, lines);
  return report(lines, a.json);
}

int runMerge(const CorpusArgs& a) {
  std::vector<nlohmann::json> lines;
  for (const auto& file : a.merge) {
    std::ifstream in(file);
    if (!in) throw std::runtime_error(file + ": cannot read");
    std::string line;
    for (int n = 1; std::getline(in, line); ++n) {
      if (line.empty()) continue;
      try {
        lines.push_back(nlohmann::json::parse(line));
      } catch (const std::exception&) {
        throw std::runtime_error(file + ":" + std::to_string(n) +
                                 ": expected one JSON object a line");
      }
      if (!lines.back().is_object() || !lines.back().contains("solved"))
        throw std::runtime_error(file + ":" + std::to_string(n) +
                                 ": expected a bench --corpus trial (no 'solved' key)");
    }
  }
  return report(lines, a.json);
}

}  // namespace glissade::cli
