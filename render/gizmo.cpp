#include "render/gizmo.h"

#include <cmath>

namespace glissade::render {

namespace {

constexpr int kRingPoints = 48;

Eigen::Vector3d axisOf(GizmoHandle h) {
  return h == GizmoHandle::kX   ? Eigen::Vector3d::UnitX()
         : h == GizmoHandle::kY ? Eigen::Vector3d::UnitY()
                                : Eigen::Vector3d::UnitZ();
}

Eigen::Vector3d ringPoint(const Gizmo& g, int k) {
  const double a = 2 * M_PI * k / kRingPoints;
  return g.centre + g.size * Eigen::Vector3d(std::cos(a), std::sin(a), 0);
}

// Distance from p to the segment ab, in pixels.
double segmentDistance(const Eigen::Vector2d& p, const Eigen::Vector2d& a,
                       const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double s =
      ab.squaredNorm() > 0 ? std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0) : 0.0;
  return (p - (a + s * ab)).norm();
}

// Parameter along the line centre + s axis of its point closest to the ray.
double closestOnAxis(const Eigen::Vector3d& centre, const Eigen::Vector3d& axis, const Ray& r) {
  const Eigen::Vector3d w = centre - r.origin;
  const double b = axis.dot(r.direction), d = axis.dot(w), e = r.direction.dot(w);
  const double den = 1 - b * b;
  return den < 1e-9 ? 0.0 : (b * e - d) / den;
}

}  // namespace

Gizmo gizmoFor(const Eigen::AlignedBox3d& bounds) {
  return {bounds.center(), 0.5 * bounds.sizes().maxCoeff() + 0.25};
}

void addBoxOutline(DrawList& list, const Eigen::AlignedBox3d& box, const Eigen::Vector4f& color) {
  DrawLines l;
  l.color = color;
  l.on_top = true;
  for (int c = 0; c < 8; ++c)
    for (int axis = 0; axis < 3; ++axis) {
      if (c & (1 << axis)) continue;  // each edge once, from its lower corner
      const int d = c | (1 << axis);
      l.points.push_back(box.corner(static_cast<Eigen::AlignedBox3d::CornerType>(c)).cast<float>());
      l.points.push_back(box.corner(static_cast<Eigen::AlignedBox3d::CornerType>(d)).cast<float>());
    }
  list.lines.push_back(std::move(l));
}

void addGizmo(DrawList& list, const Gizmo& g, GizmoHandle active) {
  const Eigen::Vector4f colors[] = {{0.9f, 0.15f, 0.1f, 1},
                                    {0.1f, 0.75f, 0.15f, 1},
                                    {0.15f, 0.3f, 0.95f, 1},
                                    {0.95f, 0.75f, 0.1f, 1}};
  const GizmoHandle handles[] = {GizmoHandle::kX, GizmoHandle::kY, GizmoHandle::kZ,
                                 GizmoHandle::kYaw};
  for (int i = 0; i < 4; ++i) {
    DrawLines l;
    l.on_top = true;
    l.color = handles[i] == active ? Eigen::Vector4f(1, 1, 1, 1) : colors[i];
    if (handles[i] == GizmoHandle::kYaw) {
      for (int k = 0; k < kRingPoints; ++k) {
        l.points.push_back(ringPoint(g, k).cast<float>());
        l.points.push_back(ringPoint(g, k + 1).cast<float>());
      }
    } else {
      const Eigen::Vector3d a = axisOf(handles[i]), tip = g.centre + g.size * a;
      // A shaft and a small arrowhead in a plane containing the axis.
      const Eigen::Vector3d side =
          (a.z() != 0 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitZ());
      const Eigen::Vector3d back = tip - 0.15 * g.size * a;
      const Eigen::Vector3d head1 = back + 0.06 * g.size * side,
                            head2 = back - 0.06 * g.size * side;
      for (const Eigen::Vector3d* p : {&g.centre, &tip, &tip, &head1, &tip, &head2})
        l.points.push_back(p->cast<float>());
    }
    list.lines.push_back(std::move(l));
  }
}

GizmoHandle gizmoHandleAt(const Gizmo& g, const Camera& c, double px, double py, int width,
                          int height, double tolerance) {
  const Eigen::Vector2d p(px, py);
  auto screen = [&](const Eigen::Vector3d& w) -> Eigen::Vector2d {
    return c.project(w, width, height).head<2>();
  };
  GizmoHandle best = GizmoHandle::kNone;
  double best_d = tolerance;
  for (GizmoHandle h : {GizmoHandle::kX, GizmoHandle::kY, GizmoHandle::kZ}) {
    const double d = segmentDistance(p, screen(g.centre), screen(g.centre + g.size * axisOf(h)));
    if (d < best_d) best_d = d, best = h;
  }
  for (int k = 0; k < kRingPoints; ++k) {
    const double d = segmentDistance(p, screen(ringPoint(g, k)), screen(ringPoint(g, k + 1)));
    if (d < best_d) best_d = d, best = GizmoHandle::kYaw;
  }
  return best;
}

Eigen::Isometry3d dragGizmo(GizmoHandle handle, const Gizmo& g, const Eigen::Isometry3d& start,
                            const Camera& c, const Eigen::Vector2d& from, const Eigen::Vector2d& to,
                            int width, int height) {
  const Ray r0 = rayThrough(c, from.x(), from.y(), width, height);
  const Ray r1 = rayThrough(c, to.x(), to.y(), width, height);
  Eigen::Isometry3d pose = start;
  if (handle == GizmoHandle::kYaw) {
    Eigen::Vector3d p0, p1;
    if (!hitPlane(r0, g.centre.z(), p0) || !hitPlane(r1, g.centre.z(), p1)) return pose;
    const Eigen::Vector3d a = p0 - g.centre, b = p1 - g.centre;
    const double angle = std::atan2(a.x() * b.y() - a.y() * b.x(), a.x() * b.x() + a.y() * b.y());
    Eigen::Isometry3d turn = Eigen::Isometry3d::Identity();
    turn.translate(g.centre)
        .rotate(Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitZ()))
        .translate(-g.centre);
    return turn * start;
  }
  if (handle == GizmoHandle::kNone) return pose;
  const Eigen::Vector3d axis = axisOf(handle);
  pose.translation() +=
      (closestOnAxis(g.centre, axis, r1) - closestOnAxis(g.centre, axis, r0)) * axis;
  return pose;
}

}  // namespace glissade::render
