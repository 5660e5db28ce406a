#pragma once
#include <Eigen/Core>
#include <random>
#include <vector>

#include "core/model/robot_model.h"

namespace glissade::model {

// Configuration space of a free-flyer robot: q = [x y z qx qy qz qw, joints] (nq),
// tangent v = [body linear, body angular, joint rates] (nv). The free-flyer moves on SE(3):
// integrate(q, v) = M(q) * exp(v_ff), matching the Jacobians' free-flyer columns.

/// q (+) v.
Eigen::VectorXd integrate(const RobotModel& model, const Eigen::VectorXd& q,
                          const Eigen::VectorXd& v);
/// q1 (-) q0: the v with integrate(q0, v) = q1.
Eigen::VectorXd difference(const RobotModel& model, const Eigen::VectorXd& q0,
                           const Eigen::VectorXd& q1);
/// Point at parameter t on the geodesic from q0 to q1.
Eigen::VectorXd interpolate(const RobotModel& model, const Eigen::VectorXd& q0,
                            const Eigen::VectorXd& q1, double t);
/// Norm of the difference.
double distance(const RobotModel& model, const Eigen::VectorXd& q0, const Eigen::VectorXd& q1);
/// Uniform joints within limits (continuous: [-pi, pi]), base position uniform in [lo, hi],
/// uniformly random base orientation.
Eigen::VectorXd randomConfiguration(const RobotModel& model, std::mt19937_64& rng,
                                    const Eigen::Vector3d& base_lo, const Eigen::Vector3d& base_hi);
/// Clamps joints to their limits and normalises the quaternion.
void clampToLimits(const RobotModel& model, Eigen::VectorXd& q);
/// Adds spread[i] * (half the range) * U(-1, 1) to each joint's position q[i] (continuous joints:
/// a range of 2 pi), in link order, then clamps. spread has nq entries (base ones unused).
void perturbJoints(const RobotModel& model, Eigen::VectorXd& q, const Eigen::VectorXd& spread,
                   std::mt19937_64& rng);
/// The free flyer's yaw: its rotation about the world vertical.
double baseYaw(const Eigen::VectorXd& q);
/// q with the free flyer moved to (x, y) and turned to yaw about the world vertical; its height,
/// its tilt and the joints kept.
Eigen::VectorXd withBasePose(const Eigen::VectorXd& q, double x, double y, double yaw);
/// The way the free flyer travels on the floor from path[first]: entry k - first is its length up
/// to path[k], for k in [first, last].
std::vector<double> baseArc(const std::vector<Eigen::VectorXd>& path, int first, int last);
/// Configuration index of the first joint outside its limits by more than tol, -1 if none.
int jointOutsideLimits(const RobotModel& model, const Eigen::VectorXd& q, double tol = 1e-9);
/// True when joints are within limits (tolerance tol).
bool withinLimits(const RobotModel& model, const Eigen::VectorXd& q, double tol = 1e-9);
/// The neutral configuration: base at the origin, identity orientation, joints 0 (clamped).
Eigen::VectorXd neutral(const RobotModel& model);

}  // namespace glissade::model
