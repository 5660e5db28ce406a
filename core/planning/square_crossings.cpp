#include "core/planning/square_crossings.h"

#include <cmath>
#include <limits>

#include "core/collision/floor_outline.h"
#include "core/model/configuration.h"
#include "core/model/polygon.h"

namespace glissade::planning {

namespace {

// One crossing of the outline by path[a..b] made square; false when it cannot be.
bool squareOne(Manifold& mf, std::vector<Eigen::VectorXd>& path, const model::Polygon& hull,
               double approach) {
  Eigen::Vector2d n, c = Eigen::Vector2d::Zero();
  model::minimumWidth(hull, &n);
  for (const auto& p : hull) c += p / static_cast<double>(hull.size());
  double half = 0;
  for (const auto& p : hull) half = std::max(half, std::abs(n.dot(p - c)));
  const double reach = half + approach;
  auto along = [&](const Eigen::VectorXd& q) { return n.dot(q.head<2>() - c); };
  const int size = static_cast<int>(path.size());
  // The first step of the base across the outline's midline, then the last configuration
  // `reach` before it and the first as far after.
  int k = 0;
  while (k + 1 < size && (along(path[k]) < 0) == (along(path[k + 1]) < 0)) ++k;
  if (k + 1 >= size) return false;
  const double side = along(path[k]) < 0 ? 1.0 : -1.0;  // the way it crosses, along n
  int a = k, b = k + 1;
  while (a > 0 && side * along(path[a]) > -reach) --a;
  while (b + 1 < size && side * along(path[b]) < reach) ++b;
  if (side * along(path[a]) > -reach || side * along(path[b]) < reach) return false;
  const Eigen::Vector2d t(-n.y(), n.x());
  const double yaw = std::atan2(side * n.y(), side * n.x());
  double offset = 0;
  // The path's posture crossing at offset `o` along the obstacle, `s` reaches past its middle.
  auto at = [&](const Eigen::VectorXd& q, double s, double o) {
    const Eigen::Vector2d p = c + o * t + s * side * reach * n;
    Eigen::VectorXd out = model::withBasePose(q, p.x(), p.y(), yaw);
    return mf.project(out, mf.comHeight(q)) ? out : Eigen::VectorXd();
  };
  // Where along the obstacle: the roomiest of the path's own offsets (where it crossed, and
  // between its ends) and a few around them, measured in the middle of the crossing swayed by
  // kSway either way: a crossing's long single supports sway the body over each foot in turn,
  // and a doorway leaves it little room.
  {
    constexpr double kSway = 0.05;  // m
    const double crossed = t.dot(path[k].head<2>() - c),
                 mean = 0.5 * (t.dot(path[a].head<2>() - c) + t.dot(path[b].head<2>() - c));
    double roomiest = -std::numeric_limits<double>::infinity();
    for (const double base : {crossed, mean})
      for (const double d : {0.0, -0.03, 0.03, -0.06, 0.06}) {
        double room = std::numeric_limits<double>::infinity();
        for (const double sway : {-kSway, kSway}) {
          const Eigen::VectorXd mid = at(path[k], 0, base + d + sway);
          room = std::min(room, mid.size() == 0 ? -1.0 : mf.obstacleDistance(mid, 0.5));
        }
        if (room > roomiest) roomiest = room, offset = base + d;
      }
  }
  auto placed = [&](const Eigen::VectorXd& q, double s) { return at(q, s, offset); };
  const Eigen::VectorXd before = placed(path[a], -1), after = placed(path[b], 1);
  if (before.size() == 0 || after.size() == 0 || !mf.valid(before) || !mf.valid(after))
    return false;
  std::vector<Eigen::VectorXd> in, across, out;
  if (!mf.join(path[a], before, in) || !mf.join(before, after, across) ||
      !mf.join(after, path[b], out))
    return false;
  std::vector<Eigen::VectorXd> squared(path.begin(), path.begin() + a);
  squared.insert(squared.end(), in.begin(), in.end());
  squared.insert(squared.end(), across.begin() + 1, across.end());
  squared.insert(squared.end(), out.begin() + 1, out.end());
  squared.insert(squared.end(), path.begin() + b + 1, path.end());
  path = std::move(squared);
  return true;
}

}  // namespace

int squareCrossings(Manifold& mf, std::vector<Eigen::VectorXd>& path, double approach,
                    const Termination& stop) {
  int count = 0;
  for (const collision::Obstacle& o : mf.collisionModel().obstacles()) {
    if (!o.steppable || stop()) continue;
    const collision::FloorOutline f = collision::floorOutline(o);
    if (f.hull.size() >= 3 && squareOne(mf, path, f.hull, approach)) ++count;
  }
  return count;
}

}  // namespace glissade::planning
