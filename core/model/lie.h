#pragma once
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace glissade::model {

/// R = Rz(yaw) Ry(pitch) Rx(roll) from (roll, pitch, yaw): the URDF and scene-file convention.
inline Eigen::Matrix3d fromRpy(const Eigen::Vector3d& rpy) {
  return (Eigen::AngleAxisd(rpy[2], Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(rpy[1], Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(rpy[0], Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

/// (roll, pitch, yaw) of R, pitch within [-pi/2, pi/2]: fromRpy's inverse.
inline Eigen::Vector3d toRpy(const Eigen::Matrix3d& R) {
  return {std::atan2(R(2, 1), R(2, 2)), std::asin(std::clamp(-R(2, 0), -1.0, 1.0)),
          std::atan2(R(1, 0), R(0, 0))};
}

/// Skew-symmetric matrix [w]x such that [w]x v = w x v.
inline Eigen::Matrix3d skew(const Eigen::Vector3d& w) {
  Eigen::Matrix3d s;
  s << 0, -w.z(), w.y(), w.z(), 0, -w.x(), -w.y(), w.x(), 0;
  return s;
}

/// SO(3) exponential (Rodrigues).
inline Eigen::Matrix3d expSO3(const Eigen::Vector3d& w) {
  const double t = w.norm();
  if (t < 1e-12) return Eigen::Matrix3d::Identity() + skew(w);
  return Eigen::AngleAxisd(t, w / t).toRotationMatrix();
}

/// SO(3) logarithm, angle in [0, pi].
inline Eigen::Vector3d logSO3(const Eigen::Matrix3d& r) {
  const Eigen::AngleAxisd aa(r);
  return aa.angle() * aa.axis();
}

/// SE(3) exponential of a body twist (v, w): the pose reached after unit time (Murray et al. 2.36).
inline Eigen::Isometry3d expSE3(const Eigen::Vector3d& v, const Eigen::Vector3d& w) {
  const double t = w.norm();
  const Eigen::Matrix3d s = skew(w);
  Eigen::Matrix3d V;
  if (t < 1e-6) {
    V = Eigen::Matrix3d::Identity() + 0.5 * s + s * s / 6.0;
  } else {
    V = Eigen::Matrix3d::Identity() + (1 - std::cos(t)) / (t * t) * s +
        (t - std::sin(t)) / (t * t * t) * s * s;
  }
  Eigen::Isometry3d m = Eigen::Isometry3d::Identity();
  m.linear() = expSO3(w);
  m.translation() = V * v;
  return m;
}

/// SE(3) logarithm: the body twist (v, w) with expSE3(v, w) = m.
inline void logSE3(const Eigen::Isometry3d& m, Eigen::Vector3d& v, Eigen::Vector3d& w) {
  w = logSO3(m.linear());
  const double t = w.norm();
  const Eigen::Matrix3d s = skew(w);
  Eigen::Matrix3d Vinv;
  if (t < 1e-6) {
    Vinv = Eigen::Matrix3d::Identity() - 0.5 * s + s * s / 12.0;
  } else {
    const double k = (1 - t * std::sin(t) / (2 * (1 - std::cos(t)))) / (t * t);
    Vinv = Eigen::Matrix3d::Identity() - 0.5 * s + k * s * s;
  }
  v = Vinv * m.translation();
}

}  // namespace glissade::model
