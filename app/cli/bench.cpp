// glissade-cli bench: stage-1 statistics over seeds 1..N for each scene.
#include <algorithm>
#include <cstdio>
#include <iostream>
#include <numeric>

#include "app/cli/cli_util.h"
#include "app/cli/commands.h"
#include "core/planning/sliding_planner.h"

namespace glissade::cli {

namespace {

struct BenchArgs {
  std::vector<std::string> scenes;
  std::string stage = "sliding";
  int trials = 10;
  std::optional<double> timeout;
  bool json = false;
};

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

int run(const BenchArgs& a) {
  nlohmann::json out = nlohmann::json::array();
  if (!a.json)
    std::printf("%-12s %9s %8s %8s %8s %8s %10s\n", "scene", "solved", "mean s", "median s",
                "min s", "max s", "length");
  for (const auto& path : a.scenes) {
    scene::Scene s = scene::loadScene(path);
    if (a.timeout) s.planner.timeout = *a.timeout;
    const collision::CollisionModel cm(s.robot, s.obstacles);
    std::vector<double> times, lengths;
    int solved = 0;
    for (int seed = 1; seed <= a.trials; ++seed) {
      s.planner.seed = static_cast<unsigned>(seed);
      const auto r = planning::planSliding(s, cm, {}, planning::Termination(s.planner.timeout));
      times.push_back(r.seconds);
      if (r.status == planning::Status::kSolved) {
        ++solved;
        lengths.push_back(r.path.length());
      }
    }
    const double mean = std::accumulate(times.begin(), times.end(), 0.0) / times.size();
    const auto [mn, mx] = std::minmax_element(times.begin(), times.end());
    nlohmann::json j{{"scene", s.name},
                     {"trials", a.trials},
                     {"successes", solved},
                     {"mean_seconds", mean},
                     {"median_seconds", median(times)},
                     {"min_seconds", *mn},
                     {"max_seconds", *mx},
                     {"median_path_length", median(lengths)}};
    out.push_back(j);
    if (!a.json)
      std::printf("%-12s %4d/%-4d %8.3f %8.3f %8.3f %8.3f %10.3f\n", s.name.c_str(), solved,
                  a.trials, mean, median(times), *mn, *mx, median(lengths));
  }
  if (a.json) printJson(out);
  return 0;
}

}  // namespace

Command addBench(CLI::App& app) {
  auto* sub = app.add_subcommand("bench", "Plan each scene for seeds 1..N and print statistics");
  auto a = std::make_shared<BenchArgs>();
  sub->add_option("scenes", a->scenes, "Scene files (YAML)")->required()->check(CLI::ExistingFile);
  sub->add_option("--stage", a->stage, "Stages to run: sliding")->check(CLI::IsMember({"sliding"}));
  sub->add_option("--trials", a->trials, "Seeds 1..N (default 10)")->check(CLI::PositiveNumber);
  sub->add_option("--timeout", a->timeout, "Seconds per trial (default: the scene's)")
      ->check(CLI::PositiveNumber);
  sub->add_flag("--json", a->json, "Print JSON");
  return {sub, [=] { return run(*a); }};
}

}  // namespace glissade::cli
