#include "core/planning/passages.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "core/model/configuration.h"
#include "core/model/kinematics.h"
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

// The straight way from start to goal and the draws of postures that slide along it.
class Sweep {
 public:
  Sweep(Manifold& mf, const SamplingRegion& region, const Eigen::VectorXd& start,
        const Eigen::VectorXd& goal, const PassageOptions& o, std::mt19937_64& rng)
      : mf_(mf), m_(mf.robot()), region_(region), o_(o), rng_(rng), a_(start.head<2>()) {
    const Eigen::Vector2d b = goal.head<2>();
    length_ = (b - a_).norm();
    if (length_ < 2 * o.sweep_step) return;
    dir_ = (b - a_) / length_;
    across_ = {-dir_.y(), dir_.x()};
    heading_ = std::atan2(dir_.y(), dir_.x());
    need_ = std::max(mf.options().margin, mf.options().obstacle_margin) + mf.options().margin;
    n_ = static_cast<int>(std::ceil(length_ / o.sweep_step));
    step_ = length_ / n_;
    width_ = std::abs(across_.x()) * (region.hi.x() - region.lo.x()) +
             std::abs(across_.y()) * (region.hi.y() - region.lo.y());
    groups_ = limbGroups(m_);
    reach_ = reach(start);
    // Each limb's parent limb (the head's is the chest), or -1.
    parent_.assign(groups_.size(), -1);
    std::vector<int> top(groups_.size(), -1);
    for (size_t l = 0; l < m_.links.size(); ++l)
      for (size_t g = 0; g < groups_.size(); ++g)
        if (top[g] < 0 && m_.links[l].idx_q == groups_[g].front()) top[g] = static_cast<int>(l);
    for (size_t g = 0; g < groups_.size(); ++g)
      if (top[g] >= 0 && m_.links[top[g]].parent >= 0)
        parent_[g] = limbOf(m_, groups_, m_.links[top[g]].parent);
  }

  bool tooShort() const { return n_ == 0; }

  // Blocked stretches [from, to] of sweep points, each widened by the free point on either side:
  // a posture sliding through it all passes the obstacle there (one that only clears the
  // stretch's own points may, say, hold the head ahead of a bar), and the reference can be
  // changed into it where it enters.
  std::vector<std::pair<int, int>> blockedStretches(const Eigen::VectorXd& start) const {
    std::vector<std::pair<int, int>> blocked;
    for (int k = 1; k < n_; ++k) {
      if (mf_.obstacleDistance(slid(start, k * step_, 0, heading_), need_) >= need_) continue;
      if (!blocked.empty() && blocked.back().second == k - 1)
        blocked.back().second = k;
      else
        blocked.emplace_back(k, k);
    }
    for (auto& [from, to] : blocked) {
      from = std::max(0, from - 1);
      to = std::min(n_, to + 1);
    }
    return blocked;
  }

  // A posture that slides through stretch [from, to], from up to o.draws draws; false if none.
  bool passage(int from, int to, const Termination& stop, Passage& out) {
    from_ = from;
    to_ = to;
    for (int d = 0; d < o_.draws && !stop(); ++d) {
      // Half the offsets near the line, the first of them, half anywhere across the region (a
      // bar from one wall): a passage as near the line as it can be, so legs are short.
      const double lateral =
          d % 2 == 0 ? o_.lateral_sigma * normal_(rng_) : 0.5 * width_ * (2 * u_(rng_) - 1);
      const double yaw = heading_ + o_.yaw_sigma * normal_(rng_);
      const Eigen::VectorXd base = slid(region_.reference, from * step_, lateral, yaw);
      if (!endsIn(base, lateral, yaw)) continue;
      Eigen::VectorXd q = base, projected;
      std::vector<int> drawn(groups_.size(), 0);
      crouch_ = 0;
      if (!drawLimbs(lateral, yaw, q, projected, drawn)) continue;
      pullLimbs(base, drawn, lateral, yaw, q, projected);
      pullCrouch(lateral, yaw, q, projected);
      double pulled = lateral, turned = yaw;
      pullBase(projected, pulled, turned);
      const std::pair<double, double> as_pulled(pulled, turned);
      seekRoom(projected, pulled, turned);
      // The base as moved for room, else as pulled, else as drawn: the first whose slide is
      // certified whole, as the search will take it (a step that moved nothing is not
      // certified again).
      const std::array<std::pair<double, double>, 3> bases{
          {{pulled, turned}, as_pulled, {lateral, yaw}}};
      for (size_t i = 0; i < bases.size(); ++i)
        if ((i == 0 || bases[i] != bases[i - 1]) &&
            certified(projected, bases[i].first, bases[i].second, out))
          return true;
    }
    return false;
  }

