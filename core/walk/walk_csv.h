#pragma once
#include <string>

#include "core/model/robot_model.h"
#include "core/walk/walk_trajectory.h"

namespace glissade::walk {

/// walk.csv: t, the configuration columns (model.q_names), com_x, com_y, com_z, zmp_ref_x,
/// zmp_ref_y, zmp_cart_x, zmp_cart_y, zmp_x, zmp_y (multibody), support (double, left, right).
std::string walkCsv(const model::RobotModel& m, const WalkTrajectory& traj);

/// footsteps.csv: step, foot, x, y, yaw, s (sliding-path parameter), t_lift, t_land, height.
std::string footstepsCsv(const WalkTrajectory& traj);

/// Reads walk.csv: t, the configuration and support columns are required (any order), the CoM
/// and ZMP columns are read where present. dt is taken from the first two rows. Throws
/// LoadError naming the file, line and column.
WalkTrajectory readWalkCsv(const model::RobotModel& m, const std::string& file);

}  // namespace glissade::walk
