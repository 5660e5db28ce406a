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

Ray rayThrough(const Camera& c, double px, double py, int width, int height) {
  const double t = std::tan(0.5 * c.fov_y * M_PI / 180);
  const double aspect = static_cast<double>(width) / height;
  const Eigen::Vector3d d_cam((2 * px / width - 1) * t * aspect, (1 - 2 * py / height) * t, -1);
  const Eigen::Matrix3d world_from_cam = c.view().block<3, 3>(0, 0).transpose();
  return {c.eye, (world_from_cam * d_cam).normalized()};
}

bool hitPlane(const Ray& r, double z, Eigen::Vector3d& point) {
  if (std::abs(r.direction.z()) < 1e-9) return false;
  const double s = (z - r.origin.z()) / r.direction.z();
  if (s <= 0) return false;
  point = r.origin + s * r.direction;
  return true;
}

void orbit(Camera& c, double yaw, double pitch) {
  const Eigen::Vector3d d = c.eye - c.target;
  const double dist = d.norm();
  const double limit = 0.5 * M_PI - 0.01;
  const double elevation =
      std::clamp(std::asin(std::clamp(d.z() / dist, -1.0, 1.0)) + pitch, -limit, limit);
  const double azimuth = std::atan2(d.y(), d.x()) + yaw;
  c.eye = c.target + dist * Eigen::Vector3d(std::cos(elevation) * std::cos(azimuth),
                                            std::cos(elevation) * std::sin(azimuth),
                                            std::sin(elevation));
  c.up = Eigen::Vector3d::UnitZ();
}

void pan(Camera& c, double dx, double dy, int height) {
  const double dist = (c.eye - c.target).norm();
  const double per_pixel = 2 * dist * std::tan(0.5 * c.fov_y * M_PI / 180) / height;
  const Eigen::Matrix3d world_from_cam = c.view().block<3, 3>(0, 0).transpose();
  const Eigen::Vector3d shift = world_from_cam * Eigen::Vector3d(-dx, dy, 0) * per_pixel;
  c.eye += shift;
  c.target += shift;
}

void zoom(Camera& c, double factor) {
  const Eigen::Vector3d d = c.eye - c.target;
  const double dist = std::clamp(d.norm() * factor, 0.2, 200.0);
  c.eye = c.target + dist * d.normalized();
  c.near = std::max(0.01, 0.02 * dist);
  c.far = std::max(c.far, 4 * dist);
}

void zoomToward(Camera& c, double factor, const Eigen::Vector3d& point) {
  const double dist = (c.eye - c.target).norm();
  // The same clamp as zoom: never nearer than 0.2 m nor farther than 200 m from the target.
  factor = std::clamp(dist * factor, 0.2, 200.0) / dist;
  c.eye = point + factor * (c.eye - point);
  c.target = point + factor * (c.target - point);
  c.near = std::max(0.01, 0.02 * dist * factor);
  c.far = std::max(c.far, 4 * dist * factor);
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