 private:
  // q slid to distance s along the line, `lateral` across it, turned to `yaw`: a slide on the
  // floor keeps static stability, so no projection.
  Eigen::VectorXd slid(const Eigen::VectorXd& q, double s, double lateral, double yaw) const {
    const Eigen::Vector2d p = a_ + s * dir_ + lateral * across_;
    return model::withBasePose(q, p.x(), p.y(), yaw);
  }

  // How far the links' origins reach ahead of the base and behind it, along its heading.
  std::pair<double, double> reach(const Eigen::VectorXd& q) const {
    model::forwardKinematics(m_, fk_, q);
    double ahead = 0, behind = 0;
    for (size_t l = 0; l < m_.links.size(); ++l) {
      const double x = (fk_.oMl[0].inverse() * fk_.oMl[l].translation()).x();
      ahead = std::max(ahead, x);
      behind = std::max(behind, -x);
    }
    return {ahead, behind};
  }

  // The sweep points posture q slides through: the stretch widened by how much farther than the
  // start's posture it reaches ahead and behind. A chest bent under a bar holds the head far
  // ahead of the feet: it must come from behind the bar, not start with the head past it.
  std::pair<int, int> span(const Eigen::VectorXd& q) const {
    const auto [ahead, behind] = reach(q);
    const int before = static_cast<int>(std::ceil(std::max(0.0, ahead - reach_.first) / step_));
    const int after = static_cast<int>(std::ceil(std::max(0.0, behind - reach_.second) / step_));
    return {std::max(0, from_ - before), std::min(n_, to_ + after)};
  }

  bool inRegion(const Eigen::VectorXd& q) const {
    const double yaw = model::baseYaw(q);
    return q[0] >= region_.lo.x() && q[1] >= region_.lo.y() && q[0] <= region_.hi.x() &&
           q[1] <= region_.hi.y() && yaw >= region_.yaw_lo && yaw <= region_.yaw_hi;
  }

  // Posture q's slide through the stretch at (lateral, yaw) starts and ends in the region.
  bool endsIn(const Eigen::VectorXd& q, double lateral, double yaw) const {
    const auto [lo, hi] = span(q);
    return inRegion(slid(q, lo * step_, lateral, yaw)) &&
           inRegion(slid(q, hi * step_, lateral, yaw));
  }

  // Valid with stage 1's room, or the pair that is not (none named: only a robot pair is).
  bool check(const Eigen::VectorXd& q, collision::Contact& near) const {
    if (!mf_.valid(q)) {
      const auto c = mf_.contacts(q);
      near = c.empty() ? collision::Contact{} : c.front();
      return false;
    }
    near = mf_.nearestObstacle(q, need_);
    if (near.distance < need_) return false;
    near = {};
    std::string why;
    return mf_.roomy(q, why);
  }

  // Whether posture q slides through the stretch; else `near` is where it first fails. Past the
  // first point a rigid slide moves no link against another, so only the obstacles are
  // measured there (the robot's own pairs and the whole-robot distance stay as at the first),
  // and the contacts are looked up only where one is met.
  bool slides(const Eigen::VectorXd& q, double lateral, double yaw,
              collision::Contact& near) const {
    const auto [lo, hi] = span(q);
    if (!check(slid(q, lo * step_, lateral, yaw), near)) return false;
    for (int k = lo + 1; k <= hi; ++k) {
      const Eigen::VectorXd p = slid(q, k * step_, lateral, yaw);
      near = mf_.nearestObstacle(p, need_);
      if (near.distance >= need_) continue;
      if (!mf_.valid(p)) {
        const auto c = mf_.contacts(p);
        near = c.empty() ? collision::Contact{} : c.front();
      }
      return false;
    }
    near = {};
    return true;
  }

