#pragma once
#include <random>
#include <vector>

#include "core/planning/manifold.h"
#include "core/planning/termination.h"

namespace glissade::planning {

/// Shortens a dense manifold path: tries `attempts` random pairs (i, j) and replaces the
/// stretch between them by the manifold walk from i to j when that walk is certified and
/// shorter. The first attempt joins the two ends. Returns the number of shortcuts taken.
int shortcutPath(Manifold& manifold, std::vector<Eigen::VectorXd>& path, int attempts,
                 std::mt19937_64& rng, const Termination& stop);

/// Partial shortcuts of the base alone: tries `attempts` random stretches (i, j) and slides the
/// bases between them onto the straight line from path[i]'s to path[j]'s, yaw and joints kept,
/// where that shortens the base's way by 2 % or more. A shift on the floor keeps static stability,
/// so only the obstacles bound it: each moved configuration keeps min(room, its clearance before)
/// and the moved stretch is certified. The first attempt joins the two ends. Returns the number
/// of shortcuts taken.
int straightenBase(Manifold& manifold, std::vector<Eigen::VectorXd>& path, int attempts,
                   double room, std::mt19937_64& rng, const Termination& stop);

}  // namespace glissade::planning
