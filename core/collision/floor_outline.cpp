#include "core/collision/floor_outline.h"

#include <algorithm>
#include <limits>

namespace glissade::collision {

FloorOutline floorOutline(const Obstacle& o) {
  FloorOutline out;
  out.bottom = std::numeric_limits<double>::infinity();
  out.top = -out.bottom;
  std::vector<Eigen::Vector2d> xy;
  model::Geometry g = o.geometry;
  g.origin = Eigen::Isometry3d::Identity();  // an obstacle's pose places it
  for (const Eigen::Vector3d& p : g.points()) {
    const Eigen::Vector3d w = o.pose * p;
    xy.push_back(w.head<2>());
    out.bottom = std::min(out.bottom, w.z());
    out.top = std::max(out.top, w.z());
  }
  out.hull = model::convexHull2d(std::move(xy));
  return out;
}

bool steppableBySize(const FloorOutline& o, const model::StepOver& step_over) {
  return o.hull.size() >= 3 && o.top > 0 && o.top <= step_over.height &&
         model::minimumWidth(o.hull) <= step_over.depth(o.top);
}

}  // namespace glissade::collision
