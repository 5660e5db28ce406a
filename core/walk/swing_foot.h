#pragma once
#include <Eigen/Geometry>

#include "core/walk/footsteps.h"

namespace glissade::walk {

/// The swing sole at phase tau in [0, 1] from `from` to `to`: x, y and yaw follow the minimum-jerk
/// quintic 10t^3 - 15t^4 + 6t^5 (zero velocity and acceleration at both ends), z the bump
/// 64 h t^3 (1 - t)^3 (height h at mid-swing, zero velocity and acceleration at lift-off and
/// touch-down); the sole stays flat. C2 in time.
/// The minimum-jerk quintic 10t^3 - 15t^4 + 6t^5 of t clamped to [0, 1].
double minimumJerk(double t);

Eigen::Isometry3d swingPose(const Footprint& from, const Footprint& to, double height, double tau);

}  // namespace glissade::walk
