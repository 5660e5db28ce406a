#pragma once
#include "core/model/robot_model.h"
#include "core/walk/walk_trajectory.h"

namespace glissade::walk {

/// Cuts the walk's last standing still where no point of the robot has farther than `tolerance`
/// (m) left to move: the CoM comes to rest over the feet with the cart-table time constant
/// (about 0.3 s), so the last of the generator's fixed settling time moves nothing one could
/// see. What is left moves the end by up to `tolerance`, so keep it well under the goal's. Only
/// samples on both feet under a constant ZMP reference are cut. Returns the seconds cut.
double trimStandingEnd(const model::RobotModel& m, WalkTrajectory& walk, double tolerance);

}  // namespace glissade::walk
