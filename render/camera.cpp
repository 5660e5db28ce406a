#include "render/camera.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace glissade::render {

Eigen::Matrix4d Camera::view() const {
  const Eigen::Vector3d f = (target - eye).normalized();
  const Eigen::Vector3d s = f.cross(up).normalized();
  const Eigen::Vector3d u = s.cross(f);
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.block<1, 3>(0, 0) = s.transpose();
  m.block<1, 3>(1, 0) = u.transpose();
  m.block<1, 3>(2, 0) = -f.transpose();
  m.block<3, 1>(0, 3) = -m.block<3, 3>(0, 0) * eye;
  return m;
}

Eigen::Matrix4d Camera::projection(double aspect) const {
  const double t = 1 / std::tan(0.5 * fov_y * M_PI / 180);
  Eigen::Matrix4d p = Eigen::Matrix4d::Zero();
  p(0, 0) = t / aspect;
  p(1, 1) = t;
  p(2, 2) = (far + near) / (near - far);
  p(2, 3) = 2 * far * near / (near - far);
  p(3, 2) = -1;
  return p;
}

Eigen::Vector3d Camera::project(const Eigen::Vector3d& p, int width, int height) const {
  const Eigen::Vector4d c =
      projection(static_cast<double>(width) / height) * view() * p.homogeneous();
  const Eigen::Vector3d ndc = c.head<3>() / c.w();
  return {0.5 * (ndc.x() + 1) * width, 0.5 * (1 - ndc.y()) * height,
          -(view() * p.homogeneous()).z()};
}

namespace {

// Frames the box's bounding sphere from direction dir (unit, from the target to the eye).
Camera frameFrom(const Eigen::AlignedBox3d& box, double aspect, const Eigen::Vector3d& dir,
                 const Eigen::Vector3d& up) {
  Camera c;
  c.up = up;
  c.target = box.center();
  const double radius = 0.5 * box.diagonal().norm();
  // Far enough that the bounding sphere fits the narrower field of view.
  const double half = 0.5 * c.fov_y * M_PI / 180;
  const double fit = std::min(std::tan(half), std::tan(half) * aspect);
  const double dist = radius / std::sin(std::atan(fit));
  c.eye = c.target + dist * dir;
  c.near = std::max(0.01, dist - 2 * radius);
  c.far = dist + 2 * radius;
  return c;
}

}  // namespace

Camera frameBox(const Eigen::AlignedBox3d& box, double aspect) {
  // From the side and well above, so that rooms and corridors show their insides.
  return frameFrom(box, aspect, Eigen::Vector3d(0.3, -0.55, 1.3).normalized(),
                   Eigen::Vector3d::UnitZ());
}

Camera namedView(const std::string& name, const Eigen::AlignedBox3d& box, double aspect) {
  if (name == "default") return frameBox(box, aspect);
  if (name == "front")
    return frameFrom(box, aspect, -Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitZ());
  if (name == "side")
    return frameFrom(box, aspect, Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitZ());
  if (name == "top")
    return frameFrom(box, aspect, Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitY());
  throw std::invalid_argument("camera '" + name + "': expected default, front, side or top");
}

}  // namespace glissade::render
