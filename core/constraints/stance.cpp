#include "core/constraints/stance.h"

#include <cmath>

#include "core/constraints/projector.h"
#include "core/model/kinematics.h"
#include "core/model/robot_loader.h"

namespace glissade::constraints {

namespace {

double tilt(const Eigen::Matrix3d& r) {
  return std::acos(std::clamp(r(2, 2), -1.0, 1.0));
}

}  // namespace

StanceReport projectStance(model::RobotModel& m) {
  StanceReport out;
  const Eigen::VectorXd q0 = m.half_sitting;
  model::RobotData d(m);
  model::forwardKinematics(m, d, q0);
  const int left = m.feet[model::kLeft].frame, right = m.feet[model::kRight].frame;
  const Eigen::Vector2d mid0 =
      0.5 * (d.oMf[left].translation() + d.oMf[right].translation()).head<2>();
  const Eigen::Vector3d com0 = model::centerOfMass(m, d);
  for (int s : {model::kLeft, model::kRight}) {
    out.sole_height[s] = d.oMf[m.feet[s].frame].translation().z();
    out.sole_tilt[s] = tilt(d.oMf[m.feet[s].frame].linear());
  }
  out.com_offset = (com0.head<2>() - mid0).norm();
  out.waist_tilt = tilt(d.oMl[0].linear());

  // Published joints as a soft posture below the stance: the legs absorb the correction.
  std::vector<int> joints;
  for (size_t l = 0; l < m.links.size(); ++l)
    if (m.links[l].idx_q >= 0 && m.links[l].joint_type != model::JointType::FreeFlyer)
      joints.push_back(static_cast<int>(l));
  // The left sole stays where it was, laid flat: what moves is measured from the floor it stands
  // on, not as a drift of the whole robot.
  const Eigen::Vector3d l0 = d.oMf[left].translation();
  const Eigen::Vector3d x = d.oMf[left].linear().col(0);
  const Eigen::Matrix3d flat(Eigen::AngleAxisd(std::atan2(x.y(), x.x()), Eigen::Vector3d::UnitZ()));
  std::vector<ConstraintPtr> stance{framePosition(left, {l0.x(), l0.y(), 0}, "left sole"),
                                    frameOrientation(left, flat, "left sole"), soleOnFloor(right),
                                    comOverMidpoint(left, right), frameVertical(0, "waist")};
  if (!m.locked_joints.empty()) stance.push_back(lockedJoints(m, m.locked_joints, q0));
  ProjectorOptions options;
  options.max_iterations = 60;
  options.soft_iterations = 30;
  auto copy = std::make_shared<const model::RobotModel>(m);
  Projector projector(copy, {{stance}, {{lockedJoints(m, joints, q0, "half-sitting")}, false}},
                      options);
  std::string worst;
  if (projector.residual(q0, &worst) <= options.tolerance) return out;
  Eigen::VectorXd q = q0;
  const ProjectionResult r = projector.project(q);
  if (!r.success) {
    out.failed = true;
    out.failure = r.worst + " residual " + std::to_string(r.residual);
    return out;
  }
  out.projected = true;
  model::RobotData d1(m);
  model::forwardKinematics(m, d1, q);
  for (int s : {model::kLeft, model::kRight})
    out.sole_moved = std::max(
        out.sole_moved,
        (d1.oMf[m.feet[s].frame].translation() - d.oMf[m.feet[s].frame].translation()).norm());
  out.com_moved = (model::centerOfMass(m, d1) - com0).norm();
  out.point_moved = model::largestPointMove(m, q0, q);
  for (int l : joints) {
    const int i = m.links[l].idx_q;
    if (std::abs(q[i] - q0[i]) > out.joint_change) {
      out.joint_change = std::abs(q[i] - q0[i]);
      out.joint = m.links[l].joint_name;
    }
  }
  m.half_sitting = q;
  return out;
}

model::RobotModelPtr loadRobotOnStance(const std::string& profile_path, StanceReport* report) {
  model::RobotModelPtr loaded = model::loadRobot(profile_path);
  auto m = std::make_shared<model::RobotModel>(*loaded);
  const StanceReport r = projectStance(*m);
  if (report) *report = r;
  return m;
}

}  // namespace glissade::constraints
