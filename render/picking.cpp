#include "render/picking.h"

#include <limits>

namespace glissade::render {

namespace {

// Slab test of a ray against a box; true when it enters the box before `far`.
bool hitsBox(const Eigen::Vector3d& o, const Eigen::Vector3d& d, const Eigen::AlignedBox3d& box,
             double far) {
  double t0 = 0, t1 = far;
  for (int i = 0; i < 3; ++i) {
    const double inv = 1 / d[i];
    double a = (box.min()[i] - o[i]) * inv, b = (box.max()[i] - o[i]) * inv;
    if (a > b) std::swap(a, b);
    t0 = std::max(t0, a);
    t1 = std::min(t1, b);
    if (t0 > t1) return false;
  }
  return true;
}

}  // namespace

std::optional<Hit> pickMesh(const DrawList& list, const Ray& ray) {
  std::optional<Hit> best;
  double best_t = std::numeric_limits<double>::infinity();
  for (size_t k = 0; k < list.meshes.size(); ++k) {
    const DrawMesh& dm = list.meshes[k];
    // A see-through object lets the click through to what is behind it.
    if (dm.pick == kPickNone || !dm.mesh || (dm.pick >= 0 && dm.color.w() < 1)) continue;
    // In the mesh's frame the ray parameter is the world one (the direction is mapped, not
    // normalised), so distances compare across meshes.
    const Eigen::Matrix4d inv = dm.model.cast<double>().inverse();
    const Eigen::Vector3d o = (inv * ray.origin.homogeneous()).head<3>();
    const Eigen::Vector3d d = inv.block<3, 3>(0, 0) * ray.direction;
    const model::Mesh& m = *dm.mesh;
    const Eigen::AlignedBox3d box(m.lower().cast<double>(), m.upper().cast<double>());
    if (!hitsBox(o, d, box, best_t)) continue;
    for (size_t f = 0; f < m.triangles.size(); ++f) {
      const Eigen::Vector3i& tri = m.triangles[f];
      const Eigen::Vector3d a = m.positions[tri[0]].cast<double>();
      const Eigen::Vector3d e1 = m.positions[tri[1]].cast<double>() - a;
      const Eigen::Vector3d e2 = m.positions[tri[2]].cast<double>() - a;
      const Eigen::Vector3d p = d.cross(e2);
      const double det = e1.dot(p);
      if (std::abs(det) < 1e-14) continue;
      const Eigen::Vector3d s = o - a;
      const double u = s.dot(p) / det;
      if (u < 0 || u > 1) continue;
      const Eigen::Vector3d qv = s.cross(e1);
      const double v = d.dot(qv) / det;
      if (v < 0 || u + v > 1) continue;
      const double t = e2.dot(qv) / det;
      if (t <= 0 || t >= best_t) continue;
      best_t = t;
      const Eigen::Matrix3d normal_map =
          dm.model.cast<double>().block<3, 3>(0, 0).inverse().transpose();
      Eigen::Vector3d n = (normal_map * e1.cross(e2)).normalized();
      if (n.dot(ray.direction) > 0) n = -n;
      best = Hit{k, dm.pick, t, ray.origin + t * ray.direction, n};
    }
  }
  return best;
}

Eigen::AlignedBox3d pickBounds(const DrawList& list, int pick) {
  Eigen::AlignedBox3d box;
  for (const DrawMesh& m : list.meshes) {
    if (m.pick != pick || !m.mesh) continue;
    const Eigen::Vector3f lo = m.mesh->lower(), hi = m.mesh->upper();
    for (int c = 0; c < 8; ++c) {
      const Eigen::Vector3f p((c & 1) ? hi.x() : lo.x(), (c & 2) ? hi.y() : lo.y(),
                              (c & 4) ? hi.z() : lo.z());
      box.extend((m.model * p.homogeneous()).head<3>().cast<double>());
    }
  }
  return box;
}

}  // namespace glissade::render