  // Posture q's slide through the stretch at (lateral, yaw), if it is certified collision-free
  // with stage 1's room all along. The sweep measures it every sweep_step only; in between, a
  // turned head passing under a bar's edge came to 3.94 cm of it, inside a 4 cm room, where
  // both points kept 4.1 cm.
  bool certified(const Eigen::VectorXd& q, double lateral, double yaw, Passage& out) const {
    const auto [lo, hi] = span(q);
    Passage p{slid(q, lo * step_, lateral, yaw), slid(q, hi * step_, lateral, yaw)};
    std::vector<Eigen::VectorXd> chain;
    if (!mf_.join(p.entrance, p.exit, chain)) return false;
    out = std::move(p);
    return true;
  }

  // Half the draws over the joints' whole range, half around the reference (a limb drawn
  // anywhere mostly meets itself or a wall).
  void redraw(Eigen::VectorXd& q, const std::vector<int>& joints) {
    const bool wide = u_(rng_) < 0.5;
    for (int i : joints) {
      const double half = 0.5 * (m_.upper[i] - m_.lower[i]);
      q[i] =
          wide ? m_.lower[i] + 2 * half * u_(rng_)
               : std::clamp(region_.reference[i] + region_.joint_spread * half * (2 * u_(rng_) - 1),
                            m_.lower[i], m_.upper[i]);
    }
  }

  // The posture projected with the CoM crouch_ below the top of its band.
  bool project(Eigen::VectorXd& q) const { return mf_.project(q, mf_.comHigh() - crouch_); }

  // The reference posture, with only the limbs that come too close drawn again, until one
  // (projected) slides through; `drawn` counts each limb's draws. A chest drawn twice in vain
  // is drawn with a knee bend too, as deep as the CoM's band allows: a person ducks under a
  // beam with both.
  bool drawLimbs(double lateral, double yaw, Eigen::VectorXd& q, Eigen::VectorXd& projected,
                 std::vector<int>& drawn) {
    for (int r = 0; r <= o_.limb_redraws; ++r) {
      projected = q;
      collision::Contact near;
      if (!project(projected)) return false;
      if (slides(projected, lateral, yaw, near)) return true;
      if (near.first.empty()) return false;
      const int g = limbOf(m_, groups_, m_.linkIndex(near.first));
      const int h = near.self ? limbOf(m_, groups_, m_.linkIndex(near.second)) : -1;
      if (g < 0 && h < 0) return false;  // the base's place, not a limb, is wrong
      int k = g >= 0 && (h < 0 || u_(rng_) < 0.5) ? g : h;
      // A limb drawn twice in vain: its parent too (a head under a bar needs the chest bent),
      // and past the chest, the knees.
      if (drawn[k] >= 2 && parent_[k] >= 0) {
        redraw(q, groups_[k]);
        k = parent_[k];
      }
      if (drawn[k] >= 2 && parent_[k] < 0 && mf_.comLow() < mf_.comHigh())
        crouch_ = (mf_.comHigh() - mf_.comLow()) * u_(rng_);
      redraw(q, groups_[k]);
      ++drawn[k];
    }
    return false;
  }

  // Each drawn limb back toward the reference (base) as far as the slide still holds
  // (bisection): the walk holds a natural posture, and the search joins it more easily.
  void pullLimbs(const Eigen::VectorXd& base, const std::vector<int>& drawn, double lateral,
                 double yaw, Eigen::VectorXd& q, Eigen::VectorXd& projected) const {
    for (size_t k = 0; k < groups_.size(); ++k) {
      if (!drawn[k]) continue;
      const Eigen::VectorXd drawn_q = q;
      double lo = 0, hi = 1;  // shares of the drawn offset: lo fails, hi slides through
      for (int it = 0; it < o_.pull_steps; ++it) {
        const double t = 0.5 * (lo + hi);
        Eigen::VectorXd trial = q;
        for (int i : groups_[k]) trial[i] = base[i] + t * (drawn_q[i] - base[i]);
        collision::Contact near;
        if (project(trial) && slides(trial, lateral, yaw, near)) {
          hi = t;
          projected = std::move(trial);
        } else {
          lo = t;
        }
      }
      for (int i : groups_[k]) q[i] = base[i] + hi * (drawn_q[i] - base[i]);
    }
  }

