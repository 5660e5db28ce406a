#pragma once
#include <Eigen/Core>
#include <vector>

#include "core/planning/manifold.h"
#include "core/planning/ompl_space.h"
#include "core/planning/sliding_options.h"
#include "core/planning/termination.h"

namespace glissade::planning {

/// What the search found.
struct RootedSearchResult {
  bool solved = false;
  bool spent = false;  ///< it stopped at the sample budget
  unsigned nodes = 0;  ///< the last RRTConnect's tree size
  /// The certified chains through the waypoints, start to goal (dense). Empty unless solved, or
  /// where a chain could not be certified again (an internal error).
  std::vector<Eigen::VectorXd> path;
};

/// Stage 1's search (Dalibard et al. 2011, section III) on the manifold: RRTConnect, every local
/// path walked and certified, rooted at the straight way's passages (findPassages): from the
/// start through each passage's entrance and exit to the goals, a passage whose legs fail within
/// options.passage_samples left out, and a leg whose straight local path (or a slide and a
/// posture change where the robot stands) is certified taking no search. `budget` caps the
/// samples of all legs (0: none). Fills stats' trees, passages and waypoints. Deterministic.
RootedSearchResult searchRooted(Manifold& manifold, const SamplingRegion& region,
                                const Eigen::VectorXd& start,
                                const std::vector<Eigen::VectorXd>& goals,
                                const SlidingOptions& options, unsigned seed, long budget,
                                const Termination& stop, SlidingStats& stats);

}  // namespace glissade::planning
