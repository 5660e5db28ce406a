#pragma once
#include <Eigen/Core>
#include <vector>

#include "core/model/gait.h"

namespace glissade::planning {

/// How fast a gait moves the base (issue 36: a sliding path costs the time its walk takes).
struct WalkRates {
  double forward = 0, backward = 0, sideways = 0;  ///< m/s
  double turn = 0;                                 ///< rad/s, on the spot
  double step = 0;                                 ///< s a step
  double inward = 0, outward = 0;  ///< rad a step may turn its foot toward / away from the other
};

/// From the gait's step bounds over one step's time: forward and backward its longest steps;
/// sideways half the span of its lateral bounds, as the other foot follows; a step pair on the
/// spot turns the whole yaw span (placeFootsteps sets the turning foot out).
WalkRates walkRates(const model::Gait& g);

/// Time the gait needs to move the base from q0 to q1: the slower of the displacement across
/// their mean heading, at the sideways rate, and of the one along it with the turn. The feet land
/// on the path, so a step that turns its foot toward the other turns it the path's turn over its
/// stride, within `inward`, and one that turns it away within `outward`: a step pair advances
/// min(stride, inward / k) + min(stride, outward / k) where the path turns k rad a metre (hrp2c:
/// full strides up to 0.5 rad/m, the whole yaw span on the spot).
double walkTime(const WalkRates& r, const Eigen::VectorXd& q0, const Eigen::VectorXd& q1);
/// The same for a base displaced by d while its yaw turns from y0 to y1.
double walkTime(const WalkRates& r, const Eigen::Vector2d& d, double y0, double y1);
/// Summed over a path's segments.
double walkTime(const WalkRates& r, const std::vector<Eigen::VectorXd>& path);
/// The least time to walk from q0 to q1 as the crow flies: turn to face q1, walk, turn to its yaw
/// (or sidestep, where that is quicker).
double directWalkTime(const WalkRates& r, const Eigen::VectorXd& q0, const Eigen::VectorXd& q1);

}  // namespace glissade::planning