  // Then the knees straightened as far as the slide still holds (all the way, or by
  // bisection): the walk ducks no deeper than it must.
  void pullCrouch(double lateral, double yaw, const Eigen::VectorXd& q,
                  Eigen::VectorXd& projected) {
    const double drawn = crouch_;
    if (drawn <= 0) return;
    auto holds = [&](double share) {
      Eigen::VectorXd trial = q;
      collision::Contact near;
      crouch_ = share * drawn;
      if (project(trial) && slides(trial, lateral, yaw, near)) {
        projected = std::move(trial);
        return true;
      }
      return false;
    };
    double lo = 0, hi = 1;  // shares of the drawn crouch: lo fails, hi slides through
    if (holds(0)) return;
    for (int it = 0; it < o_.pull_steps; ++it) {
      const double t = 0.5 * (lo + hi);
      (holds(t) ? hi : lo) = t;
    }
    crouch_ = hi * drawn;
  }

  // The base back toward the straight way, onto its line and then facing along it, as far as
  // the slide still holds (all the way, or by bisection): a passage off the line (a bar across
  // the way passes anywhere under it) lengthens the legs to and from it, and the walk steps
  // sideways and turns for them.
  void pullBase(const Eigen::VectorXd& q, double& lateral, double& yaw) const {
    auto pull = [&](double& value, double toward, auto&& at) {
      collision::Contact near;
      auto holds = [&](double v) {  // in the region too, as the drawn pose was
        const auto [l, y] = at(v);
        return endsIn(q, l, y) && slides(q, l, y, near);
      };
      if (holds(toward)) {
        value = toward;
        return;
      }
      double fails = toward;
      for (int it = 0; it < o_.pull_steps; ++it) {
        const double v = 0.5 * (fails + value);
        (holds(v) ? value : fails) = v;
      }
    };
    pull(lateral, 0.0, [&](double v) { return std::pair(v, yaw); });
    pull(yaw, heading_, [&](double v) { return std::pair(lateral, v); });
  }

  // Then the base across the way and its yaw, a rigid move on the floor, toward room for the
  // walk's sway: the least distance with the robot also shifted `sway` to either side. A move
  // whose own slide comes within stage 1's room is not taken, however much the shifted ones
  // gain: the passage would not slide through.
  void seekRoom(const Eigen::VectorXd& q, double& lateral, double& yaw) {
    const double want = need_ + o_.extra_room;
    const std::pair<int, int> stretch = span(q);
    const int lo = stretch.first, hi = stretch.second;
    auto room = [&](double lat, double yw) {
      double r = want;
      for (const double shift : {0.0, -o_.sway, o_.sway}) {
        for (int k = lo; k <= hi && r > 0; ++k)
          r = std::min(r, mf_.obstacleDistance(slid(q, k * step_, lat + shift, yw), r));
        if (shift == 0 && r < need_) return -1.0;
      }
      return r;
    };
    double best = room(lateral, yaw);
    for (int it = 0; it < o_.room_steps && best < want; ++it) {
      const double l = lateral + o_.room_lateral_step * normal_(rng_);
      const double y = yaw + o_.room_yaw_step * normal_(rng_);
      if (!endsIn(q, l, y)) continue;
      if (const double r = room(l, y); r > best) {
        best = r;
        lateral = l;
        yaw = y;
      }
    }
  }

  Manifold& mf_;
  const model::RobotModel& m_;
  const SamplingRegion& region_;
  const PassageOptions& o_;
  std::mt19937_64& rng_;
  std::uniform_real_distribution<double> u_{0, 1};
  std::normal_distribution<double> normal_{0, 1};
  Eigen::Vector2d a_, dir_ = Eigen::Vector2d::Zero(), across_ = Eigen::Vector2d::Zero();
  double length_ = 0, heading_ = 0, need_ = 0, step_ = 0, width_ = 0;
  int n_ = 0;
  int from_ = 0, to_ = 0;  // the stretch being passed
  double crouch_ = 0;      // m the drawn posture's CoM is below the top of its band
  std::vector<std::vector<int>> groups_;
  std::vector<int> parent_;
  std::pair<double, double> reach_;  // the start posture's, ahead and behind
  mutable model::RobotData fk_{m_};
};

}  // namespace

std::vector<Passage> findPassages(Manifold& mf, const SamplingRegion& region,
                                  const Eigen::VectorXd& start, const Eigen::VectorXd& goal,
                                  const PassageOptions& o, std::mt19937_64& rng,
                                  const Termination& stop) {
  std::vector<Passage> out;
  Sweep sweep(mf, region, start, goal, o, rng);
  if (sweep.tooShort()) return out;
  for (const auto& [from, to] : sweep.blockedStretches(start))
    if (Passage p; sweep.passage(from, to, stop, p)) out.push_back(std::move(p));
  return out;
}

}  // namespace glissade::planning
