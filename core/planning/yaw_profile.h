#pragma once
#include <Eigen/Core>
#include <vector>

#include "core/planning/manifold.h"
#include "core/planning/termination.h"
#include "core/planning/walk_time.h"

namespace glissade::planning {

struct YawProfileOptions {
  bool enabled = true;
  int yaws = 32;       ///< candidate yaws evenly round the circle, and each one's own
  double room = 0.08;  ///< a turn may bring the robot this close to obstacles, no closer
  /// Of profiles about as quick, the one that turns less and backs less: s per rad turned and
  /// per metre walked backward (a gait's backward bound is often its forward one, as hrp2c's, but
  /// a walk faces what it walks to).
  double turn_cost = 0.05, backward_cost = 1.0;
  double least_saving = 0.5;  ///< s of walk a turned stretch must save, else it is left as it was
  int rounds = 40;            ///< lazy rounds: profile, check what it uses, forbid what fails
};

/// Chooses the base yaws of a dense sliding path, positions and joints kept, for the least walk
/// time (walkTime, from the gait's step bounds) by dynamic programming over each
/// configuration's own yaw and `yaws` yaws round the circle: a walk faces its way where the room
/// allows, and sidesteps or turns where that is quicker. A turn about the vertical keeps static
/// stability, so only collisions bound it: a candidate keeps min(room, the configuration's
/// clearance), a pair of neighbours their certified segment. Both are checked lazily, only on
/// the profile the program picks, which is picked again without what failed (after `rounds`,
/// the quickest over what was found free); the path's own yaws are free, so it walks no slower
/// than before. A turned stretch that saves less than least_saving is put back: the model takes
/// the gait's bounds, not the footsteps placed within them, and a small wobble of the yaw costs
/// those more than it saves. The ends stay. Deterministic. Returns the number of configurations
/// turned.
int profileYaws(Manifold& manifold, std::vector<Eigen::VectorXd>& path, const WalkRates& rates,
                const YawProfileOptions& options, const Termination& stop);

}  // namespace glissade::planning
