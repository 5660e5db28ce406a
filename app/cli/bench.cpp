// glissade-cli bench: both stages (or stage 1 alone) over seeds 1..N for each scene.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <map>
#include <numeric>

#include "app/cli/cancel_latency.h"
#include "app/cli/cli_util.h"
#include "app/cli/commands.h"
#include "app/cli/corpus_bench.h"
#include "app/cli/edit_bench.h"
#include "app/cli/simulate.h"
#include "core/planning/sliding_planner.h"
#include "core/walk/baselines.h"

namespace glissade::cli {

namespace {

struct BenchArgs {
  planning::SlidingOptions options;  // --planner
  std::vector<std::string> scenes;
  std::string stage = "all";
  int trials = 10;
  std::optional<double> timeout;
  std::optional<long> max_samples;
  int cancels = 0;
  int edits = 0;
  bool json = false;
  bool simulate = false;
  sim::SimOptions sim;
  std::vector<std::string> methods;  // --methods; empty: --planner's search alone
  bool table = false;
  CorpusArgs corpus;  // --corpus, --merge
  std::string shard;
  bool trials_given = false;  // a corpus runs seed 1 alone unless --trials says otherwise
};

// One way of planning: Glissade with a stage-1 search, or a baseline.
struct Way {
  std::string name;
  walk::Method method = walk::Method::kGlissade;
  planning::SlidingOptions options;
};

std::vector<Way> ways(const BenchArgs& a) {
  if (a.methods.empty())
    return {{planning::searchName(a.options.search), walk::Method::kGlissade, a.options}};
  std::vector<Way> out;
  for (const auto& name : a.methods) {
    Way w{name, walk::Method::kGlissade, a.options};
    if (!walk::methodFromName(name, w.method) && !planning::searchFromName(name, w.options.search))
      throw std::runtime_error("--methods: '" + name +
                               "': expected glissade, ompl-projected, ompl-atlas, ompl-tangent, "
                               "bounding-box or footsteps");
    out.push_back(w);
  }
  return out;
}

// Per seed: stage-1 seconds (NaN where it failed), and whether the whole plan succeeded.
struct Trials {
  std::vector<double> stage1, stage2;
  std::vector<bool> solved;
};

// 0 for none (a table cell, not NaN).
double median(const std::vector<double>& v) { return v.empty() ? 0 : percentile(v, 50); }

struct Stats {
  double mean = 0, median = 0, min = 0, max = 0;
};

Stats stats(std::vector<double> v) {
  if (v.empty()) return {};
  const auto [mn, mx] = std::minmax_element(v.begin(), v.end());
  return {std::accumulate(v.begin(), v.end(), 0.0) / v.size(), median(v), *mn, *mx};
}

// bench --cancels: how long a plan takes to stop after Cancel.
int runCancels(const BenchArgs& a) {
  nlohmann::json out = nlohmann::json::array();
  if (!a.json)
    std::printf("%-10s %8s %8s %8s %8s %12s %12s\n", "scene", "cancels", "stage 1", "stage 2",
                "finished", "stop med ms", "stop max ms");
  for (const auto& path : a.scenes) {
    const nlohmann::json j = cancelLatency(path, a.cancels);
    out.push_back(j);
    if (!a.json)
      std::printf("%-10s %8d %8d %8d %8d %12.2f %12.2f\n", j["scene"].get<std::string>().c_str(),
                  a.cancels, j["stopped_stage1"].get<int>(), j["stopped_stage2"].get<int>(),
                  j["finished_first"].get<int>(), 1e3 * j["median_stop_seconds"].get<double>(),
                  1e3 * j["max_stop_seconds"].get<double>());
  }
  if (a.json) printJson(out);
  return 0;
}

// bench --edits: how long a plan takes to follow small edits of its scene.
int runEdits(const BenchArgs& a) {
  nlohmann::json out = nlohmann::json::array();
  if (!a.json)
    std::printf("%-10s %6s %10s %10s %10s %10s %9s %6s %6s %7s %8s\n", "scene", "edits",
                "path med s", "path p95 s", "walk med s", "walk p95 s", "repaired", "held", "warm",
                "failed", "unsound");
  for (const auto& path : a.scenes) {
    const nlohmann::json j = editLatency(path, a.edits);
    out.push_back(j);
    if (!a.json) {
      std::printf(
          "%-10s %6d %10.3f %10.3f %10.3f %10.3f %9d %6d %6d %7d %8d\n",
          j["scene"].get<std::string>().c_str(), a.edits,
          j["edit_path_seconds_median"].get<double>(), j["edit_path_seconds_p95"].get<double>(),
          j["edit_walk_seconds_median"].get<double>(), j["edit_walk_seconds_p95"].get<double>(),
          j["repaired"].get<int>(), j["held"].get<int>(), j["warm"].get<int>(),
          j["failed"].get<int>(), j["unsound"].get<int>());
      if (const auto f = j["last_failure"].get<std::string>(); !f.empty())
        std::printf("  last failure: %s\n", f.c_str());
    }
  }
  if (a.json) printJson(out.size() == 1 ? out[0] : out);
  return 0;
}

// The paper's table (Dalibard et al. 2011, table I) for these methods, as Markdown: stage
// times over the trials that solved that stage, and each method's stage-1 time over Glissade's
// on the seeds both solved.
void printTable(const std::map<std::string, std::map<std::string, Trials>>& table,
                const std::vector<Way>& ways, int trials) {
  std::printf(
      "| scene | method | solved | stage 1 mean s | stage 1 median s | stage 2 mean s | "
      "stage 2 median s | stage 1 / Glissade's |\n|---|---|---|---|---|---|---|---|\n");
  auto finite = [](const std::vector<double>& v) {
    std::vector<double> out;
    for (double x : v)
      if (std::isfinite(x)) out.push_back(x);
    return out;
  };
  auto cell = [](const std::vector<double>& v, bool mean) {
    if (v.empty()) return std::string("-");
    char b[32];
    std::snprintf(b, sizeof b, "%.3f", mean ? stats(v).mean : median(v));
    return std::string(b);
  };
  for (const auto& [scene, rows] : table)
    for (const Way& w : ways) {
      const Trials& t = rows.at(w.name);
      const std::vector<double> s1 = finite(t.stage1);
      std::vector<double> s2;
      for (size_t k = 0; k < t.solved.size(); ++k)
        if (t.solved[k]) s2.push_back(t.stage2[k]);
      std::string ratio = "-";
      const auto g = rows.find("glissade");
      if (g != rows.end() && w.name != "glissade") {
        std::vector<double> r;
        for (size_t k = 0; k < t.stage1.size() && k < g->second.stage1.size(); ++k)
          if (std::isfinite(t.stage1[k]) && std::isfinite(g->second.stage1[k]))
            r.push_back(t.stage1[k] / g->second.stage1[k]);
        if (!r.empty())
          ratio = cell(r, false) + " (" + std::to_string(r.size()) +
                  (r.size() == 1 ? " seed)" : " seeds)");
      }
      const long solved = std::count(t.solved.begin(), t.solved.end(), true);
      std::printf("| %s | %s | %ld/%d | %s | %s | %s | %s | %s |\n", scene.c_str(), w.name.c_str(),
                  solved, trials, cell(s1, true).c_str(), cell(s1, false).c_str(),
                  cell(s2, true).c_str(), cell(s2, false).c_str(), ratio.c_str());
    }
}

int runOnCorpus(const BenchArgs& a) {
  CorpusArgs c = a.corpus;
  if (!a.shard.empty()) parseShard(a.shard, c);
  c.trials = a.trials_given ? a.trials : 1;
  c.timeout = a.timeout;
  c.max_samples = a.max_samples;
  c.options = a.options;
  c.json = a.json;
  return c.merge.empty() ? runCorpus(c) : runMerge(c);
}

int run(const BenchArgs& a) {
  if (!a.corpus.corpus.empty() || !a.corpus.merge.empty()) return runOnCorpus(a);
  if (a.scenes.empty())
    throw std::runtime_error("bench: expected scene files, --corpus or --merge");
  if (a.cancels > 0) return runCancels(a);
  if (a.edits > 0) return runEdits(a);
  const bool walk = a.stage == "all";
  const std::atomic<bool>* interrupted = catchInterrupts();
  nlohmann::json out = nlohmann::json::array();
  if (!a.json && !a.table) {
    std::printf("%-10s %9s %9s %9s %9s", "scene", "solved", "s1 med s", "s1 max s", "length");
    if (walk)
      std::printf(" %9s %9s %9s %9s %9s %9s %9s %9s %9s %9s %9s", "s2 med s", "s2 max s", "walk s",
                  "RTF med", "RTF min", "m/s", "path/str", "cuts", "stops", "upper rad", "side m");
    if (walk && a.simulate)
      std::printf(" %9s %9s %9s %9s %9s", "sim ok", "CoP rms", "CoP max", "slip mm", "torque %");
    std::printf("\n");
  }
  std::map<std::string, std::map<std::string, Trials>> table;  // scene, way
  const std::vector<Way> all = ways(a);
  for (const auto& path : a.scenes)
    for (const Way& way : all) {
      scene::Scene s = scene::loadScene(path);
      Trials& tr = table[s.name][way.name];
      if (a.timeout) s.planner.timeout = *a.timeout;
      if (a.max_samples) s.planner.max_samples = *a.max_samples;
      const collision::CollisionModel cm(s.robot, s.obstacles);
      std::vector<double> t1, lengths, t2, durations, rtf;
      std::vector<double> straight, base_path, speed, stops, upper, sideways, cuts;
      std::vector<double> cop_rms, cop_max, slip, torque, sim_rtf;
      int solved = 0, sliding = 0, upright = 0;
      for (int seed = 1; seed <= a.trials; ++seed) {
        s.planner.seed = static_cast<unsigned>(seed);
        const planning::Termination stop(s.planner.timeout, interrupted);
        const walk::ScenePlan plan =
            walk::planWithMethod(way.method, s, cm, walk, stop, way.options);
        const planning::SlidingResult& r = plan.sliding;
        if (stop.cancelled()) {
          std::cerr << "glissade-cli: bench interrupted at " << s.name << " seed " << seed << "\n";
          return interruptedExitCode();
        }
        t1.push_back(plan.stage1_seconds);
        const bool sliding_ok = r.status == planning::Status::kSolved;
        tr.stage1.push_back(sliding_ok ? plan.stage1_seconds : NAN);
        tr.stage2.push_back(plan.walk ? plan.stage2_seconds : NAN);
        tr.solved.push_back(plan.ok(walk));
        auto failed = [&](planning::Status st, const std::string& why) {
          std::cerr << s.name << " " << way.name << " seed " << seed << ": "
                    << planning::statusName(st) << ": " << why << "\n";
        };
        if (r.status != planning::Status::kSolved) {
          failed(r.status, r.message);
          continue;
        }
        ++sliding;
        lengths.push_back(r.path.length());
        if (!walk) {
          ++solved;
          continue;
        }
        const walk::WalkPlan& w = *plan.walk;
        t2.push_back(plan.stage2_seconds);
        if (!w.ok) {
          failed(w.status, "stage 2: " + w.message);
          continue;
        }
        ++solved;
        durations.push_back(w.trajectory.duration());
        rtf.push_back(w.trajectory.duration() / plan.stage2_seconds);
        straight.push_back(w.quality.straight_distance);
        base_path.push_back(w.quality.base_path_length);
        speed.push_back(w.quality.walk_speed);
        stops.push_back(w.quality.stops);
        upper.push_back(w.quality.upper_body_motion);
        sideways.push_back(w.quality.sideways_distance);
        cuts.push_back(w.cuts);
        if (!a.simulate) continue;
        const sim::SimResult sr = sim::simulateWalk(*s.robot, s.obstacles, w.trajectory, a.sim);
        if (sr.ok())
          ++upright;
        else if (sr.fell)
          std::cerr << s.name << " seed " << seed << ": simulation: fell at " << sr.fell_at
                    << " s\n";
        else if (!sr.contacts.empty())
          std::cerr << s.name << " seed " << seed << ": simulation: touched "
                    << sr.contacts.front().obstacle << " with " << sr.contacts.front().link << "\n";
        else if (const sim::JointTorque* t = sr.saturation())
          std::cerr << s.name << " seed " << seed << ": simulation: " << t->joint
                    << " saturated for " << t->saturated << " s from t = " << t->saturated_at
                    << " s\n";
        cop_rms.push_back(sr.cop_zmp_rms);
        cop_max.push_back(sr.cop_zmp_max);
        slip.push_back(sr.max_slip);
        torque.push_back(sr.maxTorqueRatio().first);
        sim_rtf.push_back(sr.duration / std::max(1e-9, sr.wall_seconds));
      }
      const Stats s1 = stats(t1), s2 = stats(t2), rt = stats(rtf);
      nlohmann::json j{{"scene", s.name},
                       {"stage", a.stage},
                       {"planner", planning::searchName(way.options.search)},
                       {"method", walk::methodName(way.method)},
                       {"trials", a.trials},
                       {"successes", solved},
                       {"stage1_successes", sliding},
                       {"mean_stage1_seconds", s1.mean},
                       {"median_stage1_seconds", s1.median},
                       {"min_stage1_seconds", s1.min},
                       {"max_stage1_seconds", s1.max},
                       {"median_path_length", median(lengths)}};
      if (walk) {
        j["median_stage2_seconds"] = s2.median;
        j["max_stage2_seconds"] = s2.max;
        j["median_walk_duration"] = median(durations);
        j["median_real_time_factor"] = rt.median;
        j["min_real_time_factor"] = rt.min;
        j["median_straight_distance"] = median(straight);
        j["median_base_path_length"] = median(base_path);
        j["median_walk_speed"] = median(speed);
        j["median_stops"] = median(stops);
        j["median_upper_body_motion"] = median(upper);
        j["median_sideways_distance"] = median(sideways);
        j["median_cuts"] = median(cuts);
      }
      if (walk && a.simulate) {
        j["simulated_ok"] = upright;
        j["median_cop_zmp_rms"] = median(cop_rms);
        j["max_cop_zmp"] = stats(cop_max).max;
        j["max_slip"] = stats(slip).max;
        j["max_torque_ratio"] = stats(torque).max;
        j["median_simulation_speed"] = median(sim_rtf);
      }
      out.push_back(j);
      if (!a.json && !a.table) {
        const std::string row = all.size() > 1 ? s.name + " " + way.name : s.name;
        std::printf("%-10s %4d/%-4d %9.3f %9.3f %9.3f", row.c_str(), solved, a.trials, s1.median,
                    s1.max, median(lengths));
        if (walk)
          std::printf(" %9.3f %9.3f %9.1f %9.1f %9.1f %9.3f %9.2f %9.1f %9.1f %9.2f %9.2f",
                      s2.median, s2.max, median(durations), rt.median, rt.min, median(speed),
                      median(base_path) / std::max(1e-9, median(straight)), median(cuts),
                      median(stops), median(upper), median(sideways));
        if (walk && a.simulate)
          std::printf(" %4d/%-4d %9.3f %9.3f %9.2f %9.0f", upright, solved, median(cop_rms),
                      stats(cop_max).max, 1e3 * stats(slip).max, 100 * stats(torque).max);
        std::printf("\n");
      }
    }
  if (a.table) printTable(table, all, a.trials);
  if (a.json) printJson(out);
  return 0;
}

}  // namespace

Command addBench(CLI::App& app) {
  auto* sub = app.add_subcommand("bench", "Plan each scene for seeds 1..N and print statistics");
  auto a = std::make_shared<BenchArgs>();
  sub->add_option("scenes", a->scenes, "Scene files (YAML)")->check(CLI::ExistingFile);
  addPlannerOption(sub, a->options.search);
  sub->add_option("--stage", a->stage, "Stages to run: all (default) or sliding")
      ->check(CLI::IsMember({"all", "sliding"}));
  auto* trials = sub->add_option("--trials", a->trials, "Seeds 1..N (default 10; a corpus: 1)")
                     ->check(CLI::PositiveNumber);
  sub->add_option("--timeout", a->timeout, "Seconds per trial (default: the scene's)")
      ->check(CLI::PositiveNumber);
  sub->add_option("--max-samples", a->max_samples,
                  "Stop stage 1 after this many samples (default: the scene's; 0: no limit)")
      ->check(CLI::NonNegativeNumber);
  sub->add_option("--cancels", a->cancels,
                  "Instead: press Cancel at N random moments of a plan, report the stop times")
      ->check(CLI::PositiveNumber);
  sub->add_option("--edits", a->edits,
                  "Instead: plan once, then replan after N random small edits one after another "
                  "(obstacles, goal, hand target); report the latencies")
      ->check(CLI::PositiveNumber);
  sub->add_option("--methods", a->methods,
                  "Compare these: glissade, ompl-projected, ompl-atlas, ompl-tangent, "
                  "bounding-box, footsteps (comma-separated; default: --planner's)")
      ->delimiter(',');
  sub->add_flag("--table", a->table,
                "Print the paper's table as Markdown: successes and stage times per method");
  sub->add_flag("--simulate", a->simulate, "Also replay each walk in MuJoCo");
  addSimulationOptions(sub, a->sim);
  sub->add_flag("--json", a->json, "Print JSON");
  auto* corpus =
      sub->add_option("--corpus", a->corpus.corpus,
                      "Instead: every scene of a corpus folder (scripts/make_corpus.py), "
                      "seeds 1..--trials (default 10), verified; prints percentiles")
          ->check(CLI::ExistingDirectory);
  sub->add_option("--half", a->corpus.half, "With --corpus: dev, held or all (default)")
      ->check(CLI::IsMember({"dev", "held", "all"}))
      ->needs(corpus);
  sub->add_option("--shard", a->shard, "With --corpus: run the K-th of N parts (K/N)")
      ->needs(corpus);
  sub->add_option("--jsonl", a->corpus.jsonl, "With --corpus: write one JSON line per trial here")
      ->check(outputFile())
      ->needs(corpus);
  sub->add_option("--merge", a->corpus.merge,
                  "Instead: the table of earlier --jsonl files (shards) together")
      ->check(CLI::ExistingFile)
      ->excludes(corpus);
  return {sub, [=] {
            a->trials_given = trials->count() > 0;
            return run(*a);
          }};
}

}  // namespace glissade::cli
