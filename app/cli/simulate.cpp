// glissade-cli simulate: replays a planned walk in MuJoCo and says whether it would walk.
#include "app/cli/simulate.h"

#include <filesystem>
#include <iostream>

#include "app/cli/cli_util.h"
#include "app/cli/commands.h"
#include "core/sim/sim_report.h"
#include "core/walk/walk_csv.h"

namespace glissade::cli {

void addSimulationOptions(CLI::App* sub, sim::SimOptions& o) {
  sub->add_option("--friction", o.friction, "Coulomb friction of every contact (default 1.0)")
      ->check(CLI::PositiveNumber);
  sub->add_option("--servo-hz", o.servo_hz,
                  "Joint servo bandwidth on the inertia each joint carries (default 2 Hz)")
      ->check(CLI::PositiveNumber);
  sub->add_flag(
      "--no-feedforward", [&o](std::int64_t) { o.feedforward = false; },
      "Track with the PD servos alone, without inverse-dynamics torques");
  sub->add_option("--armature", o.armature,
                  "Rotor inertia reflected at every joint, kg m^2 (default 0.3)")
      ->check(CLI::NonNegativeNumber);
  sub->add_flag(
      "--no-limits", [&o](std::int64_t) { o.limits = false; },
      "Apply the torques the servos ask for whole, even past published effort limits");
  sub->add_flag("--saturate", o.saturate,
                "Clamp joint torques at the URDF effort limits even where the profile calls them "
                "placeholders");
  sub->add_option("--hold", o.hold, "Seconds simulated after the walk ends (default 1)")
      ->check(CLI::NonNegativeNumber);
}

nlohmann::json simulateAndWrite(const scene::Scene& s, const walk::WalkTrajectory& w,
                                const sim::SimOptions& o, const std::string& out) {
  const sim::SimResult r = sim::simulateWalk(*s.robot, s.obstacles, w, o);
  nlohmann::json j = sim::simulationJson(r, o);
  if (!out.empty()) {
    std::filesystem::create_directories(out);
    writeFileAtomic(out + "/simulation.csv", sim::simulationCsv(*s.robot, r));
    writeFileAtomic(out + "/simulation.json", j.dump(2) + "\n");
  }
  return j;
}

render::Replay readReplay(const model::RobotModel& m, const std::string& file) {
  render::Replay r;
  for (auto& x : sim::readSimulationCsv(m, file)) {
    r.t.push_back(x.t);
    r.q.push_back(std::move(x.q));
    r.cop.push_back(x.cop);
  }
  return r;
}

namespace {

struct SimulateArgs {
  std::string scene, walk, out;
  sim::SimOptions options;
  bool json = false;
};

int run(const SimulateArgs& a) {
  const scene::Scene s = scene::loadScene(a.scene);
  const walk::WalkTrajectory w = walk::readWalkCsv(*s.robot, a.walk);
  const std::string out =
      a.out.empty() ? std::filesystem::path(a.walk).parent_path().string() : a.out;
  const nlohmann::json j = simulateAndWrite(s, w, a.options, out.empty() ? "." : out);
  if (a.json)
    printJson(j);
  else
    std::cout << sim::simulationSummary(j) << "wrote " << (out.empty() ? "." : out)
              << "/simulation.csv, simulation.json\n";
  if (!j["ok"].get<bool>()) {
    std::cerr << "glissade-cli: " << a.walk << ": in simulation, " << sim::simulationFailure(j)
              << "\n";
    return 1;
  }
  return 0;
}

}  // namespace

Command addSimulate(CLI::App& app) {
  auto* sub = app.add_subcommand(
      "simulate", "Replay a walk in MuJoCo: does it stay up, slip, or touch anything?");
  auto a = std::make_shared<SimulateArgs>();
  sub->add_option("scene", a->scene, "Scene file (YAML)")->required()->check(CLI::ExistingFile);
  sub->add_option("walk", a->walk, "walk.csv from plan")->required()->check(CLI::ExistingFile);
  sub->add_option("--out", a->out, "Output folder (default: the walk's folder)")
      ->check(outputFolder());
  addSimulationOptions(sub, a->options);
  sub->add_flag("--json", a->json, "Print simulation.json");
  return {sub, [=] { return run(*a); }};
}

}  // namespace glissade::cli
