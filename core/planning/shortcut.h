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

}  // namespace glissade::planning
