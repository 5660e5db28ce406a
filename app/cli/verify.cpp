// glissade-cli verify: re-checks a planned sliding path or walk independently of the planner.
#include <cmath>
#include <cstdio>
#include <iostream>
#include <limits>
#include <memory>

#include "app/cli/cli_util.h"
#include "app/cli/commands.h"
#include "core/collision/queries.h"
#include "core/io/csv.h"
#include "core/model/collision_proxy.h"
#include "core/model/kinematics.h"
#include "core/planning/path_check.h"
#include "core/walk/walk_check.h"
#include "core/walk/walk_csv.h"

namespace glissade::cli {

namespace {

int reportFailure(const std::string& file, bool ok, const std::string& violation) {
  if (ok) return 0;
  std::cerr << "glissade-cli: " << file << ": " << violation << "\n";
  return 1;
}

int verifyPath(const scene::Scene& s, const collision::CollisionModel& cm, const std::string& file,
               bool json) {
  const planning::SlidingPath path = planning::readSlidingPathCsv(*s.robot, file);
  const double t0 = now();
  // As stage 1 planned it: the feet and shins pass through what the walk steps over.
  const std::unique_ptr<collision::CollisionModel> stepping = cm.steppingOver();
  const planning::PathCheck c = planning::checkSlidingPath(s, stepping ? *stepping : cm, path);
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
  return reportFailure(file, c.ok, c.violation);
}

nlohmann::json torquesJson(const std::vector<walk::TorquePeak>& peaks) {
  nlohmann::json out = nlohmann::json::array();
  for (const auto& p : peaks)
    out.push_back({{"joint", p.joint},
                   {"peak", p.peak},
                   {"limit", std::isfinite(p.limit) ? nlohmann::json(p.limit) : nlohmann::json()},
                   {"ratio", p.ratio()},
                   {"at", p.at}});
  return out;
}

// The joints nearest their limits, and what the limits are worth.
void printTorques(const model::RobotModel& m, const std::vector<walk::TorquePeak>& peaks) {
  std::cout << "joint torques, peak against effort limit ("
            << (m.effort_limits_published ? "published"
                                          : "placeholders, not held: profile effort_limits")
            << "):\n";
  for (size_t i = 0; i < peaks.size() && i < 8; ++i) {
    char line[160];
    std::snprintf(line, sizeof line, "  %-16s %7.1f / %6.1f N m (%3.0f %%) at t = %.2f s\n",
                  peaks[i].joint.c_str(), peaks[i].peak, peaks[i].limit, 100 * peaks[i].ratio(),
                  peaks[i].at);
    std::cout << line;
  }
  if (peaks.size() > 8) std::cout << "  and " << peaks.size() - 8 << " more, lower (--json)\n";
}

int verifyWalk(const scene::Scene& s, const collision::CollisionModel& cm, const std::string& file,
               bool json) {
  const walk::WalkTrajectory w = walk::readWalkCsv(*s.robot, file);
  const double t0 = now();
  const walk::WalkCheck c = walk::checkWalk(s, cm, w);
  const double seconds = now() - t0;
  if (json) {
    nlohmann::json j{{"ok", c.ok},
                     {"kind", "walk"},
                     {"rows", w.samples.size()},
                     {"duration", w.duration()},
                     {"samples", c.samples},
                     {"max_slip", c.max_slip},
                     {"max_contact", c.max_contact},
                     {"max_com_height", c.max_com_height},
                     {"max_waist", c.max_waist},
                     {"seconds", seconds}};
    j["violation"] = c.ok ? nlohmann::json() : nlohmann::json(c.violation);
    j["at"] = c.ok ? nlohmann::json() : nlohmann::json(c.at);
    j["min_zmp_margin"] = c.ok ? nlohmann::json(c.min_zmp_margin) : nlohmann::json();
    if (std::isfinite(c.step_over_clearance.distance))
      j["step_over_clearance"] = {{"distance", c.step_over_clearance.distance},
                                  {"link", c.step_over_clearance.first},
                                  {"obstacle", c.step_over_clearance.second}};
    j["torques"] = torquesJson(c.torques);
    j["effort_limits"] = s.robot->effort_limits_published ? "published" : "placeholder";
    printJson(j);
  } else if (c.ok) {
    std::cout << file << ": sound: " << w.samples.size() << " samples (" << w.duration() << " s), "
              << c.samples << " collision checks; max slip " << c.max_slip << ", max sole lift "
              << c.max_contact << ", CoM height within " << c.max_com_height << " m, waist within "
              << c.max_waist << " rad, min multibody ZMP margin " << c.min_zmp_margin << " m\n";
    if (std::isfinite(c.step_over_clearance.distance))
      std::cout << "  stepping over: " << c.step_over_clearance.first << " passes "
                << c.step_over_clearance.distance << " m from " << c.step_over_clearance.second
                << " at its nearest\n";
  }
  if (!json && !c.torques.empty()) printTorques(*s.robot, c.torques);
  return reportFailure(file, c.ok, c.violation);
}

// The scene with the robot's collision meshes as the URDF writes them, in place of the convex
// pieces its profile's collision_geometry made of them.
scene::Scene withExactMeshes(scene::Scene s) {
  auto robot = std::make_shared<model::RobotModel>(*s.robot);
  model::applyCollisionGeometry(*robot, model::CollisionGeometry::Exact);
  s.robot = std::move(robot);
  return s;
}

// Least distance of the walk's samples to the room and between checked robot pairs, and where.
collision::Contact closestApproach(const collision::CollisionModel& cm,
                                   const walk::WalkTrajectory& w, double& at) {
  model::RobotData rd(cm.robot());
  collision::CollisionData cd(cm);
  collision::Contact best;
  best.distance = std::numeric_limits<double>::infinity();
  for (const auto& sample : w.samples) {
    model::forwardKinematics(cm.robot(), rd, sample.q);
    collision::updatePlacements(cm, rd, cd);
    const collision::Contact c = collision::minimumDistance(cm, cd, true, best.distance);
    if (c.distance < best.distance && !c.first.empty()) {
      best = c;
      at = sample.t;
    }
  }
  return best;
}

int run(const std::string& scene_path, const std::string& file, bool exact, bool json) {
  const scene::Scene loaded = scene::loadScene(scene_path);
  const scene::Scene s = exact ? withExactMeshes(loaded) : loaded;
  if (exact && !json)
    std::cout << "checking against the robot's collision meshes as written, not its "
              << model::collisionGeometryName(loaded.robot->collision_geometry) << " pieces\n";
  const io::CsvTable table = io::CsvTable::read(file);
  const collision::CollisionModel cm(s.robot, s.obstacles);
  if (table.column("s") >= 0) return verifyPath(s, cm, file, json);
  if (table.column("t") >= 0 && table.column("support") >= 0) {
    const int status = verifyWalk(s, cm, file, json);
    if (exact && !json) {
      double at = 0;
      const collision::Contact c = closestApproach(cm, walk::readWalkCsv(*s.robot, file), at);
      std::cout << file << ": closest approach to the exact meshes " << c.distance << " m ("
                << c.first << " - " << c.second << ", t = " << at << " s)\n";
    }
    return status;
  }
  throw std::runtime_error(file +
                           ": header: expected a sliding path (a column 's') or a walk (columns "
                           "'t' and 'support')");
}

}  // namespace

Command addVerify(CLI::App& app) {
  auto* sub = app.add_subcommand(
      "verify", "Re-check a sliding path or a walk (collisions, limits, stability)");
  auto scene = std::make_shared<std::string>();
  auto file = std::make_shared<std::string>();
  auto json = std::make_shared<bool>(false);
  sub->add_option("scene", *scene, "Scene file (YAML)")->required()->check(CLI::ExistingFile);
  sub->add_option("path", *file, "sliding_path.csv or walk.csv from plan")
      ->required()
      ->check(CLI::ExistingFile);
  auto exact = std::make_shared<bool>(false);
  sub->add_flag("--exact", *exact,
                "Check against the robot's collision meshes as written, not their convex pieces "
                "(collision_geometry), and say how close the walk comes");
  sub->add_flag("--json", *json, "Print JSON");
  return {sub, [=] { return run(*scene, *file, *exact, *json); }};
}

}  // namespace glissade::cli
