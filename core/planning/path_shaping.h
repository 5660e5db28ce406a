#pragma once
#include <Eigen/Core>
#include <random>
#include <vector>

#include "core/planning/manifold.h"
#include "core/planning/sliding_options.h"
#include "core/planning/termination.h"
#include "core/planning/walk_time.h"

namespace glissade::planning {

/// Stage 1's shaping passes on a dense, certified sliding path, in order: random shortcuts of the
/// whole configuration, then of one limb at a time, then of the base alone (shortcut.h); the base
/// turned toward its way (faceTravel), its yaws then chosen for the least walk time at `rates`
/// (profileYaws), and square over what the feet step over (squareCrossings); last, the base
/// shifted away from obstacles it passes near (raiseClearance). Each pass keeps the path
/// certified and its ends. Fills stats' counts and seconds of each pass. Deterministic for a
/// given rng state.
void shapePath(Manifold& manifold, std::vector<Eigen::VectorXd>& path,
               const SlidingOptions& options, const WalkRates& rates, std::mt19937_64& rng,
               const Termination& stop, SlidingStats& stats);

}  // namespace glissade::planning
