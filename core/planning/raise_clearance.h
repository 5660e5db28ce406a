#pragma once
#include <Eigen/Core>
#include <vector>

#include "core/planning/manifold.h"
#include "core/planning/termination.h"

namespace glissade::planning {

struct RaiseClearanceOptions {
  bool enabled = true;
  double room = 0.04;      ///< configurations nearer than this to an obstacle move away, up to it
  double probe = 0.01;     ///< finite-difference step of the distance's slope across the way (m)
  double max_step = 0.02;  ///< longest shift per Newton step (m)
  int iterations = 6;      ///< Newton steps per configuration
  int smooth = 2;          ///< shifts averaged over +-this many neighbours: the feet do not zigzag
};

/// Raises the path's clearance in narrow passages where there is room (issue 13): each
/// configuration nearer than `room` to an obstacle has its base shifted on the floor across its
/// way (square to the base's direction of travel), by Newton steps on that distance, until it
/// keeps `room` or no longer gains; the shifts are averaged over neighbours. A shift on the floor
/// keeps static stability and moves no link against another, so only the obstacles bound it: a
/// shifted configuration comes no nearer to them than it was, and the shifted path is certified
/// segment by segment, failures put back. Yaw and joints stay, and so do the ends. Where the
/// nearest obstacle is above or below (a bar over the head), a shift on the floor gains little and
/// none is made. Deterministic. Returns the number of configurations shifted.
int raiseClearance(Manifold& manifold, std::vector<Eigen::VectorXd>& path,
                   const RaiseClearanceOptions& options, const Termination& stop);

}  // namespace glissade::planning
