#include "core/model/configuration.h"

#include <cmath>
#include <stdexcept>

#include "core/model/lie.h"

namespace glissade::model {

namespace {

void checkV(const RobotModel& model, const Eigen::VectorXd& v) {
  if (v.size() != model.nv)
    throw std::invalid_argument("expected nv=" + std::to_string(model.nv) + ", got " +
                                std::to_string(v.size()));
}

Eigen::Isometry3d basePose(const Eigen::VectorXd& q) {
  Eigen::Isometry3d m = Eigen::Isometry3d::Identity();
  m.translation() = q.head<3>();
  m.linear() = Eigen::Quaterniond(q[6], q[3], q[4], q[5]).normalized().toRotationMatrix();
  return m;
}

}  // namespace

Eigen::VectorXd integrate(const RobotModel& model, const Eigen::VectorXd& q,
                          const Eigen::VectorXd& v) {
  model.checkConfiguration(q);
  checkV(model, v);
  Eigen::VectorXd out(model.nq);
  int oq = 0, ov = 0;
  if (model.free_flyer) {
    const Eigen::Isometry3d m = basePose(q) * expSE3(v.head<3>(), v.segment<3>(3));
    out.head<3>() = m.translation();
    out.segment<4>(3) = Eigen::Quaterniond(m.linear()).normalized().coeffs();
    oq = 7;
    ov = 6;
  }
  out.tail(model.nq - oq) = q.tail(model.nq - oq) + v.tail(model.nv - ov);
  return out;
}

Eigen::VectorXd difference(const RobotModel& model, const Eigen::VectorXd& q0,
                           const Eigen::VectorXd& q1) {
  model.checkConfiguration(q0);
  model.checkConfiguration(q1);
  Eigen::VectorXd v(model.nv);
  int oq = 0, ov = 0;
  if (model.free_flyer) {
    Eigen::Vector3d lin, ang;
    logSE3(basePose(q0).inverse() * basePose(q1), lin, ang);
    v.head<3>() = lin;
    v.segment<3>(3) = ang;
    oq = 7;
    ov = 6;
  }
  v.tail(model.nv - ov) = q1.tail(model.nq - oq) - q0.tail(model.nq - oq);
  return v;
}

Eigen::VectorXd interpolate(const RobotModel& model, const Eigen::VectorXd& q0,
                            const Eigen::VectorXd& q1, double t) {
  return integrate(model, q0, t * difference(model, q0, q1));
}

double distance(const RobotModel& model, const Eigen::VectorXd& q0, const Eigen::VectorXd& q1) {
  return difference(model, q0, q1).norm();
}

Eigen::VectorXd randomConfiguration(const RobotModel& model, std::mt19937_64& rng,
                                    const Eigen::Vector3d& base_lo,
                                    const Eigen::Vector3d& base_hi) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Eigen::VectorXd q(model.nq);
  int oq = 0;
  if (model.free_flyer) {
    for (int i = 0; i < 3; ++i) q[i] = base_lo[i] + u(rng) * (base_hi[i] - base_lo[i]);
    // Shoemake's uniform random unit quaternion.
    const double a = u(rng), b = u(rng), c = u(rng);
    const double s1 = std::sqrt(1 - a), s2 = std::sqrt(a);
    q.segment<4>(3) << s1 * std::sin(2 * M_PI * b), s1 * std::cos(2 * M_PI * b),
        s2 * std::sin(2 * M_PI * c), s2 * std::cos(2 * M_PI * c);
    oq = 7;
  }
  for (int i = oq; i < model.nq; ++i) {
    const double lo = std::isfinite(model.lower[i]) ? model.lower[i] : -M_PI;
    const double hi = std::isfinite(model.upper[i]) ? model.upper[i] : M_PI;
    q[i] = lo + u(rng) * (hi - lo);
  }
  return q;
}

void clampToLimits(const RobotModel& model, Eigen::VectorXd& q) {
  model.checkConfiguration(q);
  int oq = 0;
  if (model.free_flyer) {
    q.segment<4>(3).normalize();
    oq = 7;
  }
  for (int i = oq; i < model.nq; ++i) q[i] = std::clamp(q[i], model.lower[i], model.upper[i]);
}

std::vector<double> baseArc(const std::vector<Eigen::VectorXd>& path, int first, int last) {
  std::vector<double> arc(last - first + 1, 0.0);
  for (int k = first + 1; k <= last; ++k)
    arc[k - first] = arc[k - first - 1] + (path[k].head<2>() - path[k - 1].head<2>()).norm();
  return arc;
}

int jointOutsideLimits(const RobotModel& model, const Eigen::VectorXd& q, double tol) {
  const int oq = model.free_flyer ? 7 : 0;
  for (int i = oq; i < model.nq; ++i)
    if (q[i] < model.lower[i] - tol || q[i] > model.upper[i] + tol) return i;
  return -1;
}

bool withinLimits(const RobotModel& model, const Eigen::VectorXd& q, double tol) {
  return jointOutsideLimits(model, q, tol) < 0;
}

void perturbJoints(const RobotModel& model, Eigen::VectorXd& q, const Eigen::VectorXd& spread,
                   std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(-1, 1);
  for (const Link& link : model.links) {
    if (link.idx_q < 0 || link.joint_type == JointType::FreeFlyer) continue;
    const int i = link.idx_q;
    const double range =
        std::isfinite(model.upper[i] - model.lower[i]) ? model.upper[i] - model.lower[i] : 2 * M_PI;
    q[i] += spread[i] * 0.5 * range * u(rng);
  }
  clampToLimits(model, q);
}

double baseYaw(const Eigen::VectorXd& q) {
  const Eigen::Matrix3d r = Eigen::Quaterniond(q[6], q[3], q[4], q[5]).toRotationMatrix();
  return std::atan2(r(1, 0), r(0, 0));
}

Eigen::VectorXd withBasePose(const Eigen::VectorXd& q, double x, double y, double yaw) {
  Eigen::VectorXd out = q;
  const Eigen::Quaterniond r(q[6], q[3], q[4], q[5]);
  const Eigen::Quaterniond turned(Eigen::AngleAxisd(yaw - baseYaw(q), Eigen::Vector3d::UnitZ()) *
                                  r);
  out[0] = x;
  out[1] = y;
  out.segment<4>(3) << turned.x(), turned.y(), turned.z(), turned.w();
  return out;
}

Eigen::VectorXd neutral(const RobotModel& model) {
  Eigen::VectorXd q = Eigen::VectorXd::Zero(model.nq);
  if (model.free_flyer) q[6] = 1;
  clampToLimits(model, q);
  return q;
}

}  // namespace glissade::model
