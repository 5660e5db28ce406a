#pragma once
#include <random>
#include <string>
#include <vector>

#include "core/planning/manifold.h"
#include "core/planning/termination.h"
#include "core/scene/scene.h"

namespace glissade::planning {

struct GoalSet {
  bool ok = false;
  std::string message;  ///< why not, naming the pair or constraint
  std::vector<Eigen::VectorXd> configurations;
};

/// Stage 1's goal configurations on the manifold: the start's posture moved to a base pose and
/// projected; a full configuration projected; or, for a hand target, up to `count` diverse
/// collision-free configurations projecting random ones onto the stability constraints with
/// the hand task below them (both required).
GoalSet makeGoals(const scene::Scene& scene, const Eigen::VectorXd& start, Manifold& manifold,
                  int count, int attempts, double joint_spread, std::mt19937_64& rng,
                  const Termination& stop, double heading_share = 0);

}  // namespace glissade::planning
