#pragma once
#include <Eigen/Core>
#include <vector>

#include "core/planning/manifold.h"
#include "core/planning/termination.h"

namespace glissade::planning {

struct FaceTravelOptions {
  bool enabled = true;
  double window = 0.3;     ///< travel direction: base displacement over +-window of base path (m)
  double smooth = 0.15;    ///< turns smoothed over +-smooth of base path (m)
  double turn_rate = 1.5;  ///< largest change of the turn per metre of base path (rad/m)
  double room = 0.08;      ///< a turn may bring the robot this close to obstacles, no closer
  int rounds = 4;          ///< repairs where the turned path fails its certification
};

/// Turns the base of a dense sliding path toward its direction of travel wherever the obstacles
/// allow, every other coordinate kept: a walk covers 0.2 m a step facing its way and 5 cm
/// sideways. A turn about the vertical keeps static stability, so only collisions bound it. Each
/// configuration takes the largest free share of its turn (no closer to an obstacle than
/// min(room, its clearance before)); the shares are then the least over +-smooth, averaged, and
/// the turn ramps at most turn_rate per metre of base path, so the walk sees no zigzag and no turn
/// on the spot. The ends stay. The turned path is certified segment by segment and the shares
/// lowered around a failure (halved, at last zeroed). Deterministic. Returns the number of
/// configurations turned (0: the path is unchanged).
int faceTravel(Manifold& manifold, std::vector<Eigen::VectorXd>& path,
               const FaceTravelOptions& options, const Termination& stop);

}  // namespace glissade::planning
