#include "core/planning/passages.h"

#include <algorithm>
#include <cmath>

#include "core/model/configuration.h"
#include "core/planning/shortcut.h"

namespace glissade::planning {

namespace {

// The limb (index into groups) that moves `link`, or -1 (a leg, the waist).
int limbOf(const model::RobotModel& m, const std::vector<std::vector<int>>& groups, int link) {
  for (int l = link; l >= 0; l = m.links[l].parent)
    for (size_t g = 0; g < groups.size(); ++g)
      if (std::find(groups[g].begin(), groups[g].end(), m.links[l].idx_q) != groups[g].end())
        return static_cast<int>(g);
  return -1;
}

}  // namespace

std::vector<Passage> findPassages(Manifold& mf, const SamplingRegion& region,
                                  const Eigen::VectorXd& start, const Eigen::VectorXd& goal,
                                  const PassageOptions& o, std::mt19937_64& rng,
                                  const Termination& stop) {
  const model::RobotModel& m = mf.robot();
  const Eigen::Vector2d a = start.head<2>(), b = goal.head<2>();
  const double length = (b - a).norm();
  std::vector<Passage> out;
  if (length < 2 * o.sweep_step) return out;
  const Eigen::Vector2d dir = (b - a) / length, across(-dir.y(), dir.x());
  const double heading = std::atan2(dir.y(), dir.x());
  const double need =
      std::max(mf.options().margin, mf.options().obstacle_margin) + mf.options().margin;
  const int n = static_cast<int>(std::ceil(length / o.sweep_step));
  const double step = length / n;
  // q slid to distance s along the line, `lateral` across it, turned to `yaw`: a slide on the
  // floor keeps static stability, so no projection.
  auto slid = [&](const Eigen::VectorXd& q, double s, double lateral, double yaw) {
    const Eigen::Vector2d p = a + s * dir + lateral * across;
    return model::withBasePose(q, p.x(), p.y(), yaw);
  };
  // Blocked stretches [from, to] of sweep points.
  std::vector<std::pair<int, int>> blocked;
  for (int k = 1; k < n; ++k) {
    if (mf.obstacleDistance(slid(start, k * step, 0, heading), need) >= need) continue;
    if (!blocked.empty() && blocked.back().second == k - 1)
      blocked.back().second = k;
    else
      blocked.emplace_back(k, k);
  }
  // Valid with stage 1's room, or the pair that is not (none named: only a robot pair is).
  auto check = [&](const Eigen::VectorXd& q, collision::Contact& near) {
    if (!mf.valid(q)) {
      const auto c = mf.contacts(q);
      near = c.empty() ? collision::Contact{} : c.front();
      return false;
    }
    near = mf.nearestObstacle(q, need);
    if (near.distance < need) return false;
    near = {};
    std::string why;
    return mf.roomy(q, why);
  };
  // Whether posture q slides through sweep points [from, to]; else `near` is where it first fails.
  // Past the first point a rigid slide moves no link against another, so only the obstacles are
  // measured there (the robot's own pairs and the whole-robot distance stay as at the first), and
  // the contacts are looked up only where one is met.
  auto slides = [&](const Eigen::VectorXd& q, int from, int to, double lateral, double yaw,
                    collision::Contact& near) {
    if (!check(slid(q, from * step, lateral, yaw), near)) return false;
    for (int k = from + 1; k <= to; ++k) {
      const Eigen::VectorXd p = slid(q, k * step, lateral, yaw);
      near = mf.nearestObstacle(p, need);
      if (near.distance >= need) continue;
      if (!mf.valid(p)) {
        const auto c = mf.contacts(p);
        near = c.empty() ? collision::Contact{} : c.front();
      }
      return false;
    }
    near = {};
    return true;
  };
  const std::vector<std::vector<int>> groups = limbGroups(m);
  // Each limb's parent limb (the head's is the chest), or -1.
  std::vector<int> parent(groups.size(), -1), top(groups.size(), -1);
  for (size_t l = 0; l < m.links.size(); ++l)
    for (size_t g = 0; g < groups.size(); ++g)
      if (top[g] < 0 && m.links[l].idx_q == groups[g].front()) top[g] = static_cast<int>(l);
  for (size_t g = 0; g < groups.size(); ++g)
    if (top[g] >= 0 && m.links[top[g]].parent >= 0)
      parent[g] = limbOf(m, groups, m.links[top[g]].parent);
  std::uniform_real_distribution<double> u(0, 1);
  std::normal_distribution<double> normal(0, 1);
  // Half the draws over the joints' whole range, half around the reference (a limb drawn anywhere
  // mostly meets itself or a wall).
  auto redraw = [&](Eigen::VectorXd& q, const std::vector<int>& joints) {
    const bool wide = u(rng) < 0.5;
    for (int i : joints) {
      const double half = 0.5 * (m.upper[i] - m.lower[i]);
      q[i] = wide ? m.lower[i] + 2 * half * u(rng)
                  : std::clamp(region.reference[i] + region.joint_spread * half * (2 * u(rng) - 1),
                               m.lower[i], m.upper[i]);
    }
  };
  auto inRegion = [&](const Eigen::VectorXd& q) {
    const double yaw = model::baseYaw(q);
    return q[0] >= region.lo.x() && q[1] >= region.lo.y() && q[0] <= region.hi.x() &&
           q[1] <= region.hi.y() && yaw >= region.yaw_lo && yaw <= region.yaw_hi;
  };
  const double width = std::abs(across.x()) * (region.hi.x() - region.lo.x()) +
                       std::abs(across.y()) * (region.hi.y() - region.lo.y());
  // Each stretch with the free sweep point on either side: a posture sliding through it all
  // passes the obstacle there (one that only clears the stretch's own points may, say, hold the
  // head ahead of a bar), and the reference can be changed into it where it enters.
  for (auto [from, to] : blocked) {
    from = std::max(0, from - 1);
    to = std::min(n, to + 1);
    // Posture q's slide at (lateral, yaw) starts and ends in the region.
    auto endsIn = [&](const Eigen::VectorXd& q, double lateral, double yaw) {
      return inRegion(slid(q, from * step, lateral, yaw)) &&
             inRegion(slid(q, to * step, lateral, yaw));
    };
    for (int d = 0; d < o.draws && !stop(); ++d) {
      // Half the offsets near the line, the first of them, half anywhere across the region (a
      // bar from one wall): a passage as near the line as it can be, so legs are short.
      const double lateral =
          d % 2 == 0 ? o.lateral_sigma * normal(rng) : 0.5 * width * (2 * u(rng) - 1);
      const double yaw = heading + o.yaw_sigma * normal(rng);
      const Eigen::VectorXd base = slid(region.reference, from * step, lateral, yaw);
      if (!endsIn(base, lateral, yaw)) continue;
      // The reference posture, with only the limbs that come too close drawn again.
      Eigen::VectorXd q = base, projected;
      std::vector<int> drawn(groups.size(), 0);
      bool found = false;
      for (int r = 0; r <= o.limb_redraws && !found; ++r) {
        projected = q;
        collision::Contact near;
        if (!mf.project(projected)) break;
        if (slides(projected, from, to, lateral, yaw, near)) {
          found = true;
          break;
        }
        if (near.first.empty()) break;
        const int g = limbOf(m, groups, m.linkIndex(near.first));
        const int h = near.self ? limbOf(m, groups, m.linkIndex(near.second)) : -1;
        if (g < 0 && h < 0) break;  // the base's place, not a limb, is wrong
        int k = g >= 0 && (h < 0 || u(rng) < 0.5) ? g : h;
        // A limb drawn twice in vain: its parent too (a head under a bar needs the chest bent).
        if (drawn[k] >= 2 && parent[k] >= 0) {
          redraw(q, groups[k]);
          k = parent[k];
        }
        redraw(q, groups[k]);
        ++drawn[k];
      }
      if (!found) continue;
      // Each drawn limb back toward the reference as far as the slide still holds (bisection):
      // the walk holds a natural posture, and the search joins it more easily.
      for (size_t k = 0; k < groups.size(); ++k) {
        if (!drawn[k]) continue;
        const Eigen::VectorXd drawn_q = q;
        double lo = 0, hi = 1;  // shares of the drawn offset: lo fails, hi slides through
        for (int it = 0; it < o.pull_steps; ++it) {
          const double t = 0.5 * (lo + hi);
          Eigen::VectorXd trial = q;
          for (int i : groups[k]) trial[i] = base[i] + t * (drawn_q[i] - base[i]);
          collision::Contact near;
          if (mf.project(trial) && slides(trial, from, to, lateral, yaw, near)) {
            hi = t;
            projected = std::move(trial);
          } else {
            lo = t;
          }
        }
        for (int i : groups[k]) q[i] = base[i] + hi * (drawn_q[i] - base[i]);
      }
      // Then the base back toward the straight way, onto its line and then facing along it, as
      // far as the slide still holds (all the way, or by bisection): a passage off the line (a
      // bar across the way passes anywhere under it) lengthens the legs to and from it, and the
      // walk steps sideways and turns for them.
      double pulled = lateral, turned = yaw;
      auto pull = [&](double& value, double toward, auto&& at) {
        collision::Contact near;
        auto holds = [&](double v) {  // in the region too, as the drawn pose was
          const auto [l, y] = at(v);
          return endsIn(projected, l, y) && slides(projected, from, to, l, y, near);
        };
        if (holds(toward)) {
          value = toward;
          return;
        }
        double fails = toward;
        for (int it = 0; it < o.pull_steps; ++it) {
          const double v = 0.5 * (fails + value);
          (holds(v) ? value : fails) = v;
        }
      };
      pull(pulled, 0.0, [&](double v) { return std::pair(v, turned); });
      pull(turned, heading, [&](double v) { return std::pair(pulled, v); });
      // Then the base across the way and its yaw, a rigid move on the floor, toward room for
      // the walk's sway: the least distance with the robot also shifted `sway` to either side.
      auto room = [&](double lat, double yw) {
        double r = need + o.extra_room;
        for (const double shift : {0.0, -o.sway, o.sway})
          for (int k = from; k <= to && r > 0; ++k)
            r = std::min(r, mf.obstacleDistance(slid(projected, k * step, lat + shift, yw), r));
        return r;
      };
      const double want = need + o.extra_room;
      double best_lateral = pulled, best_yaw = turned, best = room(pulled, turned);
      for (int it = 0; it < o.room_steps && best < want; ++it) {
        const double l = best_lateral + o.room_lateral_step * normal(rng);
        const double y = best_yaw + o.room_yaw_step * normal(rng);
        if (!endsIn(projected, l, y)) continue;
        if (const double r = room(l, y); r > best) {
          best = r;
          best_lateral = l;
          best_yaw = y;
        }
      }
      out.push_back({slid(projected, from * step, best_lateral, best_yaw),
                     slid(projected, to * step, best_lateral, best_yaw)});
      break;
    }
  }
  return out;
}

}  // namespace glissade::planning
