#include "core/walk/com_heights.h"

#include <algorithm>
#include <cmath>

#include "core/model/kinematics.h"
#include "core/walk/swing_foot.h"

namespace glissade::walk {

namespace {

// The path's CoM height at each sample, or empty where the path holds z0 throughout.
std::vector<double> pathHeights(const model::RobotModel& m, const planning::SlidingPath& path,
                                const WalkTrajectory& traj, double z0) {
  model::RobotData d(m);
  std::vector<double> at(path.size());
  bool level = true;
  for (size_t i = 0; i < path.size(); ++i) {
    model::forwardKinematics(m, d, path.configurations[i]);
    at[i] = model::centerOfMass(m, d).z();
    level = level && std::abs(at[i] - z0) < 1e-4;
  }
  if (level) return {};
  std::vector<double> z(traj.samples.size());
  for (size_t k = 0; k < z.size(); ++k) {
    const double s = std::clamp(traj.samples[k].s, path.s.front(), path.s.back());
    const size_t i = std::upper_bound(path.s.begin(), path.s.end(), s) - path.s.begin();
    if (i >= path.size()) {
      z[k] = at.back();
      continue;
    }
    const double span = path.s[i] - path.s[i - 1];
    const double t = span > 0 ? (s - path.s[i - 1]) / span : 1.0;
    z[k] = at[i - 1] + t * (at[i] - at[i - 1]);
  }
  return z;
}

// Each value the least over +-2r samples (erosion), then the mean over +-r twice (a triangle
// kernel over +-2r): nowhere above the input, since each mean takes only values eroded over a
// window that holds the sample, and smooth (the input's corners rounded over 4r).
std::vector<double> smoothedBelow(const std::vector<double>& v, int r) {
  const int n = static_cast<int>(v.size());
  auto clip = [&](int i) { return std::clamp(i, 0, n - 1); };
  std::vector<double> low(n), mean(n), out(n);
  for (int k = 0; k < n; ++k) {
    low[k] = v[k];
    for (int i = clip(k - 2 * r); i <= clip(k + 2 * r); ++i) low[k] = std::min(low[k], v[i]);
  }
  auto average = [&](const std::vector<double>& in, std::vector<double>& res) {
    for (int k = 0; k < n; ++k) {
      double sum = 0;
      for (int i = k - r; i <= k + r; ++i) sum += in[clip(i)];
      res[k] = sum / (2 * r + 1);
    }
  };
  average(low, mean);
  average(mean, out);
  return out;
}

// The smoothing reaches 4r samples into the steps from each end, farther than the standing start
// and stop last, so there it would move the CoM of a robot standing still: over them the height
// blends from the start's (to the path's end) by a minimum-jerk share, C2 with the smoothed
// height at the first lift-off (the last landing) and at rest at the ends.
void pinEnds(std::vector<double>& z, const WalkTrajectory& traj, double first, double last) {
  if (traj.steps.empty() || z.empty()) return;
  const double t0 = traj.steps.front().t_lift, t1 = traj.steps.back().t_land;
  const double end = traj.samples.back().t;
  for (size_t k = 0; k < z.size(); ++k) {
    const double t = traj.samples[k].t;
    if (t < t0 && t0 > 0) z[k] = first + (z[k] - first) * minimumJerk(t / t0);
    if (t > t1 && end > t1) z[k] = last + (z[k] - last) * minimumJerk((end - t) / (end - t1));
  }
}

}  // namespace

std::vector<double> comHeights(const model::RobotModel& m, const planning::SlidingPath& path,
                               const WalkTrajectory& traj, double z0, double drop, double ramp,
                               double window) {
  std::vector<double> z = pathHeights(m, path, traj, z0);
  if (z.empty()) {
    z.assign(traj.samples.size(), z0);
  } else {
    const double last = z.back();
    z = smoothedBelow(z, std::max(1, static_cast<int>(std::lround(window / traj.dt))));
    pinEnds(z, traj, z0, last);
  }
  std::vector<std::pair<double, double>> sunk;  // [from, to] at the full drop
  for (const Step& st : traj.steps) {
    if (st.rise <= 0) continue;
    if (!sunk.empty() && st.t_lift - sunk.back().second < 2 * ramp)
      sunk.back().second = st.t_land;
    else
      sunk.emplace_back(st.t_lift, st.t_land);
  }
  std::vector<double> share(z.size(), 0.0);
  for (const auto& [from, to] : sunk)
    for (size_t k = 0; k < z.size(); ++k) {
      const double t = traj.samples[k].t;
      share[k] = std::max(share[k], t < from ? minimumJerk(1 - (from - t) / ramp)
                                    : t > to ? minimumJerk(1 - (t - to) / ramp)
                                             : 1.0);
    }
  for (size_t k = 0; k < z.size(); ++k)
    if (share[k] > 0) z[k] -= drop * share[k];
  return z;
}

}  // namespace glissade::walk
