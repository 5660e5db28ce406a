#include "core/planning/raise_clearance.h"

#include <algorithm>

#include "core/model/configuration.h"

namespace glissade::planning {

namespace {

// Below this gain of clearance per metre of shift, the nearest obstacle is above or below.
constexpr double kLeastSlope = 0.2;

Eigen::VectorXd shifted(const Eigen::VectorXd& q, const Eigen::Vector2d& d) {
  return model::withBasePose(q, q[0] + d.x(), q[1] + d.y(), model::baseYaw(q));
}

}  // namespace

int raiseClearance(Manifold& mf, std::vector<Eigen::VectorXd>& path, const RaiseClearanceOptions& o,
                   const Termination& stop) {
  const int n = static_cast<int>(path.size());
  if (!o.enabled || n < 3) return 0;
  // Only configurations nearer than room move, and their probes see at most room + probe.
  const double cap = o.room + 2 * o.probe;
  auto distance = [&](int k, const Eigen::Vector2d& d) {
    return mf.obstacleDistance(shifted(path[k], d), cap);
  };
  std::vector<Eigen::Vector2d> shift(n, Eigen::Vector2d::Zero());
  std::vector<double> before(n, o.room);  // min(room, clearance before), what a move must keep
  for (int k = 1; k + 1 < n && !stop(); ++k) {
    double d = distance(k, Eigen::Vector2d::Zero());  // at shift[k], as it grows
    before[k] = std::min(o.room, d);
    // Only across the way: a shift along it moves the robot past the obstacle no farther from it.
    const Eigen::Vector2d way = path[k + 1].head<2>() - path[k - 1].head<2>();
    if (way.norm() < 1e-3) continue;  // a turn on the spot has no way to be across
    const Eigen::Vector2d across(-way.y() / way.norm(), way.x() / way.norm());
    for (int it = 0; it < o.iterations && d < o.room; ++it) {
      const Eigen::Vector2d h = o.probe * across;
      const double slope = (distance(k, shift[k] + h) - distance(k, shift[k] - h)) / (2 * o.probe);
      if (std::abs(slope) < kLeastSlope) break;
      // A Newton step toward d = room, no longer than max_step.
      const Eigen::Vector2d step =
          std::clamp((o.room - d) / slope, -o.max_step, o.max_step) * across;
      const double next = distance(k, shift[k] + step);
      if (next <= d) break;
      shift[k] += step;
      d = next;
    }
  }
  std::vector<Eigen::VectorXd> out = path;
  std::vector<char> moved(n, 0);
  for (int k = 1; k + 1 < n && !stop(); ++k) {
    Eigen::Vector2d mean = Eigen::Vector2d::Zero();
    const int lo = std::max(0, k - o.smooth), hi = std::min(n - 1, k + o.smooth);
    for (int i = lo; i <= hi; ++i) mean += shift[i];
    mean /= hi - lo + 1;
    if (mean.norm() < 1e-6) continue;
    const Eigen::VectorXd p = shifted(path[k], mean);
    if (mf.obstacleDistance(p, before[k]) < before[k]) continue;
    out[k] = p;
    moved[k] = 1;
  }
  // Each failing round puts back at least one configuration, so this ends; a segment between
  // two put back is the path's own, certified. certified[k]: out[k - 1] to out[k] as it is now.
  std::vector<char> certified(n + 1, 0);
  for (bool failed = true; failed && !stop();) {
    failed = false;
    for (int k = 1; k < n; ++k) {
      if (!(moved[k] || moved[k - 1]) || certified[k]) continue;
      if (mf.certify({out[k - 1], out[k]})) {
        certified[k] = 1;
        continue;
      }
      failed = true;
      for (int i : {k - 1, k})
        if (moved[i]) out[i] = path[i], moved[i] = 0, certified[i] = certified[i + 1] = 0;
    }
  }
  if (stop()) return 0;
  path = std::move(out);
  return static_cast<int>(std::count(moved.begin(), moved.end(), 1));
}

}  // namespace glissade::planning
