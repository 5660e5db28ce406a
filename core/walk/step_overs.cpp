#include "core/walk/step_overs.h"

#include <cmath>
#include <limits>

#include "core/collision/floor_outline.h"
#include "core/io/format.h"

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

StepOvers stepOvers(const collision::CollisionModel& cm, const model::StepOver* legs) {
  StepOvers out;
  for (const auto& o : cm.obstacles()) {
    if (!o.steppable) continue;
    const collision::FloorOutline f = collision::floorOutline(o);
    out.outlines.push_back(f.hull);
    out.tops.push_back(f.top);
    out.names.push_back(o.name);
  }
  if (!out.empty()) out.legs = legs ? *legs : model::measureStepOver(cm.robot());
  return out;
}

namespace {
constexpr double kCrossingSide = 0.05;  // m
constexpr double kCrossingTurn = 0.15;  // rad

}  // namespace

CrossingLanding crossingLanding(const model::RobotModel& m, const planning::SlidingPath& path,
                                FootstepLimits lim, const Footprint& stance, model::Side side,
                                double from, double to, const StepOvers& over) {
  const double width = 0.5 * (std::abs(lim.y_min) + std::abs(lim.y_max));  // the gait's spacing
  lim.y_min -= kCrossingSide;
  lim.y_max += kCrossingSide;
  lim.yaw_min = std::max(lim.yaw_min, -kCrossingTurn);
  lim.yaw_max = std::min(lim.yaw_max, kCrossingTurn);
  CrossingLanding out;
  auto step = [&](const Footprint& f) {
    const double c = std::cos(stance.yaw), sn = std::sin(stance.yaw);
    const double rx = c * (f.x - stance.x) + sn * (f.y - stance.y);
    const double ry = -sn * (f.x - stance.x) + c * (f.y - stance.y);
    return std::hypot(rx, std::abs(ry) - width);
  };
  auto blocking = [&](double s) { return over.blocking(footprintsAt(m, path, s)[side], lim.sole); };
  constexpr double kScan = 0.005;
  for (int k = 0;; ++k) {
    const double s = std::min(from + kScan * k, to);
    if (const int b = blocking(s); b >= 0) {
      if (out.obstacle < 0 || over.tops[b] > over.tops[out.obstacle]) out.obstacle = b;
    } else if (out.obstacle >= 0) {
      out.reach = over.legs.reachOver(over.tops[out.obstacle]);
      lim.x_max = std::max(lim.x_max, out.reach);
      // The first free parameter past it, to the bisection's precision, then on along the path
      // to the first landing the legs allow.
      double lo = std::max(from, s - kScan), hi = s;
      for (int j = 0; j < 30; ++j) {
        const double mid = 0.5 * (lo + hi);
        (blocking(mid) >= 0 ? lo : hi) = mid;
      }
      for (double at = hi;; at = std::min(to, at + kScan)) {
        const Footprint f = footprintsAt(m, path, at)[side];
        if (blocking(at) >= 0) return out;
        out.needed = step(f);
        if (out.needed > out.reach) return out;
        if (lim.allows(stance, f)) {
          out.s = at;
          return out;
        }
        if (at >= to) return out;
      }
    }
    if (s >= to) return out;
  }
}

std::string crossingFailure(double s, const CrossingLanding& l, const StepOvers& over) {
  if (l.obstacle < 0) return "no step crosses the obstacle ahead at s = " + io::fmt(s, 3);
  std::string why = "no step crosses '" + over.names[l.obstacle] + "' at s = " + io::fmt(s, 3) +
                    ": it is " + io::fmt(model::minimumWidth(over.outlines[l.obstacle]), 3) +
                    " m deep and " + io::fmt(over.tops[l.obstacle], 3) + " m high; ";
  if (l.needed > l.reach)
    return why + "the step over it along the path would be " + io::fmt(l.needed, 3) +
           " m, the legs reach " + io::fmt(l.reach, 3) + " m";
  return why + "the path turns or sidesteps there more than a crossing step can";
}

}  // namespace glissade::walk
