#pragma once
#include <nlohmann/json.hpp>
#include <string>

#include "core/model/robot_model.h"
#include "core/sim/simulation.h"

namespace glissade::sim {

/// simulation.csv: t, the configuration columns (model.q_names: root_x .. root_qw is the base
/// pose), cop_x, cop_y (measured), zmp_x, zmp_y (planned multibody ZMP), force_left, force_right
/// (vertical force on each sole, N).
std::string simulationCsv(const model::RobotModel& m, const SimResult& r);

/// simulation.json: the verdict (ok, fell, fell_at), the errors against the plan, the obstacle
/// contacts, the torques against their limits, the options used and the speed.
nlohmann::json simulationJson(const SimResult& r, const SimOptions& o);

/// simulation.json as a few lines: the verdict, the errors, the contacts, the torques, the speed.
std::string simulationSummary(const nlohmann::json& j);
/// Why simulation.json's walk is not ok, in a few words: it fell, a joint stayed saturated, or
/// it touched an obstacle.
std::string simulationFailure(const nlohmann::json& j);

/// Reads simulation.csv's t, configuration and (where present) CoP columns. Throws
/// LoadError naming the file, line and column.
std::vector<SimSample> readSimulationCsv(const model::RobotModel& m, const std::string& file);

}  // namespace glissade::sim
