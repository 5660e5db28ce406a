#pragma once
#include <Eigen/Core>
#include <vector>

#include "core/model/gait.h"

namespace glissade::planning {

/// How fast a gait moves the base (issue 36: a sliding path costs the time its walk takes).
struct WalkRates {
  double forward = 0, backward = 0, sideways = 0;  ///< m/s
  double turn = 0;                                 ///< rad/s
};

/// From the gait's step bounds over one step's time: forward and backward its longest steps;
/// sideways half the span of its lateral bounds, as the other foot follows; turning a quarter of
/// its yaw span. On the spot a step pair now turns the whole span (placeFootsteps sets the
/// turning foot out), but walking sideways the lateral bounds hold the turn near a quarter, and
/// hand goals ordered by half the span walked slower on the corpus (5 of its problems, 2 faster).
WalkRates walkRates(const model::Gait& g);

/// Time the gait needs to move the base from q0 to q1: the slowest of the displacement along and
/// across their mean heading and of the turn, each at its own rate.
double walkTime(const WalkRates& r, const Eigen::VectorXd& q0, const Eigen::VectorXd& q1);
/// The same for a base displaced by d while its yaw turns from y0 to y1.
double walkTime(const WalkRates& r, const Eigen::Vector2d& d, double y0, double y1);
/// Summed over a path's segments.
double walkTime(const WalkRates& r, const std::vector<Eigen::VectorXd>& path);
/// The least time to walk from q0 to q1 as the crow flies: turn to face q1, walk, turn to its yaw
/// (or sidestep, where that is quicker).
double directWalkTime(const WalkRates& r, const Eigen::VectorXd& q0, const Eigen::VectorXd& q1);

}  // namespace glissade::planning
