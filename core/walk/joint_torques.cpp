#include "core/walk/joint_torques.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

#include "core/model/kinematics.h"
#include "core/model/lie.h"
#include "core/walk/multibody_zmp.h"

namespace glissade::walk {

namespace {

const Eigen::Vector3d kGravity(0, 0, -9.81);

// Rotation vector of R (world frame), as log(R).
Eigen::Vector3d rotationVector(const Eigen::Matrix3d& r) {
  const Eigen::AngleAxisd aa(r);
  return aa.angle() * aa.axis();
}

// Sole-centre wrenches (force, moment; world) of least norm weighted by share, whose sum about
// the origin is (force, moment).
std::array<Eigen::Matrix<double, 6, 1>, 2> splitWrench(const Eigen::Vector3d& force,
                                                       const Eigen::Vector3d& moment,
                                                       const std::array<Eigen::Vector3d, 2>& c,
                                                       const std::array<double, 2>& share) {
  Eigen::Matrix<double, 6, 12> A = Eigen::Matrix<double, 6, 12>::Zero();
  Eigen::Matrix<double, 12, 1> w;
  for (int f : {0, 1}) {
    A.block<3, 3>(0, 6 * f).setIdentity();
    A.block<3, 3>(3, 6 * f) = model::skew(c[f]);
    A.block<3, 3>(3, 6 * f + 3).setIdentity();
    w.segment<6>(6 * f).setConstant(share[f]);
  }
  Eigen::Matrix<double, 6, 1> b;
  b << force, moment;
  const Eigen::Matrix<double, 6, 12> AW = A * w.asDiagonal();
  const Eigen::Matrix<double, 12, 1> x =
      w.asDiagonal() * A.transpose() * (AW * A.transpose()).ldlt().solve(b);
  return {x.head<6>(), x.tail<6>()};
}

struct Poses {
  std::vector<std::vector<Eigen::Isometry3d>> link;  // per sample, per link
  std::vector<std::array<Eigen::Vector3d, 2>> sole;  // per sample, sole centres
};

Poses poses(const model::RobotModel& m, const WalkTrajectory& walk) {
  Poses p;
  model::RobotData d(m);
  for (const WalkSample& s : walk.samples) {
    model::forwardKinematics(m, d, s.q);
    p.link.push_back(d.oMl);
    p.sole.push_back({d.oMf[m.feet[0].frame].translation(), d.oMf[m.feet[1].frame].translation()});
  }
  return p;
}

}  // namespace

double leftSoleShare(Support support, const Eigen::Vector2d& zmp, const Eigen::Vector2d& l,
                     const Eigen::Vector2d& r) {
  if (support == Support::kLeft) return 1;
  if (support == Support::kRight) return 0;
  const Eigen::Vector2d d = l - r;
  const double a = d.squaredNorm() > 1e-12 ? (zmp - r).dot(d) / d.squaredNorm() : 0.5;
  return std::clamp(a, 0.01, 0.99);
}

std::vector<Eigen::VectorXd> walkTorques(const model::RobotModel& m, const WalkTrajectory& walk) {
  std::vector<Eigen::VectorXd> qs;
  for (const auto& s : walk.samples) qs.push_back(s.q);
  return walkTorques(m, walk, multibodyZmp(m, qs, walk.dt));
}

std::vector<Eigen::VectorXd> walkTorques(const model::RobotModel& m, const WalkTrajectory& walk,
                                         const std::vector<Eigen::Vector2d>& zmp) {
  const size_t n = walk.samples.size(), nl = m.links.size();
  std::vector<Eigen::VectorXd> out(n, Eigen::VectorXd::Zero(m.nv));
  if (n < 3) return out;
  const Poses p = poses(m, walk);
  const double dt = walk.dt;
  for (size_t k = 0; k < n; ++k) {
    // Central differences; an end sample takes its neighbour's motion.
    const size_t c = std::clamp<size_t>(k, 1, n - 2);
    std::vector<Eigen::Vector3d> force(nl), moment(nl);  // about the world origin
    for (size_t l = 0; l < nl; ++l) {
      const model::Link& link = m.links[l];
      const auto &a = p.link[c - 1][l], &b = p.link[c][l], &e = p.link[c + 1][l];
      const Eigen::Vector3d x0 = a * link.com, x1 = b * link.com, x2 = e * link.com;
      const Eigen::Vector3d acc = (x2 - 2 * x1 + x0) / (dt * dt);
      const Eigen::Vector3d w0 = rotationVector(b.linear() * a.linear().transpose()) / dt;
      const Eigen::Vector3d w1 = rotationVector(e.linear() * b.linear().transpose()) / dt;
      const Eigen::Vector3d omega = 0.5 * (w0 + w1), alpha = (w1 - w0) / dt;
      const Eigen::Vector3d com = p.link[k][l] * link.com;
      const Eigen::Matrix3d I = b.linear() * link.inertia * b.linear().transpose();
      force[l] = link.mass * (acc - kGravity);
      moment[l] = I * alpha + omega.cross(I * omega) + com.cross(force[l]);
    }
    Eigen::Vector3d total_f = Eigen::Vector3d::Zero(), total_n = Eigen::Vector3d::Zero();
    for (size_t l = 0; l < nl; ++l) total_f += force[l], total_n += moment[l];
    const WalkSample& s = walk.samples[k];
    const double left =
        leftSoleShare(s.support, zmp[k], p.sole[k][0].head<2>(), p.sole[k][1].head<2>());
    const auto floor = splitWrench(total_f, total_n, p.sole[k], {left, 1 - left});
    for (int f : {0, 1}) {
      const int l = m.feet[f].link;
      force[l] -= floor[f].head<3>();
      moment[l] -= floor[f].tail<3>() + p.sole[k][f].cross(floor[f].head<3>());
    }
    // Backward pass: each link's subtree wrench (links come parents first).
    for (size_t l = nl; l-- > 1;)
      if (const int parent = m.links[l].parent; parent >= 0) {
        force[parent] += force[l];
        moment[parent] += moment[l];
      }
    Eigen::VectorXd& tau = out[k];
    for (size_t l = 0; l < nl; ++l) {
      const model::Link& link = m.links[l];
      if (link.joint_type == model::JointType::FreeFlyer) {
        const Eigen::Vector3d o = p.link[k][l].translation();
        const Eigen::Matrix3d r = p.link[k][l].linear();
        tau.segment<3>(link.idx_v) = r.transpose() * force[l];
        tau.segment<3>(link.idx_v + 3) = r.transpose() * (moment[l] - o.cross(force[l]));
        continue;
      }
      const auto [iv, scale] = m.jointDriver(static_cast<int>(l));
      if (iv < 0) continue;
      const Eigen::Vector3d axis = p.link[k][l].linear() * link.axis;
      const Eigen::Vector3d o = p.link[k][l].translation();
      tau[iv] += scale * (link.joint_type == model::JointType::Prismatic
                              ? axis.dot(force[l])
                              : axis.dot(moment[l] - o.cross(force[l])));
    }
  }
  return out;
}

std::vector<TorquePeak> torquePeaks(const model::RobotModel& m, const WalkTrajectory& walk,
                                    const std::vector<Eigen::VectorXd>& torques) {
  std::vector<TorquePeak> out;
  for (size_t l = 0; l < m.links.size(); ++l) {
    const model::Link& link = m.links[l];
    if (link.idx_v < 0 || link.joint_type == model::JointType::FreeFlyer) continue;
    TorquePeak p;
    p.joint = link.joint_name;
    p.dof = link.idx_v;
    p.limit = m.effort_limit[link.idx_v];
    for (size_t k = 0; k < torques.size(); ++k)
      if (std::abs(torques[k][p.dof]) > p.peak) {
        p.peak = std::abs(torques[k][p.dof]);
        p.at = walk.samples[k].t;
      }
    out.push_back(p);
  }
  std::stable_sort(out.begin(), out.end(),
                   [](const TorquePeak& a, const TorquePeak& b) { return a.ratio() > b.ratio(); });
  return out;
}

}  // namespace glissade::walk
