#pragma once
#include <random>
#include <vector>

#include "core/planning/manifold.h"
#include "core/planning/termination.h"

namespace glissade::planning {

/// Shortens a dense manifold path: tries `attempts` random pairs (i, j) and replaces the
/// stretch between them by the manifold walk from i to j when that walk is certified, shorter,
/// and keeps from the obstacles min(room, the least clearance along the stretch). The first
/// attempt joins the two ends. Returns the number of shortcuts taken.
int shortcutPath(Manifold& manifold, std::vector<Eigen::VectorXd>& path, int attempts, double room,
                 std::mt19937_64& rng, const Termination& stop);

/// Partial shortcuts of the base alone: tries `attempts` random stretches (i, j) and slides the
/// bases between them onto the straight line from path[i]'s to path[j]'s, yaw and joints kept,
/// where that shortens the base's way by 2 % or more. A shift on the floor keeps static stability,
/// so only the obstacles bound it: each moved configuration keeps min(room, its clearance before)
/// and the moved stretch is certified. The first attempt joins the two ends. Returns the number
/// of shortcuts taken.
int straightenBase(Manifold& manifold, std::vector<Eigen::VectorXd>& path, int attempts,
                   double room, std::mt19937_64& rng, const Termination& stop);

/// The upper body's limbs as groups of configuration indices: each the chain of one-dof joints
/// below the tree's last branching above it (an arm, the head, the chest). Joints on a foot's
/// chain and locked ones are in none: the projection moves the legs.
std::vector<std::vector<int>> limbGroups(const model::RobotModel& m);

/// Partial shortcuts of one limb at a time (issue 13: one group straightens where another cannot):
/// tries `attempts` (group, stretch) pairs, the whole path first for each group, and sets the
/// group's joints between path[i] and path[j] on the straight line between theirs, paced as
/// before, where that shortens the group's travel by 2 % or more. The rest of each
/// configuration is projected back onto the manifold (the arms move the CoM); each moved one is
/// valid and keeps min(room, its clearance before) from the obstacles, and the stretch is
/// certified. Returns the number of shortcuts taken.
int straightenLimbs(Manifold& manifold, std::vector<Eigen::VectorXd>& path, int attempts,
                    double room, std::mt19937_64& rng, const Termination& stop);

}  // namespace glissade::planning
