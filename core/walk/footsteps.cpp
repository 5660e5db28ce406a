#include "core/walk/footsteps.h"

#include <cmath>

#include "core/model/kinematics.h"

namespace glissade::walk {

Eigen::Isometry3d Footprint::pose() const {
  Eigen::Isometry3d m = Eigen::Isometry3d::Identity();
  m.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  m.translation() << x, y, 0;
  return m;
}

std::array<Eigen::Vector2d, 4> Footprint::corners(const Eigen::Vector2d& sole) const {
  const Eigen::Rotation2Dd r(yaw);
  const Eigen::Vector2d c(x, y), h = 0.5 * sole;
  return {c + r * Eigen::Vector2d(-h.x(), -h.y()), c + r * Eigen::Vector2d(h.x(), -h.y()),
          c + r * Eigen::Vector2d(h.x(), h.y()), c + r * Eigen::Vector2d(-h.x(), h.y())};
}

Footprint Footprint::fromSole(const Eigen::Isometry3d& sole, model::Side side, double s) {
  Footprint p;
  p.side = side;
  p.x = sole.translation().x();
  p.y = sole.translation().y();
  p.yaw = std::atan2(sole.linear()(1, 0), sole.linear()(0, 0));
  p.s = s;
  return p;
}

namespace {

// Separating-axis test of two rectangles of half-size h, the second grown by `gap`.
bool rectanglesApart(const Footprint& a, const Footprint& b, const Eigen::Vector2d& h, double gap) {
  const Eigen::Vector2d d(b.x - a.x, b.y - a.y);
  const Eigen::Vector2d axes[4] = {{std::cos(a.yaw), std::sin(a.yaw)},
                                   {-std::sin(a.yaw), std::cos(a.yaw)},
                                   {std::cos(b.yaw), std::sin(b.yaw)},
                                   {-std::sin(b.yaw), std::cos(b.yaw)}};
  for (const auto& u : axes) {
    double ra = 0, rb = gap;
    for (int i = 0; i < 2; ++i) {
      ra += h[i] * std::abs(axes[i].dot(u));
      rb += h[i] * std::abs(axes[2 + i].dot(u));
    }
    if (std::abs(d.dot(u)) > ra + rb) return true;
  }
  return false;
}

}  // namespace

bool FootstepLimits::allows(const Footprint& stance, const Footprint& next) const {
  if (!rectanglesApart(stance, next, 0.5 * sole, clearance)) return false;
  const double c = std::cos(stance.yaw), s = std::sin(stance.yaw);
  const double dx = next.x - stance.x, dy = next.y - stance.y;
  double rx = c * dx + s * dy, ry = -s * dx + c * dy;
  double ryaw = std::remainder(next.yaw - stance.yaw, 2 * M_PI);
  if (next.side == model::kLeft) {  // mirror: left relative to right
    ry = -ry;
    ryaw = -ryaw;
  }
  return rx >= x_min && rx <= x_max && ry >= y_min && ry <= y_max && ryaw >= yaw_min &&
         ryaw <= yaw_max;
}

namespace {
// A foot that stops this close short of where strides change (bisection stops short of a limit
// that falls exactly there) is past it, so it does not stall there.
constexpr double kBoundary = 1e-9;
}  // namespace

double StrideProfile::at(double param) const {
  double v = 1;
  for (size_t i = 0; i < s.size() && s[i] <= param + kBoundary; ++i) v = scale[i];
  return v;
}

double StrideProfile::nextDrop(double param) const {
  const double here = at(param);
  for (size_t i = 0; i < s.size(); ++i)
    if (s[i] > param + kBoundary && scale[i] < here) return s[i];
  return std::numeric_limits<double>::infinity();
}

FootstepLimits footstepLimits(const model::RobotModel& m, const model::Gait& g) {
  FootstepLimits l;
  l.x_min = g.step_x[0];
  l.x_max = g.step_x[1];
  l.y_min = g.step_y[0];
  l.y_max = g.step_y[1];
  l.yaw_min = g.step_yaw[0];
  l.yaw_max = g.step_yaw[1];
  l.sole = m.feet[model::kLeft].sole_size.cwiseMax(m.feet[model::kRight].sole_size);
  return l;
}

FootstepLimits scaledLimits(const FootstepLimits& nominal, double scale) {
  FootstepLimits l = nominal;
  if (scale < 1) {
    l.max_stride = scale * nominal.x_max;
    l.max_turn = scale * M_PI / 4;
  }
  return l;
}

std::array<Footprint, 2> footprintsAt(const model::RobotModel& m, const planning::SlidingPath& path,
                                      double s) {
  model::RobotData d(m);
  model::forwardKinematics(m, d, path.at(m, s));
  std::array<Footprint, 2> out;
  for (int side : {model::kLeft, model::kRight})
    out[side] = Footprint::fromSole(d.oMf[m.feet[side].frame], static_cast<model::Side>(side), s);
  return out;
}

namespace {

// Farthest parameter in [from, to] where the moving foot's path footprint stays allowed from
// `stance`: scan the path's own configurations, then bisect the first violation.
double farthestAllowed(const model::RobotModel& m, const planning::SlidingPath& path,
                       const FootstepLimits& lim, const Footprint& stance, model::Side side,
                       double from, double to) {
  const Footprint start = footprintsAt(m, path, from)[side];
  auto ok = [&](double s) {
    const Footprint f = footprintsAt(m, path, s)[side];
    constexpr double kRound = 1e-9;  // a stride exactly as long as the limit is allowed
    return lim.allows(stance, f) &&
           std::hypot(f.x - start.x, f.y - start.y) <= lim.max_stride + kRound &&
           std::abs(std::remainder(f.yaw - start.yaw, 2 * M_PI)) <= lim.max_turn + kRound;
  };
  // The first parameter that is not allowed: one of the path's own, or `to`.
  double good = from, bad = to;
  bool blocked = false;
  for (size_t i = 0; i < path.size() && !blocked; ++i) {
    const double s = path.s[i];
    if (s <= from) continue;
    if (s >= to) break;
    if (ok(s))
      good = s;
    else
      bad = s, blocked = true;
  }
  if (!blocked && ok(to)) return to;
  for (int k = 0; k < 40; ++k) {  // to 1e-12 of a segment: strides add up exactly
    const double mid = 0.5 * (good + bad);
    (ok(mid) ? good : bad) = mid;
  }
  return good;
}

}  // namespace

std::vector<Footprint> placeFootsteps(const model::RobotModel& m, const planning::SlidingPath& path,
                                      double s_begin, double s_end, FootstepLimits nominal,
                                      const StrideProfile& profile) {
  nominal.sole = m.feet[model::kLeft].sole_size;
  FootstepLimits lim = scaledLimits(nominal, profile.at(s_begin));
  std::array<Footprint, 2> feet = footprintsAt(m, path, s_begin);
  std::vector<Footprint> out;
  if (s_end <= s_begin) return out;
  // The foot that can go farther moves first.
  const double reach_r =
      farthestAllowed(m, path, lim, feet[model::kLeft], model::kRight, s_begin, s_end);
  const double reach_l =
      farthestAllowed(m, path, lim, feet[model::kRight], model::kLeft, s_begin, s_end);
  model::Side moving = reach_r >= reach_l ? model::kRight : model::kLeft;
  const double min_progress = 1e-6 * std::max(1.0, s_end - s_begin);
  int stalled = 0;
  for (int guard = 0; guard < 10000; ++guard) {
    const model::Side stance = moving == model::kLeft ? model::kRight : model::kLeft;
    // The stride where the moving foot stands; it stops where shorter strides begin.
    lim = scaledLimits(nominal, profile.at(feet[moving].s));
    const double to = std::min(s_end, profile.nextDrop(feet[moving].s));
    double s = farthestAllowed(m, path, lim, feet[stance], moving, feet[moving].s, to);
    // Greedy steps can corner the other foot where the path turns, which then shuffles on a
    // few millimetres a step. Shorten this one until the other foot can then come at least
    // alongside it; where even a step in place leaves it no such step, until it can advance
    // at all. (The other foot steps with the stride where it stands.)
    const FootstepLimits other = scaledLimits(nominal, profile.at(feet[stance].s));
    const double other_to = std::min(s_end, profile.nextDrop(feet[stance].s));
    // The other foot's reach once this one lands at `at`; unbounded when either foot is done.
    auto reach = [&](double at) {
      if (at >= s_end || feet[stance].s >= s_end) return std::numeric_limits<double>::infinity();
      const Footprint f = footprintsAt(m, path, at)[moving];
      return farthestAllowed(m, path, other, f, stance, feet[stance].s, other_to);
    };
    auto advances = [&](double, double r) { return r > feet[stance].s + min_progress; };
    auto keepsUp = [&](double at, double r) {
      return advances(at, r) && r >= std::min(at, other_to) - min_progress;
    };
    auto shortenUntil = [&](auto&& ok) {  // the farthest landing in [here, s] that is ok
      double lo = feet[moving].s, hi = s;
      for (int k = 0; k < 12; ++k) {
        const double mid = 0.5 * (lo + hi);
        (ok(mid, reach(mid)) ? lo : hi) = mid;
      }
      s = lo;
    };
    if (const double r = reach(s); !keepsUp(s, r)) {
      if (keepsUp(feet[moving].s, reach(feet[moving].s)))
        shortenUntil(keepsUp);
      else if (!advances(s, r))
        shortenUntil(advances);
    }
    // Cornered behind the other foot (the path turns under greedy steps): come alongside it, to
    // the path's own stance there, as a piece's start does, and walk on from both feet.
    if (s - feet[moving].s < min_progress && feet[moving].s < feet[stance].s) {
      const Footprint alongside = footprintsAt(m, path, feet[stance].s)[moving];
      if (lim.allows(feet[stance], alongside)) s = feet[stance].s;
    }
    // A step in place is allowed once; two in a row means neither foot can advance (reaching
    // the end, however little, is progress).
    stalled = s - feet[moving].s < min_progress && s < s_end ? stalled + 1 : 0;
    if (stalled >= 2) return {};
    feet[moving] = footprintsAt(m, path, s)[moving];
    out.push_back(feet[moving]);
    if (feet[moving].s >= s_end && feet[stance].s >= s_end) return out;
    moving = stance;
  }
  return {};
}

}  // namespace glissade::walk
