#pragma once
#include <Eigen/Geometry>
#include <string>

namespace glissade::render {

/// A perspective camera looking from eye at target, z up.
struct Camera {
  Eigen::Vector3d eye = Eigen::Vector3d(4, -4, 3);
  Eigen::Vector3d target = Eigen::Vector3d::Zero();
  Eigen::Vector3d up = Eigen::Vector3d::UnitZ();
  double fov_y = 45;  ///< vertical field of view (degrees)
  double near = 0.05, far = 100;

  Eigen::Matrix4d view() const;                     ///< world to camera (OpenGL conventions)
  Eigen::Matrix4d projection(double aspect) const;  ///< camera to clip space
  /// Pixel (x right, y down from the top-left corner) where a world point appears, and its
  /// depth along the view direction.
  Eigen::Vector3d project(const Eigen::Vector3d& p, int width, int height) const;
};

/// A ray from the eye through a pixel (x right, y down), direction unit.
struct Ray {
  Eigen::Vector3d origin, direction;
};
Ray rayThrough(const Camera& c, double px, double py, int width, int height);
/// Where the ray meets the horizontal plane at height z, if it does in front of the eye.
bool hitPlane(const Ray& r, double z, Eigen::Vector3d& point);

/// Turns the eye about the target: yaw about world z, pitch up or down (kept short of the
/// poles, z up afterwards). Radians.
void orbit(Camera& c, double yaw, double pitch);
/// Moves eye and target across the view by a drag of (dx, dy) pixels in a view `height` tall,
/// so the point under the cursor at the target's depth stays under it.
void pan(Camera& c, double dx, double dy, int height);
/// Moves the eye toward the target (factor < 1) or away (> 1).
void zoom(Camera& c, double factor);
/// Zooms toward (factor < 1) or away from a point: eye and target move along their lines to
/// it, so the point stays on the same pixel (a wheel turned over it, as CAD tools zoom).
void zoomToward(Camera& c, double factor, const Eigen::Vector3d& point);

/// A camera from above and to the side that frames the box (the whole scene) at this aspect.
Camera frameBox(const Eigen::AlignedBox3d& box, double aspect);

/// Named views of the box: "default" (as frameBox), "front" (from -y), "side" (from +x),
/// "top" (from above, x to the right). Throws std::invalid_argument for another name.
Camera namedView(const std::string& name, const Eigen::AlignedBox3d& box, double aspect);

}  // namespace glissade::render
