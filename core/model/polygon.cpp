#include "core/model/polygon.h"

#include <algorithm>
#include <limits>

namespace glissade::model {

namespace {

double cross(const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return (a - o).x() * (b - o).y() - (a - o).y() * (b - o).x();
}

double segmentDistance(const Eigen::Vector2d& p, const Eigen::Vector2d& a,
                       const Eigen::Vector2d& b) {
  const Eigen::Vector2d e = b - a;
  const double t = e.squaredNorm() > 0 ? std::clamp((p - a).dot(e) / e.squaredNorm(), 0.0, 1.0) : 0;
  return (a + t * e - p).norm();
}

}  // namespace

Polygon convexHull2d(std::vector<Eigen::Vector2d> pts) {
  std::sort(pts.begin(), pts.end(), [](const auto& a, const auto& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  Polygon h(2 * pts.size());
  size_t k = 0;
  for (size_t i = 0; i < pts.size(); ++i) {
    while (k >= 2 && cross(h[k - 2], h[k - 1], pts[i]) <= 0) --k;
    h[k++] = pts[i];
  }
  for (size_t i = pts.size() - 1, t = k + 1; i-- > 0;) {
    while (k >= t && cross(h[k - 2], h[k - 1], pts[i]) <= 0) --k;
    h[k++] = pts[i];
  }
  h.resize(k > 0 ? k - 1 : 0);
  return h;
}

double polygonMargin(const Polygon& hull, const Eigen::Vector2d& p) {
  double inside = std::numeric_limits<double>::infinity();
  bool out = false;
  double outside = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < hull.size(); ++i) {
    const Eigen::Vector2d& a = hull[i];
    const Eigen::Vector2d& b = hull[(i + 1) % hull.size()];
    const Eigen::Vector2d e = b - a;
    const Eigen::Vector2d normal(e.y(), -e.x());  // outward for a counter-clockwise hull
    const double side = normal.normalized().dot(p - a);
    if (side > 0) out = true;
    inside = std::min(inside, -side);
    outside = std::min(outside, segmentDistance(p, a, b));
  }
  return out ? -outside : inside;
}

double polygonDistance(const Polygon& a, const Polygon& b) {
  if (a.empty() || b.empty()) return std::numeric_limits<double>::infinity();
  // Separated convex polygons: the closest pair is a vertex of one against an edge of the other.
  for (const auto& p : a)
    if (b.size() > 2 && polygonMargin(b, p) >= 0) return 0;
  for (const auto& p : b)
    if (a.size() > 2 && polygonMargin(a, p) >= 0) return 0;
  double best = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < a.size(); ++i)
    for (size_t j = 0; j < b.size(); ++j) {
      const Eigen::Vector2d &a0 = a[i], &a1 = a[(i + 1) % a.size()];
      const Eigen::Vector2d &b0 = b[j], &b1 = b[(j + 1) % b.size()];
      // Crossing edges overlap.
      if (cross(a0, a1, b0) * cross(a0, a1, b1) < 0 && cross(b0, b1, a0) * cross(b0, b1, a1) < 0)
        return 0;
      best = std::min({best, segmentDistance(a0, b0, b1), segmentDistance(b0, a0, a1)});
    }
  return best;
}

double minimumWidth(const Polygon& hull, Eigen::Vector2d* normal) {
  if (normal) *normal = Eigen::Vector2d::UnitX();
  if (hull.size() < 3) return 0;
  double best = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < hull.size(); ++i) {
    const Eigen::Vector2d& a = hull[i];
    const Eigen::Vector2d e = (hull[(i + 1) % hull.size()] - a).normalized();
    double far = 0;
    for (const auto& p : hull)
      far = std::max(far, std::abs(e.x() * (p - a).y() - e.y() * (p - a).x()));
    if (far < best) {
      best = far;
      if (normal) *normal = Eigen::Vector2d(-e.y(), e.x());
    }
  }
  return best;
}

}  // namespace glissade::model
