#include "core/planning/floor_way.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>

#include "core/collision/floor_outline.h"
#include "core/io/format.h"
#include "core/model/gait.h"
#include "core/model/kinematics.h"
#include "core/model/step_over.h"

namespace glissade::planning {

namespace {

constexpr double kCell = 0.02;  // m

// The top of the shins (model::lowerLeg) in half-sitting: what reaches lower blocks the legs.
double shinTop(const collision::CollisionModel& cm) {
  const model::RobotModel& m = cm.robot();
  const std::array<std::vector<bool>, 2> legs = {model::lowerLeg(m, model::kLeft),
                                                 model::lowerLeg(m, model::kRight)};
  model::RobotData d(m);
  model::forwardKinematics(m, d, m.half_sitting);
  double top = 0;
  for (const auto& g : cm.geometries())
    if (legs[0][g.link] || legs[1][g.link])
      top = std::max(top, (d.oMl[g.link] * g.placement * g.center).z() + g.radius);
  return top;
}

struct Grid {
  Eigen::Vector2d lo;
  int nx = 0, ny = 0;
  std::vector<int> owner;  // per cell: -1 free, else the blocking obstacle's index
  int index(const Eigen::Vector2d& p) const {
    const int i = static_cast<int>(std::floor((p.x() - lo.x()) / kCell));
    const int j = static_cast<int>(std::floor((p.y() - lo.y()) / kCell));
    return i < 0 || j < 0 || i >= nx || j >= ny ? -1 : j * nx + i;
  }
  Eigen::Vector2d centre(int i, int j) const {
    return lo + kCell * Eigen::Vector2d(i + 0.5, j + 0.5);
  }
};

// Marks the cells whose centre lies within `reach` of the hull (a point or segment hull
// included) as blocked by obstacle k; the caller takes half a cell's diagonal off the reach, so
// that every point of a blocked cell is that close.
void block(Grid& g, const model::Polygon& hull, double reach, int k) {
  if (hull.empty()) return;
  Eigen::Vector2d lo = hull.front(), hi = hull.front();
  for (const auto& p : hull) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  const int i0 = std::max(0, static_cast<int>(std::floor((lo.x() - reach - g.lo.x()) / kCell)));
  const int j0 = std::max(0, static_cast<int>(std::floor((lo.y() - reach - g.lo.y()) / kCell)));
  const int i1 = std::min(g.nx - 1, static_cast<int>((hi.x() + reach - g.lo.x()) / kCell));
  const int j1 = std::min(g.ny - 1, static_cast<int>((hi.y() + reach - g.lo.y()) / kCell));
  for (int j = j0; j <= j1; ++j)
    for (int i = i0; i <= i1; ++i) {
      if (g.owner[j * g.nx + i] >= 0) continue;
      const Eigen::Vector2d c = g.centre(i, j);
      const double d = hull.size() >= 3 ? -std::min(0.0, model::polygonMargin(hull, c))
                                        : model::polygonDistance(hull, {c});
      if (d < reach) g.owner[j * g.nx + i] = k;
    }
}

std::string whyBlocked(const collision::FloorOutline& f, const scene::Scene& sc) {
  const std::string robot = sc.robot->name;
  if (f.top > sc.step_over.height)
    return "its top at " + io::fmt(f.top, 3) + " m, higher than " + robot +
           " steps over: " + io::fmt(sc.step_over.height, 3) + " m";
  const double deep = model::minimumWidth(f.hull);
  if (deep > sc.step_over.depth(f.top))
    return io::fmt(deep, 3) + " m deep, deeper than " + robot +
           " crosses in one step: " + io::fmt(sc.step_over.depth(f.top), 3) + " m at its height";
  return "marked steppable: false";
}

}  // namespace

FloorWay floorWay(const scene::Scene& sc, const collision::CollisionModel& cm,
                  const Eigen::VectorXd& start, const std::vector<Eigen::VectorXd>& goals) {
  const model::RobotModel& m = cm.robot();
  // The soles reach this far past the base's bounds: their centres' distance from the base, and
  // half their length.
  model::RobotData d(m);
  model::forwardKinematics(m, d, m.half_sitting);
  double grow = 0;
  for (const auto& f : m.feet)
    grow = std::max(grow, (d.oMf[f.frame].translation() - d.oMl[0].translation()).head<2>().norm() +
                              0.5 * f.sole_size.x());
  Grid g;
  g.lo = sc.planner.bounds_lo - Eigen::Vector2d::Constant(grow);
  const Eigen::Vector2d hi = sc.planner.bounds_hi + Eigen::Vector2d::Constant(grow);
  g.nx = static_cast<int>(std::ceil((hi.x() - g.lo.x()) / kCell));
  g.ny = static_cast<int>(std::ceil((hi.y() - g.lo.y()) / kCell));
  g.owner.assign(static_cast<size_t>(g.nx) * g.ny, -1);
  // A cell is blocked when its whole square lies within half a sole's width of the outline.
  const double reach = 0.5 * m.feet[model::kLeft].sole_size.y() - kCell / std::sqrt(2.0);
  const double legs_top = shinTop(cm);
  // Each obstacle by its convex pieces, which contain it: a hull of the whole would close a
  // doorway in a wall. A piece larger than its part (exact = false) may be passed: it could be
  // free, and a check that cannot tell does not block.
  std::vector<collision::FloorOutline> outlines;
  for (size_t k = 0; k < cm.obstacles().size(); ++k) {
    const collision::Obstacle& o = cm.obstacles()[k];
    outlines.push_back(collision::floorOutline(o));
    if (o.steppable) continue;
    for (const collision::ConvexPiece& piece : cm.obstaclePieces()[k]) {
      if (!piece.exact) continue;
      double bottom = std::numeric_limits<double>::infinity(), top = -bottom;
      std::vector<Eigen::Vector2d> xy;
      for (const Eigen::Vector3d& v : piece.vertices) {
        xy.push_back(v.head<2>());
        bottom = std::min(bottom, v.z() - piece.sweep);
        top = std::max(top, v.z() + piece.sweep);
      }
      const model::Polygon hull = model::convexHull2d(std::move(xy));
      if (bottom >= legs_top || top <= 0) continue;
      block(g, hull, reach + piece.sweep, static_cast<int>(k));
    }
  }
  auto soles = [&](const Eigen::VectorXd& q) {
    model::forwardKinematics(m, d, q);
    return std::array<int, 2>{g.index(d.oMf[m.feet[0].frame].translation().head<2>()),
                              g.index(d.oMf[m.feet[1].frame].translation().head<2>())};
  };
  // Flood the start's floor from its soles' cells (a sole's own cell counts as free).
  std::vector<char> seen(g.owner.size(), 0);
  std::queue<int> open;
  for (int c : soles(start))
    if (c >= 0 && !seen[c]) seen[c] = 1, open.push(c);
  std::vector<int> bounding;  // blocking obstacles met at the flood's edge
  while (!open.empty()) {
    const int c = open.front();
    open.pop();
    const int i = c % g.nx, j = c / g.nx;
    for (const auto& [di, dj] : {std::pair{1, 0}, {-1, 0}, {0, 1}, {0, -1}}) {
      const int ni = i + di, nj = j + dj;
      if (ni < 0 || nj < 0 || ni >= g.nx || nj >= g.ny) continue;
      const int n = nj * g.nx + ni;
      if (seen[n]) continue;
      if (g.owner[n] >= 0) {
        bounding.push_back(g.owner[n]);
        continue;
      }
      seen[n] = 1;
      open.push(n);
    }
  }
  for (const auto& q : goals)
    for (int c : soles(q))
      if (c >= 0 && seen[c]) return {};
  if (goals.empty()) return {};
  // The lowest obstacle at the edge of the start's floor is the one a user expects to pass.
  int lowest = -1;
  for (int k : bounding)
    if (lowest < 0 || outlines[k].top < outlines[lowest].top) lowest = k;
  FloorWay w;
  w.open = false;
  w.message = "no way on the floor from the start to the goal";
  if (lowest >= 0)
    w.message += ": the feet can neither step over nor walk around '" +
                 cm.obstacles()[lowest].name + "' (" + whyBlocked(outlines[lowest], sc) + ")";
  return w;
}

}  // namespace glissade::planning
