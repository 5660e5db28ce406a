#pragma once
#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/io/csv.h"
#include "core/model/robot_model.h"

namespace glissade::planning {

/// Stage 1's result: a dense sequence of statically stable configurations. Consecutive ones are
/// joined by the configuration-space geodesic (model::interpolate), certified collision-free.
struct SlidingPath {
  std::vector<Eigen::VectorXd> configurations;
  std::vector<double> s;          ///< path parameter: cumulative configuration distance
  std::vector<double> residuals;  ///< max constraint residual at each configuration
  double length() const { return s.empty() ? 0.0 : s.back(); }
  size_t size() const { return configurations.size(); }
  /// Configuration at path parameter s (clamped), interpolated between neighbours.
  Eigen::VectorXd at(const model::RobotModel& m, double s) const;
};

/// Fills s from the configurations.
void computeParameter(const model::RobotModel& m, SlidingPath& path);

/// CSV text: header "s" then the configuration columns (model.q_names), one row per
/// configuration.
std::string slidingPathCsv(const model::RobotModel& m, const SlidingPath& path);

/// The configuration columns (model.q_names, any order) of every row; base quaternion normalised.
/// Throws LoadError naming the file, line and column.
std::vector<Eigen::VectorXd> configurationsFromCsv(const model::RobotModel& m,
                                                   const io::CsvTable& table);

/// Reads a path CSV (the `s` column optional; configuration columns by name, any order; base
/// quaternion normalised). Throws LoadError naming the file, line and column.
SlidingPath readSlidingPathCsv(const model::RobotModel& m, const std::string& path);

}  // namespace glissade::planning
