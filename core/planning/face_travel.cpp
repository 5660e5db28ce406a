#include "core/planning/face_travel.h"

#include <cmath>

#include "core/model/configuration.h"

namespace glissade::planning {

namespace {

// Indices [first, second] of the configurations within r of base path from each one.
std::vector<std::pair<int, int>> windows(const std::vector<double>& arc, double r) {
  const int n = static_cast<int>(arc.size());
  std::vector<std::pair<int, int>> out(n);
  int lo = 0, hi = 0;
  for (int k = 0; k < n; ++k) {
    while (arc[k] - arc[lo] > r) ++lo;
    while (hi + 1 < n && arc[hi + 1] - arc[k] <= r) ++hi;
    out[k] = {lo, hi};
  }
  return out;
}

std::vector<double> averaged(const std::vector<double>& v,
                             const std::vector<std::pair<int, int>>& win) {
  std::vector<double> out(v.size());
  for (size_t k = 0; k < v.size(); ++k) {
    double sum = 0;
    for (int i = win[k].first; i <= win[k].second; ++i) sum += v[i];
    out[k] = sum / (win[k].second - win[k].first + 1);
  }
  return out;
}

}  // namespace

int faceTravel(Manifold& mf, std::vector<Eigen::VectorXd>& path, const FaceTravelOptions& o,
               const Termination& stop) {
  const int n = static_cast<int>(path.size());
  if (!o.enabled || n < 3) return 0;
  const std::vector<double> arc = model::baseArc(path, 0, n - 1);
  const auto way = windows(arc, o.window), near = windows(arc, o.smooth);
  // The turn each configuration wants: toward the base's displacement over the window (none
  // where the base barely moves: a turn on the spot has no way), fading to none at the ends.
  std::vector<double> want(n, 0.0);
  for (int k = 1; k + 1 < n; ++k) {
    const Eigen::Vector2d d = path[way[k].second].head<2>() - path[way[k].first].head<2>();
    if (d.norm() < 0.5 * o.window) continue;
    const double fade = std::min({1.0, arc[k] / o.window, (arc[n - 1] - arc[k]) / o.window});
    want[k] = fade * std::remainder(std::atan2(d.y(), d.x()) - model::baseYaw(path[k]), 2 * M_PI);
  }
  want = averaged(want, way);
  std::vector<double> floor(n, 0.0), free_share(n, 0.0);
  auto turned = [&](int k, double s) {
    const Eigen::VectorXd& q = path[k];
    return model::withBasePose(q, q[0], q[1], model::baseYaw(q) + s * want[k]);
  };
  // A turn about the vertical moves no joint and no link against another, so of validity only
  // the obstacles can change; floor[k] is above the margin valid() keeps (path[k] is valid).
  auto free = [&](const Eigen::VectorXd& q, int k) {
    return mf.obstacleDistance(q, floor[k]) >= floor[k];
  };
  for (int k = 1; k + 1 < n && !stop(); ++k) {
    if (std::abs(want[k]) < 1e-3) continue;
    floor[k] = mf.obstacleDistance(path[k], o.room);
    // Bisection: clearance need not fall monotonically with the share, so a share found free
    // here may have a smaller one that is not; the certification below catches those.
    double lo = 0, hi = 1;  // the configuration itself is free
    if (free(turned(k, hi), k)) lo = hi;
    for (int i = 0; i < 4 && lo < hi; ++i) {
      const double mid = 0.5 * (lo + hi);
      (free(turned(k, mid), k) ? lo : hi) = mid;
    }
    free_share[k] = lo;
  }
  // The least over the nearby configurations, averaged: never more than a free share of each
  // configuration's own neighbourhood, and smooth.
  std::vector<double> share;
  auto smoothen = [&] {
    std::vector<double> least(n);
    for (int k = 0; k < n; ++k) {
      least[k] = free_share[k];
      for (int i = near[k].first; i <= near[k].second; ++i)
        least[k] = std::min(least[k], free_share[i]);
    }
    share = averaged(least, near);
    share.front() = share.back() = 0;
    // And the turn changes by at most turn_rate per metre of base path (a two-pass distance
    // transform): a large turn ramps in over its way, not between two configurations.
    std::vector<double> cap(n);
    for (int k = 0; k < n; ++k) cap[k] = share[k] * std::abs(want[k]);
    for (int k = 1; k < n; ++k)
      cap[k] = std::min(cap[k], cap[k - 1] + o.turn_rate * (arc[k] - arc[k - 1]));
    for (int k = n - 2; k >= 0; --k)
      cap[k] = std::min(cap[k], cap[k + 1] + o.turn_rate * (arc[k + 1] - arc[k]));
    for (int k = 0; k < n; ++k)
      if (std::abs(want[k]) > 0) share[k] = std::min(share[k], cap[k] / std::abs(want[k]));
  };
  smoothen();
  auto moves = [&](int k) { return k > 0 && k + 1 < n && share[k] * std::abs(want[k]) >= 1e-3; };
  // The last round's configurations and verdicts: what a repair left as it was (most of the
  // path: shares change near failures only) is not checked again.
  std::vector<Eigen::VectorXd> last;
  std::vector<char> free_last, segment_last;
  for (int round = 0; round <= o.rounds && !stop(); ++round) {
    std::vector<Eigen::VectorXd> out(path);
    for (int k = 1; k + 1 < n; ++k)
      if (moves(k)) out[k] = turned(k, share[k]);
    auto same = [&](int k) { return !last.empty() && out[k] == last[k]; };
    std::vector<char> free_now(n, 1), segment_now(n, 1);
    std::vector<int> failed;
    for (int k = 1; k < n; ++k) {
      if (moves(k) && !(free_now[k] = same(k) ? free_last[k] : free(out[k], k)))
        failed.push_back(k);
      if ((moves(k) || moves(k - 1)) &&
          !(segment_now[k] =
                same(k - 1) && same(k) ? segment_last[k] : mf.certify({out[k - 1], out[k]})))
        failed.insert(failed.end(), {k - 1, k});
    }
    if (failed.empty()) {
      int count = 0;
      for (int k = 1; k + 1 < n; ++k) count += moves(k);
      path = std::move(out);
      return count;
    }
    last = std::move(out);
    free_last = std::move(free_now);
    segment_last = std::move(segment_now);
    const double keep = round + 1 < o.rounds ? 0.5 : 0.0;
    for (int f : failed)
      for (int i = near[f].first; i <= near[f].second; ++i) free_share[i] *= keep;
    smoothen();  // a halved stretch must not end in a step
  }
  return 0;
}

}  // namespace glissade::planning
