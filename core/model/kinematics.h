#pragma once
#include <Eigen/Core>

#include "core/model/robot_data.h"
#include "core/model/robot_model.h"

namespace glissade::model {

using Matrix6Xd = Eigen::Matrix<double, 6, Eigen::Dynamic>;

/// Where a Jacobian's rows are expressed: origin at the frame in both cases; axes of the world
/// (kWorldAligned) or of the frame (kLocal). Rows: linear velocity, then angular velocity.
enum class ReferenceFrame { kWorldAligned, kLocal };

/// Poses of every link and frame (data.oMl, data.oMf) and world joint axes.
void forwardKinematics(const RobotModel& model, RobotData& data, const Eigen::VectorXd& q);

/// 6 x nv Jacobian of a frame, after forwardKinematics. J is resized and overwritten.
void frameJacobian(const RobotModel& model, const RobotData& data, int frame, ReferenceFrame rf,
                   Matrix6Xd& J);

/// 3 x nv Jacobian of the world velocity of a point fixed to a link (point in world coordinates).
void pointJacobian(const RobotModel& model, const RobotData& data, int link,
                   const Eigen::Vector3d& point, Eigen::Matrix3Xd& J);

/// Centre of mass after forwardKinematics; also fills data.subtree_* and data.com, data.mass.
const Eigen::Vector3d& centerOfMass(const RobotModel& model, RobotData& data);

/// 3 x nv CoM Jacobian, after centerOfMass.
void comJacobian(const RobotModel& model, const RobotData& data, Eigen::Matrix3Xd& J);

/// Largest distance any point of the robot moves between q0 and q1: over the corners of every
/// collision and visual shape's box and every link origin (metres, a physical bound where a
/// configuration-space distance adds metres and radians).
double largestPointMove(const RobotModel& model, const Eigen::VectorXd& q0,
                        const Eigen::VectorXd& q1);
/// The same between two configurations' forward kinematics (data.oMl filled).
double largestPointMove(const RobotModel& model, const RobotData& d0, const RobotData& d1);

}  // namespace glissade::model
