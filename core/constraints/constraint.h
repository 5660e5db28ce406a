#pragma once
#include <Eigen/Core>
#include <memory>
#include <string>

#include "core/model/robot_data.h"
#include "core/model/robot_model.h"

namespace glissade::constraints {

/// A residual e(q) to drive to zero, with its analytic Jacobian de/dv (dim x nv, v the tangent
/// of model::integrate). compute() expects forwardKinematics and centerOfMass done on data.
class Constraint {
 public:
  virtual ~Constraint() = default;
  virtual int dim() const = 0;
  virtual std::string name() const = 0;
  virtual void compute(const model::RobotModel& model, const model::RobotData& data,
                       const Eigen::VectorXd& q, Eigen::Ref<Eigen::VectorXd> e,
                       Eigen::Ref<Eigen::MatrixXd> J) const = 0;
};

using ConstraintPtr = std::shared_ptr<const Constraint>;

/// Frame flat on the floor: origin height z = height, its z axis vertical (roll = pitch = 0).
ConstraintPtr soleOnFloor(int frame, double height = 0);
/// Frame's z axis vertical (roll = pitch = 0): a vertical waist.
ConstraintPtr frameVertical(int frame, const std::string& label);
/// Pose of frame b in frame a equals `relative` (position and log of the rotation error).
ConstraintPtr relativePose(int frame_a, int frame_b, const Eigen::Isometry3d& relative);
/// CoM x-y at the midpoint of two frames (the centre of the double-support polygon).
ConstraintPtr comOverMidpoint(int frame_a, int frame_b);
/// CoM height.
ConstraintPtr comHeight(double height);
/// CoM height within [lo, hi] (a knee bend allowed, Gait::duck).
ConstraintPtr comHeight(double lo, double hi);
/// The band of a CoM-height constraint (lo == hi for a height); false for any other constraint.
bool comHeightBand(const Constraint& c, double& lo, double& hi);
/// Frame origin at a world point.
ConstraintPtr framePosition(int frame, const Eigen::Vector3d& target, const std::string& label);
/// Frame orientation equal to a world rotation (log of the rotation error).
ConstraintPtr frameOrientation(int frame, const Eigen::Matrix3d& target, const std::string& label);
/// The given joints held at their values in `reference` (links with one-dof joints); as a soft
/// level, a posture task.
ConstraintPtr lockedJoints(const model::RobotModel& model, const std::vector<int>& links,
                           const Eigen::VectorXd& reference,
                           const std::string& label = "locked joints");
/// CoM x-y at a world point.
ConstraintPtr comXY(const Eigen::Vector2d& target);

/// Inverse of the right Jacobian of SO(3) at log vector w: d log(R)/dt = Jr^-1 w_body.
Eigen::Matrix3d inverseRightJacobianSO3(const Eigen::Vector3d& w);

}  // namespace glissade::constraints
