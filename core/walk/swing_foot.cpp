#include "core/walk/swing_foot.h"

#include <algorithm>
#include <cmath>

namespace glissade::walk {

double minimumJerk(double t) {
  t = std::clamp(t, 0.0, 1.0);
  return t * t * t * (10 - 15 * t + 6 * t * t);
}

Eigen::Isometry3d swingPose(const Footprint& from, const Footprint& to, double height, double tau) {
  const double t = std::clamp(tau, 0.0, 1.0);
  const double a = minimumJerk(t);
  const double dyaw = std::remainder(to.yaw - from.yaw, 2 * M_PI);
  Eigen::Isometry3d m = Eigen::Isometry3d::Identity();
  m.linear() = Eigen::AngleAxisd(from.yaw + a * dyaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const double u = t * (1 - t);
  m.translation() << from.x + a * (to.x - from.x), from.y + a * (to.y - from.y),
      64 * height * u * u * u;
  return m;
}

Eigen::Isometry3d crossingPose(const Footprint& from, const Footprint& to, double height,
                               double rise, double tau) {
  const double t = std::clamp(tau, 0.0, 1.0);
  const double a = minimumJerk((t - rise) / (1 - 2 * rise));
  const double z = height * minimumJerk(std::min(t, 1 - t) / rise);
  const double dyaw = std::remainder(to.yaw - from.yaw, 2 * M_PI);
  Eigen::Isometry3d m = Eigen::Isometry3d::Identity();
  m.linear() = Eigen::AngleAxisd(from.yaw + a * dyaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  m.translation() << from.x + a * (to.x - from.x), from.y + a * (to.y - from.y), z;
  return m;
}

Eigen::Isometry3d swingPose(const Step& step, double tau) {
  return step.rise > 0 ? crossingPose(step.from, step.to, step.height, step.rise, tau)
                       : swingPose(step.from, step.to, step.height, tau);
}

}  // namespace glissade::walk
