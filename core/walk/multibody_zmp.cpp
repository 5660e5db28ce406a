#include "core/walk/multibody_zmp.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/model/kinematics.h"
#include "core/model/lie.h"

namespace glissade::walk {

std::vector<Eigen::Vector2d> multibodyZmp(const model::RobotModel& m,
                                          const std::vector<Eigen::VectorXd>& qs, double dt,
                                          double g) {
  const size_t n = qs.size(), nl = m.links.size();
  std::vector<std::vector<Eigen::Vector3d>> c(n, std::vector<Eigen::Vector3d>(nl));
  std::vector<std::vector<Eigen::Matrix3d>> R(n, std::vector<Eigen::Matrix3d>(nl));
  model::RobotData d(m);
  for (size_t k = 0; k < n; ++k) {
    model::forwardKinematics(m, d, qs[k]);
    for (size_t i = 0; i < nl; ++i) {
      c[k][i] = d.oMl[i] * m.links[i].com;
      R[k][i] = d.oMl[i].linear();
    }
  }
  // Angular momentum of each link about its CoM, world frame, from central differences.
  auto clampIndex = [&](long k) { return static_cast<size_t>(std::clamp<long>(k, 0, n - 1)); };
  std::vector<std::vector<Eigen::Vector3d>> L(n, std::vector<Eigen::Vector3d>(nl));
  for (size_t k = 0; k < n; ++k) {
    const size_t a = clampIndex(static_cast<long>(k) - 1), b = clampIndex(static_cast<long>(k) + 1);
    const double span = std::max<double>(1, b - a) * dt;
    for (size_t i = 0; i < nl; ++i) {
      const Eigen::Vector3d w = model::logSO3(R[b][i] * R[a][i].transpose()) / span;
      L[k][i] = R[k][i] * m.links[i].inertia * R[k][i].transpose() * w;
    }
  }
  std::vector<Eigen::Vector2d> out(n, Eigen::Vector2d::Zero());
  for (size_t k = 0; k < n; ++k) {
    // Second differences need both neighbours: the ends take their neighbour's value.
    const size_t kk = n < 3 ? k : std::clamp<size_t>(k, 1, n - 2);
    const size_t a = n < 3 ? k : kk - 1, b = n < 3 ? k : kk + 1;
    double num_x = 0, num_y = 0, den = 0;
    for (size_t i = 0; i < nl; ++i) {
      const double mi = m.links[i].mass;
      if (mi <= 0) continue;
      const Eigen::Vector3d acc = (c[b][i] - 2 * c[kk][i] + c[a][i]) / (dt * dt);
      const Eigen::Vector3d Ldot = (L[b][i] - L[a][i]) / (std::max<double>(1, b - a) * dt);
      const Eigen::Vector3d& p = c[k][i];
      den += mi * (acc.z() + g);
      num_x += mi * (acc.z() + g) * p.x() - mi * acc.x() * p.z() - Ldot.y();
      num_y += mi * (acc.z() + g) * p.y() - mi * acc.y() * p.z() + Ldot.x();
    }
    out[k] << num_x / den, num_y / den;
  }
  return out;
}

std::vector<Eigen::Vector2d> supportPolygon(const WalkSample& s, const Eigen::Vector2d& sole) {
  std::vector<Eigen::Vector2d> pts;
  for (int side : {model::kLeft, model::kRight}) {
    if ((side == model::kLeft && s.support == Support::kRight) ||
        (side == model::kRight && s.support == Support::kLeft))
      continue;
    for (const Eigen::Vector2d& c : s.feet[side].corners(sole)) pts.push_back(c);
  }
  return model::convexHull2d(std::move(pts));
}

std::pair<double, size_t> minZmpMargin(const model::RobotModel& m, const WalkTrajectory& traj) {
  const Eigen::Vector2d sole = m.feet[model::kLeft].sole_size;
  std::pair<double, size_t> worst{std::numeric_limits<double>::infinity(), 0};
  for (size_t k = 0; k < traj.samples.size(); ++k) {
    const WalkSample& w = traj.samples[k];
    worst = std::min(worst, {polygonMargin(supportPolygon(w, sole), w.zmp), k});
  }
  return worst;
}

}  // namespace glissade::walk
