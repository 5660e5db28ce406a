#pragma once
#include <Eigen/Geometry>

#include "core/walk/footsteps.h"
#include "core/walk/walk_trajectory.h"

namespace glissade::walk {

/// The swing sole at phase tau in [0, 1] from `from` to `to`: x, y and yaw follow the minimum-jerk
/// quintic 10t^3 - 15t^4 + 6t^5 (zero velocity and acceleration at both ends), z the bump
/// 64 h t^3 (1 - t)^3 (height h at mid-swing, zero velocity and acceleration at lift-off and
/// touch-down); the sole stays flat. C2 in time.
/// The minimum-jerk quintic 10t^3 - 15t^4 + 6t^5 of t clamped to [0, 1].
double minimumJerk(double t);

Eigen::Isometry3d swingPose(const Footprint& from, const Footprint& to, double height, double tau);

/// A swing over an obstacle: the sole rises straight up to `height` over the first `rise` of
/// the swing, moves across at that height (x, y and yaw by the minimum-jerk quintic), and comes
/// straight down over the last `rise`; each part starts and ends at rest, so C2 in time. It
/// passes over anything lower than `height` between the footprints, however long the step.
Eigen::Isometry3d crossingPose(const Footprint& from, const Footprint& to, double height,
                               double rise, double tau);

/// The pose of a step's swing sole at phase tau in [0, 1].
Eigen::Isometry3d swingPose(const Step& step, double tau);

}  // namespace glissade::walk
