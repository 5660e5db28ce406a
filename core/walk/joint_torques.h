#pragma once
#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/model/robot_model.h"
#include "core/walk/walk_trajectory.h"

namespace glissade::walk {

/// Share of the floor's wrench on the left sole: all of it or none in single support; in double
/// support where the ZMP lies between the sole centres l and r (Kajita et al. 2014, ch. 3 use
/// the same ratio), within [0.01, 0.99].
double leftSoleShare(Support support, const Eigen::Vector2d& zmp, const Eigen::Vector2d& l,
                     const Eigen::Vector2d& r);

/// Joint torques of a walk by Newton-Euler inverse dynamics, without a simulator (issue 41): each
/// link's motion by central differences of its poses over the samples, its inertial wrench
/// m (a - g), I w' + w x I w, and the backward recursion summing them (RNEA's second pass) less
/// the floor's wrenches on the soles. In double support the floor's wrench is split as the
/// simulation's feed-forward splits it (sim/feedforward.h): the least norm, weighted by each
/// sole's share of the planned ZMP between the sole centres. A mimic joint's torque goes to its
/// master, by its multiplier (virtual work). Per sample: (nv) generalized forces; the free flyer's
/// rows are what the floor could not supply (zero up to round-off).
std::vector<Eigen::VectorXd> walkTorques(const model::RobotModel& m, const WalkTrajectory& walk);
/// The same, given the walk's multibody ZMP (multibody_zmp.h) at every sample.
std::vector<Eigen::VectorXd> walkTorques(const model::RobotModel& m, const WalkTrajectory& walk,
                                         const std::vector<Eigen::Vector2d>& zmp);

/// The largest |torque| one joint needs along the walk, and when.
struct TorquePeak {
  std::string joint;
  int dof = -1;
  double peak = 0;   ///< N m (N for a prismatic joint)
  double limit = 0;  ///< URDF effort (inf: none)
  double at = 0;     ///< s
  double ratio() const { return limit > 0 ? peak / limit : 0; }
};

/// Per actuated joint (every dof past the free flyer), highest ratio to its limit first.
std::vector<TorquePeak> torquePeaks(const model::RobotModel& m, const WalkTrajectory& walk,
                                    const std::vector<Eigen::VectorXd>& torques);

}  // namespace glissade::walk
