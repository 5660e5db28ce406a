// glissade-cli plan: stage 1 (sliding path) and, by default, stage 2 (walk) on a scene; writes
// report.json, sliding_path.csv, walk.csv and footsteps.csv.
#include <filesystem>
#include <iostream>

#include "app/cli/cli_util.h"
#include "app/cli/commands.h"
#include "app/cli/plots.h"
#include "app/cli/simulate.h"
#include "app/cli/snapshot.h"
#include "core/planning/report.h"
#include "core/planning/sliding_planner.h"
#include "core/sim/sim_report.h"
#include "core/walk/baselines.h"
#include "core/walk/walk_csv.h"

namespace glissade::cli {

namespace {

struct PlanArgs {
  planning::SlidingOptions options;  // --planner
  std::string scene, stage = "all", out = "out/plan", method = "glissade";
  std::optional<unsigned> seed;
  std::optional<double> timeout;
  std::optional<long> max_samples;
  std::string screenshot;
  bool plots = false;
  bool json = false;
  bool simulate = false;
  sim::SimOptions sim;
};

// Writes text to dir/name when there is something to write, else removes an older file of that
// name: files left from an earlier run would not match this report.
void writeOrRemove(const std::string& dir, const std::string& name, bool write,
                   const std::function<std::string()>& text) {
  const std::string file = dir + "/" + name;
  if (write)
    writeFileAtomic(file, text());
  else
    std::filesystem::remove(file);
}

int run(const PlanArgs& a) {
  const std::atomic<bool>* interrupted = catchInterrupts();  // before loading, which takes time
  scene::Scene s = scene::loadScene(a.scene);
  if (a.seed) s.planner.seed = *a.seed;
  if (a.timeout) s.planner.timeout = *a.timeout;
  if (a.max_samples) s.planner.max_samples = *a.max_samples;
  const collision::CollisionModel cm(s.robot, s.obstacles);
  const planning::Termination stop(s.planner.timeout, interrupted);
  walk::Method method = walk::Method::kGlissade;
  walk::methodFromName(a.method, method);
  const walk::ScenePlan plan =
      walk::planWithMethod(method, s, cm, a.stage == "all", stop, a.options);
  const planning::SlidingResult& r = plan.sliding;
  const std::optional<walk::WalkPlan>& w = plan.walk;
  const bool sliding_ok = r.status == planning::Status::kSolved;
  nlohmann::json report = plan.report(s.planner.seed);
  const bool walk_ok = w && w->ok;
  if (stop.cancelled()) {  // interrupted: what an earlier run wrote stays as it was
    std::cerr << "glissade-cli: " << a.scene << ": interrupted; " << a.out << " left as it was\n";
    return interruptedExitCode();
  }
  std::filesystem::create_directories(a.out);
  // The simulation's files stay only beside the walk they replay.
  std::string sim_error;  // the plan's files are written whatever the simulator says
  if (a.simulate && walk_ok) {
    try {
      report["simulation"] = simulateAndWrite(s, w->trajectory, a.sim, a.out);
    } catch (const std::exception& e) {
      sim_error = e.what();
    }
  } else {
    for (const char* f : {"simulation.csv", "simulation.json"})
      std::filesystem::remove(a.out + "/" + f);
  }
  writeFileAtomic(a.out + "/report.json", report.dump(2) + "\n");
  writeOrRemove(a.out, "sliding_path.csv", sliding_ok,
                [&] { return planning::slidingPathCsv(*s.robot, r.path); });
  writeOrRemove(a.out, "walk.csv", walk_ok, [&] { return walk::walkCsv(*s.robot, w->trajectory); });
  writeOrRemove(a.out, "footsteps.csv", walk_ok, [&] { return walk::footstepsCsv(w->trajectory); });
  const bool ok = sliding_ok && (a.stage == "sliding" || walk_ok);
  if (a.plots && walk_ok) writePlots(a.out, a.out + "/plots");
  if (!a.screenshot.empty()) {
    // The walk mid-way with its overlays, else the end of the path, else the start.
    const planning::SlidingPath* path = sliding_ok ? &r.path : nullptr;
    if (walk_ok) {
      const auto& tr = w->trajectory;
      writeSnapshot(s, tr.samples[tr.samples.size() / 2].q, {path, &tr, 0.5 * tr.duration()}, {},
                    a.screenshot);
    } else {
      writeSnapshot(s, sliding_ok ? r.path.configurations.back() : s.start_configuration,
                    {path, nullptr, 0}, {}, a.screenshot);
    }
  }
  if (a.json) {
    printJson(report);
  } else {
    if (r.start_moved > 0)
      std::cout << "start projected onto the stability manifold: the robot moved "
                << r.start_moved * 1000 << " mm at most\n";
    if (plan.replans > 0)
      std::cout << "the walk needed more room: stage 1 planned again " << plan.replans
                << (plan.replans > 1 ? " times" : " time") << ", keeping " << plan.clearance * 1000
                << " mm from the environment\n";
    std::cout << "stage 1 " << planning::statusName(r.status) << ": " << r.message << " in "
              << r.seconds << " s\n";
    if (sliding_ok)
      std::cout << "  max residual " << r.max_residual << ", min clearance "
                << r.min_clearance.distance << " m (" << r.min_clearance.first << " - "
                << r.min_clearance.second << ")\n";
    if (w) {
      std::cout << "stage 2 " << planning::statusName(w->status) << ": " << w->message << " in "
                << w->seconds << " s\n";
      if (walk_ok)
        std::cout << "  min multibody ZMP margin " << w->min_zmp_margin << " m, min clearance "
                  << w->min_clearance.distance << " m (" << w->min_clearance.first << " - "
                  << w->min_clearance.second << ")\n";
    }
    if (report.contains("simulation"))
      std::cout << "simulation: " << sim::simulationSummary(report["simulation"]);
    std::cout << "wrote " << a.out << "/report.json" << (sliding_ok ? ", sliding_path.csv" : "")
              << (walk_ok ? ", walk.csv, footsteps.csv" : "")
              << (report.contains("simulation") ? ", simulation.csv, simulation.json" : "") << "\n";
  }
  if (!ok) {
    std::cerr << "glissade-cli: " << a.scene << ": " << report["status"].get<std::string>() << ": "
              << report["message"].get<std::string>() << "\n";
    return 1;
  }
  if (!sim_error.empty()) {
    std::cerr << "glissade-cli: " << a.scene << ": the walk was planned, but " << sim_error << "\n";
    return 1;
  }
  if (report.contains("simulation") && !report["simulation"]["ok"].get<bool>()) {
    std::cerr << "glissade-cli: " << a.scene << ": the walk was planned, but in simulation "
              << sim::simulationFailure(report["simulation"]) << "\n";
    return 1;
  }
  return 0;
}

}  // namespace

Command addPlan(CLI::App& app) {
  auto* sub = app.add_subcommand("plan", "Plan a sliding path (stage 1) and a walk (stage 2)");
  auto a = std::make_shared<PlanArgs>();
  sub->add_option("scene", a->scene, "Scene file (YAML)")->required()->check(CLI::ExistingFile);
  addPlannerOption(sub, a->options.search);
  sub->add_option("--method", a->method,
                  "glissade (default), or a baseline the paper argues against: bounding-box "
                  "(a rigid box slid on the floor) or footsteps (A* over footsteps); both walk "
                  "with the upper body in half-sitting")
      ->check(CLI::IsMember({"glissade", "bounding-box", "footsteps"}));
  sub->add_option("--stage", a->stage, "Stages to run: all (default) or sliding")
      ->check(CLI::IsMember({"all", "sliding"}));
  sub->add_option("--seed", a->seed, "Random seed (default: the scene's)");
  sub->add_option("--timeout", a->timeout,
                  "Seconds before giving up, both stages (default: the scene's)")
      ->check(CLI::PositiveNumber);
  sub->add_option("--max-samples", a->max_samples,
                  "Stop stage 1 after this many samples (default: the scene's; 0: no limit)")
      ->check(CLI::NonNegativeNumber);
  sub->add_option("--out", a->out, "Output folder (default out/plan)")->check(outputFolder());
  sub->add_option("--screenshot", a->screenshot, "Also render a still of the result (PNG)")
      ->check(outputFile());
  sub->add_flag("--plots", a->plots, "Also plot CoM and ZMP into OUT/plots (PNG and SVG)");
  sub->add_flag("--simulate", a->simulate,
                "Also replay the walk in MuJoCo (OUT/simulation.csv, simulation.json)");
  addSimulationOptions(sub, a->sim);
  sub->add_flag("--json", a->json, "Print the report as JSON");
  return {sub, [=] { return run(*a); }};
}

}  // namespace glissade::cli
