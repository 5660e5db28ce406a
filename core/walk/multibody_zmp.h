#pragma once
#include <Eigen/Core>
#include <vector>

#include "core/model/polygon.h"
#include "core/model/robot_model.h"
#include "core/walk/walk_trajectory.h"

namespace glissade::walk {

/// The ZMP of the whole-body motion at each configuration (floor z = 0, samples dt apart):
/// p_x = (sum m_i (z_i'' + g) x_i - sum m_i x_i'' z_i - sum Ldot_i,y) / sum m_i (z_i'' + g), and
/// p_y alike with + Ldot_i,x (Kajita et al., Introduction to Humanoid Robotics, 2014, ch. 3),
/// from central differences of each link's CoM and angular momentum R I R^T w.
std::vector<Eigen::Vector2d> multibodyZmp(const model::RobotModel& m,
                                          const std::vector<Eigen::VectorXd>& qs, double dt,
                                          double g = 9.81);

/// Convex hull (counter-clockwise) of the soles on the floor at a sample: both in double
/// support, the stance sole otherwise.
std::vector<Eigen::Vector2d> supportPolygon(const WalkSample& s, const Eigen::Vector2d& sole);

using model::polygonMargin;

/// The smallest support-polygon margin of the samples' multibody ZMP (their `zmp`), and its
/// sample.
std::pair<double, size_t> minZmpMargin(const model::RobotModel& m, const WalkTrajectory& traj);

}  // namespace glissade::walk
