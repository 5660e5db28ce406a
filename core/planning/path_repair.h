#pragma once
#include <vector>

#include "core/planning/sliding_planner.h"

namespace glissade::planning {

/// Which parts of a sliding path planned before an edit still hold in the edited scene: each
/// configuration valid (limits, load, no collision), each segment certified, the first at the
/// scene's start and the last at its goal.
struct PathHold {
  std::vector<bool> configuration;  ///< per configuration
  std::vector<bool> segment;        ///< per segment k: configurations k and k + 1 joined
  bool starts = true, ends = true;  ///< at the scene's start, at its goal
  /// The stretch to plan again: configurations [first, last] replaced, first - 1 and last + 1
  /// kept (-1 and size when the start or the goal moved). Empty (first > last) when all holds.
  int first = 0, last = -1;
  bool holds() const { return first > last; }
};

/// Checks `path` against the scene on the manifold stage 1 plans on; the stretch to plan again
/// spans every broken segment, widened by `pad` configurations either side for room to turn.
PathHold checkHold(Manifold& manifold, const scene::Scene& scene,
                   const std::vector<Eigen::VectorXd>& path, int pad = 3);

/// Stage 1 after an edit (issue 38): the path planned before, kept wherever it still holds in
/// the edited scene, with only the stretch that does not planned again (planSliding from the
/// configuration before it to the one after it, or to the scene's goal where the goal moved;
/// from the scene's start where the start moved). Same scene, same path, same seed: same result.
/// `replanned` gets the number of configurations planned again (0: the path held as it was).
/// A failure says why; the caller then plans the whole scene.
SlidingResult repairSliding(const scene::Scene& scene, const collision::CollisionModel& cm,
                            const SlidingPath& before, const SlidingOptions& options,
                            const Termination& stop, int* replanned = nullptr);

}  // namespace glissade::planning
