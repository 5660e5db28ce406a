// glissade-cli verify: re-checks a planned sliding path independently of the planner.
#include <iostream>

#include "app/cli/cli_util.h"
#include "app/cli/commands.h"
#include "core/io/csv.h"
#include "core/planning/path_check.h"

namespace glissade::cli {

namespace {

int run(const std::string& scene_path, const std::string& file, bool json) {
  const scene::Scene s = scene::loadScene(scene_path);
  if (io::CsvTable::read(file).column("s") < 0)
    throw std::runtime_error(file + ": header: expected a sliding path (a column 's')");
  const planning::SlidingPath path = planning::readSlidingPathCsv(*s.robot, file);
  const collision::CollisionModel cm(s.robot, s.obstacles);
  const double t0 = now();
  const planning::PathCheck c = planning::checkSlidingPath(s, cm, path);
  const double seconds = now() - t0;
  if (json) {
    nlohmann::json j{
        {"ok", c.ok},           {"kind", "sliding_path"},         {"rows", path.size()},
        {"samples", c.samples}, {"max_residual", c.max_residual}, {"seconds", seconds}};
    j["violation"] = c.ok ? nlohmann::json() : nlohmann::json(c.violation);
    j["at"] = c.ok ? nlohmann::json() : nlohmann::json(c.at);
    j["min_clearance"] = c.ok ? nlohmann::json(c.min_clearance) : nlohmann::json();
    printJson(j);
  } else if (c.ok) {
    std::cout << file << ": sound: " << path.size() << " configurations, " << c.samples
              << " checked, max residual " << c.max_residual << ", min clearance "
              << c.min_clearance << " m\n";
  }
  if (!c.ok) {
    std::cerr << "glissade-cli: " << file << ": " << c.violation << "\n";
    return 1;
  }
  return 0;
}

}  // namespace

Command addVerify(CLI::App& app) {
  auto* sub =
      app.add_subcommand("verify", "Re-check a sliding path (collisions, limits, stability)");
  auto scene = std::make_shared<std::string>();
  auto file = std::make_shared<std::string>();
  auto json = std::make_shared<bool>(false);
  sub->add_option("scene", *scene, "Scene file (YAML)")->required()->check(CLI::ExistingFile);
  sub->add_option("path", *file, "sliding_path.csv from plan")
      ->required()
      ->check(CLI::ExistingFile);
  sub->add_flag("--json", *json, "Print JSON");
  return {sub, [=] { return run(*scene, *file, *json); }};
}

}  // namespace glissade::cli
