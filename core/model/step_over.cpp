#include "core/model/step_over.h"

#include <algorithm>

#include "core/model/gait.h"
#include "core/model/kinematics.h"
#include "core/model/lie.h"
#include "core/model/robot_data.h"

namespace glissade::model {

namespace {

// Moving links from the root (excluded) to the foot's link.
std::vector<int> legJoints(const RobotModel& m, Side side) {
  std::vector<int> out;
  for (int l : m.supports[m.feet[side].link])
    if (m.links[l].joint_type != JointType::FreeFlyer && m.links[l].idx_v >= 0) out.push_back(l);
  return out;
}

// Damped least squares on the leg's joints toward the sole pose `target`, within the joint
// limits; true when the sole gets there within 1 mm and 0.01 rad.
bool reachSole(const RobotModel& m, RobotData& d, Eigen::VectorXd& q, Side side,
               const Eigen::Isometry3d& target) {
  const std::vector<int> joints = legJoints(m, side);
  const int frame = m.feet[side].frame;
  Matrix6Xd J;
  for (int it = 0; it < 100; ++it) {
    forwardKinematics(m, d, q);
    const Eigen::Isometry3d& at = d.oMf[frame];
    Eigen::Matrix<double, 6, 1> e;
    e << target.translation() - at.translation(), logSO3(target.linear() * at.linear().transpose());
    if (e.head<3>().norm() < 1e-3 && e.tail<3>().norm() < 1e-2) return true;
    frameJacobian(m, d, frame, ReferenceFrame::kWorldAligned, J);
    Eigen::MatrixXd Jl(6, joints.size());
    for (size_t j = 0; j < joints.size(); ++j) Jl.col(j) = J.col(m.links[joints[j]].idx_v);
    const Eigen::MatrixXd A = Jl * Jl.transpose() + 1e-4 * Eigen::MatrixXd::Identity(6, 6);
    const Eigen::VectorXd dq = Jl.transpose() * A.ldlt().solve(e);
    for (size_t j = 0; j < joints.size(); ++j) {
      const int i = m.links[joints[j]].idx_q;
      q[i] = std::clamp(q[i] + dq[j], m.lower[i], m.upper[i]);
    }
  }
  return false;
}

}  // namespace

double StepOver::reach(double h) const {
  if (lifts.empty() || h > lifts.back()) return 0;
  size_t i = 0;
  while (i + 1 < lifts.size() && lifts[i] < h) ++i;
  return reaches[i];  // the table rises in lift, each entry covering the lifts up to its own
}

double StepOver::depth(double top) const {
  return std::max(0.0, reachOver(top) - sole_length - 2 * margin);
}

namespace {

// The farthest (in kStep) a sole moves from `sole0` along `dir` while `ok` holds of it.
template <typename Ok>
double farthest(const Eigen::Isometry3d& sole0, const Eigen::Vector3d& dir, double limit, Ok&& ok) {
  constexpr double kStep = 0.005;
  double best = 0;
  for (double d = kStep; d <= limit; d += kStep) {
    Eigen::Isometry3d at = sole0;
    at.translation() += d * dir;
    if (!ok(at)) break;
    best = d;
  }
  return best;
}

}  // namespace

StepOver measureStepOver(const RobotModel& m) {
  // Of the reach at the joint limits, what a walk takes: its IK follows the feet there (3 %
  // short of a stretched knee) while it also holds the CoM.
  constexpr double kKept = 0.97;
  StepOver s;
  if (m.feet[kLeft].frame < 0 || m.feet[kRight].frame < 0) return s;
  RobotData d(m);
  forwardKinematics(m, d, m.half_sitting);
  const Eigen::Isometry3d left0 = d.oMf[m.feet[kLeft].frame];
  const Eigen::Isometry3d right0 = d.oMf[m.feet[kRight].frame];
  Eigen::VectorXd q = m.half_sitting;
  s.lift = farthest(left0, Eigen::Vector3d::UnitZ(), 2.0,
                    [&](const Eigen::Isometry3d& at) { return reachSole(m, d, q, kLeft, at); });
  s.height = 0.6 * s.lift;  // at most; the crossings' table below may lower it
  s.sole_length = m.feet[kLeft].sole_size.x();
  s.drop = 0.1 * legLength(m);
  s.lean = 0.5 * (0.5 * m.feet[kRight].sole_size.x() - m.gait.zmp_edge);
  // The right sole stands; the base is sunk and over its toe (leading) or heel (trailing).
  const Eigen::Vector3d forward = left0.linear().col(0);
  auto based = [&](double lean) {
    Eigen::VectorXd b = m.half_sitting;
    b.head<3>() += lean * forward;
    b[2] -= s.drop;
    return reachSole(m, d, b, kRight, right0) ? b : Eigen::VectorXd();
  };
  const Eigen::VectorXd toe = based(s.lean), heel = based(-s.lean);
  if (toe.size() == 0 || heel.size() == 0) return s;
  Eigen::VectorXd ql = toe;
  const double leading = farthest(left0, forward, 2.0, [&](const Eigen::Isometry3d& at) {
    return reachSole(m, d, ql, kLeft, at);
  });
  for (double h = 0.02; h <= s.height + s.clearance + 1e-9; h += 0.02) {
    Eigen::Isometry3d up = left0;
    up.translation().z() += h;
    Eigen::VectorXd qt = heel;
    const double trailing = farthest(up, -forward, 2.0, [&](const Eigen::Isometry3d& at) {
      return reachSole(m, d, qt, kLeft, at);
    });
    s.lifts.push_back(h);
    s.reaches.push_back(kKept * std::min(leading, trailing));
  }
  // The tallest top still crossed at some depth (a centimetre).
  const double most = s.height;
  s.height = 0;
  for (size_t i = 0; i < s.lifts.size(); ++i)
    if (s.depth(s.lifts[i] - s.clearance) >= 0.01)
      s.height = std::min(most, s.lifts[i] - s.clearance);
  return s;
}

std::vector<bool> lowerLeg(const RobotModel& m, Side side) {
  std::vector<bool> in(m.links.size(), false);
  if (m.feet[side].link < 0) return in;
  int joints = 0;
  for (int l = m.feet[side].link; l >= 0 && joints < 3; l = m.links[l].parent) {
    in[l] = true;
    if (m.links[l].idx_v >= 0 || m.links[l].mimic >= 0) ++joints;
  }
  // Fixed links hanging off those (a sole plate, a toe) belong to them.
  for (size_t l = 0; l < m.links.size(); ++l)
    if (m.links[l].parent >= 0 && in[m.links[l].parent] &&
        m.links[l].joint_type == JointType::Fixed)
      in[l] = true;
  return in;
}

}  // namespace glissade::model
