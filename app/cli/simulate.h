#pragma once
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>
#include <string>

#include "core/scene/scene.h"
#include "core/sim/simulation.h"
#include "render/draw_list.h"

namespace glissade::cli {

/// --friction, --servo-hz, --no-feedforward, --hold: shared by simulate, plan and bench.
void addSimulationOptions(CLI::App* sub, sim::SimOptions& o);

/// Simulates a walk of the scene, writes out/simulation.csv and out/simulation.json (when out is
/// not empty) and returns simulation.json's content.
nlohmann::json simulateAndWrite(const scene::Scene& s, const walk::WalkTrajectory& w,
                                const sim::SimOptions& o, const std::string& out);

/// --simulation FILE of render and video: simulation.csv as the replay drawn over the walk.
render::Replay readReplay(const model::RobotModel& m, const std::string& file);

}  // namespace glissade::cli
