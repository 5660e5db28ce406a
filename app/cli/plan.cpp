// glissade-cli plan: runs stage 1 on a scene and writes report.json and sliding_path.csv.
#include <filesystem>
#include <iostream>

#include "app/cli/cli_util.h"
#include "app/cli/commands.h"
#include "core/planning/report.h"
#include "core/planning/sliding_planner.h"

namespace glissade::cli {

namespace {

struct PlanArgs {
  std::string scene, stage = "sliding", out = "out/plan";
  std::optional<unsigned> seed;
  std::optional<double> timeout;
  bool json = false;
};

int run(const PlanArgs& a) {
  if (a.stage != "sliding")
    throw std::runtime_error("--stage " + a.stage +
                             ": expected 'sliding' (stage 2 is not built yet)");
  scene::Scene s = scene::loadScene(a.scene);
  if (a.seed) s.planner.seed = *a.seed;
  if (a.timeout) s.planner.timeout = *a.timeout;
  const collision::CollisionModel cm(s.robot, s.obstacles);
  const planning::SlidingResult r =
      planning::planSliding(s, cm, {}, planning::Termination(s.planner.timeout));
  std::filesystem::create_directories(a.out);
  const nlohmann::json report = planning::slidingReport(r, s.planner.seed);
  writeFileAtomic(a.out + "/report.json", report.dump(2) + "\n");
  const std::string csv = a.out + "/sliding_path.csv";
  if (r.status == planning::Status::kSolved)
    writeFileAtomic(csv, planning::slidingPathCsv(*s.robot, r.path));
  else
    std::filesystem::remove(csv);  // a path from an earlier run would not match this report
  if (a.json) {
    printJson(report);
  } else {
    std::cout << planning::statusName(r.status) << ": " << r.message << " in " << r.seconds
              << " s\n";
    if (r.status == planning::Status::kSolved)
      std::cout << "max residual " << r.max_residual << ", min clearance "
                << r.min_clearance.distance << " m (" << r.min_clearance.first << " - "
                << r.min_clearance.second << "); wrote " << a.out << "/report.json, " << a.out
                << "/sliding_path.csv\n";
  }
  if (r.status != planning::Status::kSolved) {
    std::cerr << "glissade-cli: " << a.scene << ": " << planning::statusName(r.status) << ": "
              << r.message << "\n";
    return 1;
  }
  return 0;
}

}  // namespace

Command addPlan(CLI::App& app) {
  auto* sub = app.add_subcommand("plan", "Plan a sliding path (stage 1) for a scene");
  auto a = std::make_shared<PlanArgs>();
  sub->add_option("scene", a->scene, "Scene file (YAML)")->required()->check(CLI::ExistingFile);
  sub->add_option("--stage", a->stage, "Stages to run: sliding")->check(CLI::IsMember({"sliding"}));
  sub->add_option("--seed", a->seed, "Random seed (default: the scene's)");
  sub->add_option("--timeout", a->timeout, "Seconds before giving up (default: the scene's)")
      ->check(CLI::PositiveNumber);
  sub->add_option("--out", a->out, "Output folder (default out/plan)");
  sub->add_flag("--json", a->json, "Print the report as JSON");
  return {sub, [=] { return run(*a); }};
}

}  // namespace glissade::cli
