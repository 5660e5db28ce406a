#pragma once
#include "render/camera.h"
#include "render/draw_list.h"

namespace glissade::render {

/// The move-and-turn handle drawn at a selected object: arrows along world x, y, z and a ring
/// about z.
enum class GizmoHandle { kNone, kX, kY, kZ, kYaw };

struct Gizmo {
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  double size = 0.5;  ///< arrow length and ring radius (m)
};

/// The gizmo for an object with these bounds: at their centre, reaching past them.
Gizmo gizmoFor(const Eigen::AlignedBox3d& bounds);
void addGizmo(DrawList& list, const Gizmo& g, GizmoHandle active = GizmoHandle::kNone);
/// The twelve edges of a box, drawn over everything (the selection).
void addBoxOutline(DrawList& list, const Eigen::AlignedBox3d& box, const Eigen::Vector4f& color);
/// The handle within `tolerance` pixels of (px, py), the nearest one.
GizmoHandle gizmoHandleAt(const Gizmo& g, const Camera& c, double px, double py, int width,
                          int height, double tolerance = 8);
/// The object's pose after dragging `handle` from pixel `from` to pixel `to`: moved along the
/// axis by as much as the cursor's ray moved along it, or turned about z (through the centre)
/// by the angle the cursor swept on the centre's horizontal plane.
Eigen::Isometry3d dragGizmo(GizmoHandle handle, const Gizmo& g, const Eigen::Isometry3d& start,
                            const Camera& c, const Eigen::Vector2d& from, const Eigen::Vector2d& to,
                            int width, int height);

}  // namespace glissade::render
