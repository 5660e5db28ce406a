#include "core/constraints/stability.h"

#include "core/model/kinematics.h"

namespace glissade::constraints {

std::vector<ConstraintPtr> staticStability(const model::RobotModel& m,
                                           const Eigen::VectorXd& reference, double duck) {
  model::RobotData d(m);
  model::forwardKinematics(m, d, reference);
  const Eigen::Vector3d com = model::centerOfMass(m, d);
  const int left = m.feet[model::kLeft].frame, right = m.feet[model::kRight].frame;
  std::vector<ConstraintPtr> out{
      soleOnFloor(left),
      relativePose(left, right, d.oMf[left].inverse() * d.oMf[right]),
      comOverMidpoint(left, right),
      comHeight(com.z() - duck, com.z()),
      frameVertical(0, "waist"),
  };
  if (!m.locked_joints.empty()) out.push_back(lockedJoints(m, m.locked_joints, reference));
  return out;
}

std::vector<ConstraintPtr> handTask(const model::RobotModel& m, int hand,
                                    const Eigen::Vector3d& position,
                                    const std::optional<Eigen::Matrix3d>& rotation) {
  const model::Hand& h = m.hands.at(hand);
  std::vector<ConstraintPtr> out{framePosition(h.frame, position, h.name + " hand")};
  if (rotation) out.push_back(frameOrientation(h.frame, *rotation, h.name + " hand"));
  return out;
}

}  // namespace glissade::constraints
