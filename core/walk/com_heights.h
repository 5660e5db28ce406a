#pragma once
#include <vector>

#include "core/model/robot_model.h"
#include "core/planning/sliding_path.h"
#include "core/walk/walk_trajectory.h"

namespace glissade::walk {

/// The CoM height the walk holds at each sample: the sliding path's at the sample's parameter
/// (its knees bent under a bar), sunk by the legs' drop over the steps across obstacles (bent
/// knees reach farther), down over the `ramp` before and up over the one after. Crossings whose
/// ramps would meet sink as one, so the height stays smooth (C2) between them. The path's
/// height is eroded and then averaged over +-`window` (s): never above the path's, and sinking
/// smoothly. A path at one height (within 0.1 mm of z0) gives z0.
std::vector<double> comHeights(const model::RobotModel& m, const planning::SlidingPath& path,
                               const WalkTrajectory& traj, double z0, double drop, double ramp,
                               double window);

}  // namespace glissade::walk
