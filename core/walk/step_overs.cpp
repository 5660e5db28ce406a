#include "core/walk/step_overs.h"

#include <limits>

#include "core/collision/floor_outline.h"

namespace glissade::walk {

namespace {

model::Polygon soleOutline(const Footprint& f, const Eigen::Vector2d& sole) {
  const auto c = f.corners(sole);
  return {c.begin(), c.end()};
}

}  // namespace

int StepOvers::blocking(const Footprint& f, const Eigen::Vector2d& sole) const {
  if (outlines.empty()) return -1;
  const model::Polygon s = soleOutline(f, sole);
  for (size_t k = 0; k < outlines.size(); ++k)
    if (model::polygonDistance(s, outlines[k]) < legs.margin) return static_cast<int>(k);
  return -1;
}

double StepOvers::crossedTop(const Footprint& from, const Footprint& to,
                             const Eigen::Vector2d& sole) const {
  double top = -std::numeric_limits<double>::infinity();
  if (outlines.empty()) return top;
  model::Polygon swept = soleOutline(from, sole);
  for (const auto& c : to.corners(sole)) swept.push_back(c);
  swept = model::convexHull2d(std::move(swept));
  for (size_t k = 0; k < outlines.size(); ++k)
    if (model::polygonDistance(swept, outlines[k]) < 0.5 * legs.margin)  // the feet keep a margin
      top = std::max(top, tops[k]);
  return top;
}

StepOvers stepOvers(const collision::CollisionModel& cm) {
  StepOvers out;
  for (const auto& o : cm.obstacles()) {
    if (!o.steppable) continue;
    const collision::FloorOutline f = collision::floorOutline(o);
    out.outlines.push_back(f.hull);
    out.tops.push_back(f.top);
    out.names.push_back(o.name);
  }
  if (!out.empty()) out.legs = model::measureStepOver(cm.robot());
  return out;
}

}  // namespace glissade::walk
