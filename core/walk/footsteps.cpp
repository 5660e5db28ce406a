#include "core/walk/footsteps.h"

#include <cmath>
#include <limits>

#include "core/io/format.h"
#include "core/model/kinematics.h"
#include "core/walk/step_overs.h"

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

// `next` in the stance sole's frame, a left foot mirrored onto the right: forward, across, yaw.
Eigen::Vector3d relative(const Footprint& stance, const Footprint& next) {
  const double c = std::cos(stance.yaw), s = std::sin(stance.yaw);
  const double dx = next.x - stance.x, dy = next.y - stance.y;
  Eigen::Vector3d r(c * dx + s * dy, -s * dx + c * dy,
                    std::remainder(next.yaw - stance.yaw, 2 * M_PI));
  if (next.side == model::kLeft) r.tail<2>() *= -1;
  return r;
}

}  // namespace

bool FootstepLimits::allows(const Footprint& stance, const Footprint& next) const {
  if (!rectanglesApart(stance, next, 0.5 * sole, clearance)) return false;
  const Eigen::Vector3d r = relative(stance, next);
  return r.x() >= x_min && r.x() <= x_max && r.y() >= y_min && r.y() <= y_max && r.z() >= yaw_min &&
         r.z() <= yaw_max;
}

bool FootstepLimits::short_of(const Footprint& stance, const Footprint& next) const {
  const Eigen::Vector3d r = relative(stance, next);
  return r.x() <= x_max && r.y() >= y_min && r.z() >= yaw_min && r.z() <= yaw_max;
}

bool FootstepLimits::swingClears(const Footprint& stance, const Footprint& from,
                                 const Footprint& to) const {
  const Eigen::Vector2d h = 0.5 * sole;
  if (!rectanglesApart(stance, from, h, clearance)) return true;
  const double turn = std::remainder(to.yaw - from.yaw, 2 * M_PI);
  for (int k = 1; k < 8; ++k) {
    const double a = k / 8.0;
    Footprint g = from;
    g.x += a * (to.x - from.x);
    g.y += a * (to.y - from.y);
    g.yaw += a * turn;
    if (!rectanglesApart(stance, g, h, clearance)) return false;
  }
  return true;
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

// Where the moving foot may land: the farthest parameter in [from, to] whose footprint stays
// allowed from `stance` and off what the feet step over; `blocked` when such an obstacle, not the
// limits, stops it. A landing past an obstacle is a crossing: the limits still hold, but not the
// stride's (the swing goes over it whatever its length).
struct Landing {
  double s = 0;
  bool blocked = false;
  double obstacle = 0;   ///< when blocked: where the obstacle begins (the first blocked parameter)
  bool crossed = false;  ///< the landing lies past an obstacle
};

// A foot stopped by an obstacle that cannot come this much nearer (m) is at its edge.
constexpr double kAtEdge = 0.01;

// A turn about the base's centre swings the turning sole's heel into the stance sole at about
// half the yaw limit (HRP-2's soles, 0.19 m apart, touch at 0.35 of its 0.785 rad): the foot is
// set out to turn farther. Where only its turn brings the soles within their clearance, the
// landing, on its own side, moves straight out from the stance foot until they clear, on the
// landing, along its swing from `from` and along the stance foot's swing to its place on the
// path alongside (`on_path`: both feet there), within the limits' width. Not at the path's end,
// where the feet stand as the path does.
Footprint steppedOut(const FootstepLimits& lim, const Footprint& stance, const Footprint& from,
                     const std::array<Footprint, 2>& on_path, double s_end) {
  Footprint f = on_path[from.side];
  const Footprint& alongside = on_path[stance.side];
  auto clear = [&](const Footprint& g) {
    return rectanglesApart(stance, g, 0.5 * lim.sole, lim.clearance);
  };
  Footprint unturned = f;
  unturned.yaw = stance.yaw;
  const double across = relative(stance, f).y();  // mirrored: outward is -y
  if (f.s >= s_end || across > lim.y_max || clear(f) || !clear(unturned)) return f;
  const double room = across - lim.y_min;
  const double sign = f.side == model::kLeft ? 1 : -1;
  const Eigen::Vector2d out(-sign * std::sin(stance.yaw), sign * std::cos(stance.yaw));
  auto moved = [&](double d) {
    Footprint g = f;
    g.x += d * out.x();
    g.y += d * out.y();
    return g;
  };
  auto clearAt = [&](double d) {
    const Footprint g = moved(d);
    return clear(g) && lim.swingClears(stance, from, g) && lim.swingClears(g, stance, alongside);
  };
  if (room <= 0 || !clearAt(room)) return f;
  double lo = 0, hi = room;
  for (int k = 0; k < 30; ++k) (clearAt(0.5 * (lo + hi)) ? hi : lo) = 0.5 * (lo + hi);
  return moved(hi);
}

Landing farthestAllowed(const model::RobotModel& m, const planning::SlidingPath& path,
                        const FootstepLimits& lim, const Footprint& stance, const Footprint& start,
                        double to, double s_end, const StepOvers& over) {
  const double from = start.s;
  // The moving foot's landing at s, and the stance foot's place on the path there: a landing
  // leaves the stance foot a swing clear of it to come alongside (a foot turned far ahead
  // otherwise corners the other behind its heel).
  struct Candidate {
    Footprint f, alongside;
  };
  auto landing = [&](double s) {
    const std::array<Footprint, 2> on_path = footprintsAt(m, path, s);
    return Candidate{steppedOut(lim, stance, start, on_path, s_end), on_path[stance.side]};
  };
  const Eigen::Vector2d sole = lim.sole;
  auto stride = [&](const Footprint& f) {
    constexpr double kRound = 1e-9;  // a stride exactly as long as the limit is allowed
    return std::hypot(f.x - start.x, f.y - start.y) <= lim.max_stride + kRound &&
           std::abs(std::remainder(f.yaw - start.yaw, 2 * M_PI)) <= lim.max_turn + kRound;
  };
  auto within = [&](const Candidate& c, bool crossing) {
    const bool follows = stance.s >= s_end || lim.swingClears(c.f, stance, c.alongside);
    return lim.allows(stance, c.f) && (crossing || (stride(c.f) && follows));
  };
  // Samples: the path's own configurations, every 1 cm of parameter where obstacles are to be
  // stepped over (a long straight segment may cross one), and `to`.
  std::vector<double> ss;
  for (size_t i = 0; i < path.size(); ++i) {
    if (path.s[i] <= from) continue;
    if (path.s[i] >= to) break;
    ss.push_back(path.s[i]);
  }
  ss.push_back(to);
  if (!over.empty()) {
    std::vector<double> fine;
    double prev = from;
    for (double s : ss) {
      const int n = static_cast<int>(std::ceil((s - prev) / 0.01));
      for (int k = 1; k < n; ++k) fine.push_back(prev + (s - prev) * k / n);
      fine.push_back(s);
      prev = s;
    }
    ss = std::move(fine);
  }
  // The landing is the last candidate (free and allowed) before the scan stops: at the first
  // sample past the limits, not only short of them (lying too near the stance foot, as where
  // the way goes sideways, or too far behind it: farther along, the foot may come within them),
  // or, with obstacles to step over, only at one past them ahead (a foot behind its limits, or
  // on an obstacle, may land beyond).
  auto overshoots = [&](const Footprint& f) {
    if (over.empty()) return !lim.short_of(stance, f) || !stride(f);
    return relative(stance, f).x() > lim.x_max;
  };
  bool crossed = false, good_crossed = false, pending = false, next_blocked = false;
  double good = from, next = to;
  for (double s : ss) {
    const Candidate c = landing(s);
    const Footprint& f = c.f;
    const bool blocked = over.blocking(f, sole) >= 0;
    crossed = crossed || blocked;
    const bool allowed = within(c, crossed);
    if (!blocked && allowed) {
      good = s;
      good_crossed = crossed;
      pending = false;
      continue;
    }
    if (!pending) {
      pending = true;
      next = s;
      next_blocked = blocked;
    }
    if (!blocked && !allowed && overshoots(f)) break;
  }
  if (!pending) return {good, false, to, good_crossed};
  // Between the last candidate and the next sample; the crossing is the candidate's, as
  // bisection does not step back over an obstacle.
  for (int k = 0; k < 40; ++k) {  // to 1e-12 of a segment: strides add up exactly
    const double mid = 0.5 * (good + next);
    const Candidate c = landing(mid);
    (over.blocking(c.f, sole) < 0 && within(c, good_crossed) ? good : next) = mid;
  }
  return {good, next_blocked, next, good_crossed};
}

// A step over the obstacle ahead of the moving foot: the moving foot crosses, or the other where
// it too stands at an obstacle's edge and its crossing lands less far ahead (an obstacle askew
// lies nearer one foot). side -1: neither can.
struct Crossing {
  int side = -1;
  double s = 0;
  CrossingLanding failure;  ///< the moving foot's attempt, for the message when neither can
};

Crossing crossOver(const model::RobotModel& m, const planning::SlidingPath& path,
                   const FootstepLimits& lim, const std::array<Footprint, 2>& feet,
                   model::Side moving, double s_end, const StepOvers& over) {
  Crossing best;
  double shortest = std::numeric_limits<double>::infinity();
  for (const model::Side side : {moving, model::otherSide(moving)}) {
    const Footprint& stance = feet[1 - side];
    if (side != moving) {  // the other foot crosses only from its own obstacle's edge
      const Landing l = farthestAllowed(m, path, lim, stance, feet[side], s_end, s_end, over);
      const Footprint f = footprintsAt(m, path, l.s)[side];
      if (!l.blocked || std::hypot(f.x - feet[side].x, f.y - feet[side].y) >= kAtEdge) continue;
    }
    const CrossingLanding l =
        crossingLanding(m, path, lim, stance, side, feet[side].s, s_end, over);
    if (side == moving) best.failure = l;
    if (l.s < 0) continue;
    const double c = l.s;
    const Footprint f = footprintsAt(m, path, c)[side];
    const double ahead =
        std::cos(stance.yaw) * (f.x - stance.x) + std::sin(stance.yaw) * (f.y - stance.y);
    if (ahead < shortest) shortest = ahead, best.side = side, best.s = c;
  }
  return best;
}

// Section V's alternating steps along [s_begin, s_end], one at a time: each foot to the farthest
// parameter within the limits from the other, then shortened where the other foot would be
// cornered, a step over what is to be stepped over where a foot meets it.
class Stepper {
 public:
  enum Outcome { kStepped, kDone, kStuck };

  Stepper(const model::RobotModel& m, const planning::SlidingPath& path, double s_begin,
          double s_end, const FootstepLimits& nominal, const StrideProfile& profile,
          const StepOvers& over)
      : m_(m),
        path_(path),
        s_begin_(s_begin),
        s_end_(s_end),
        nominal_(nominal),
        profile_(profile),
        over_(over),
        min_progress_(1e-6 * std::max(1.0, s_end - s_begin)),
        feet_(footprintsAt(m, path, s_begin)) {}

  // The foot that can go farther moves first.
  model::Side firstToMove() const {
    const FootstepLimits lim = limitsAt(s_begin_);
    const double right = farthest(lim, model::kRight, s_end_).s;
    const double left = farthest(lim, model::kLeft, s_end_).s;
    return right >= left ? model::kRight : model::kLeft;
  }

  // One step of `moving` (then the other foot's turn); kStuck with `why` said where a crossing
  // fails, or when neither foot can advance.
  Outcome step(model::Side& moving, std::string* why) {
    const model::Side stance = model::otherSide(moving);
    // The stride where the moving foot stands; it stops where shorter strides begin.
    const FootstepLimits lim = limitsAt(feet_[moving].s);
    const Landing land = farthest(lim, moving, dropAfter(feet_[moving].s));
    if (meetsObstacle(land, moving)) return cross(lim, moving, why);
    if (land.blocked)
      if (const double c = crossingFromHere(lim, moving); c >= 0)
        return crossed({moving, c, {}}, moving);
    const double s = alongsideIfCornered(lim, moving, keptUp(moving, land.s));
    // A step in place is allowed once; two in a row means neither foot can advance (reaching
    // the end, however little, is progress).
    stalled_ = s - feet_[moving].s < min_progress_ && s < s_end_ ? stalled_ + 1 : 0;
    if (stalled_ >= 2) return kStuck;
    put(moving, s);
    if (done()) return kDone;
    moving = stance;
    return kStepped;
  }

  std::vector<Footprint> footprints() && { return std::move(out_); }

 private:
  FootstepLimits limitsAt(double s) const { return scaledLimits(nominal_, profile_.at(s)); }
  double dropAfter(double s) const { return std::min(s_end_, profile_.nextDrop(s)); }
  Landing farthest(const FootstepLimits& lim, model::Side side, double to) const {
    return farthestAllowed(m_, path_, lim, feet_[model::otherSide(side)], feet_[side], to, s_end_,
                           over_);
  }
  // The moving foot's footprint at s, set out where it turns (steppedOut).
  Footprint landingAt(model::Side side, double s) const {
    return steppedOut(nominal_, feet_[model::otherSide(side)], feet_[side],
                      footprintsAt(m_, path_, s), s_end_);
  }
  bool done() const { return feet_[0].s >= s_end_ && feet_[1].s >= s_end_; }
  void put(model::Side side, double s) {
    feet_[side] = landingAt(side, s);
    out_.push_back(feet_[side]);
  }

  // Stopped short of an obstacle to step over, at its edge or behind it with the other foot
  // already past; or a step that reaches past one (it crosses as short as it can, coming
  // alongside the other foot).
  bool meetsObstacle(const Landing& land, model::Side moving) const {
    const Footprint there = landingAt(moving, land.s);
    const Footprint& here = feet_[moving];
    return land.crossed ||
           (land.blocked && (std::hypot(there.x - here.x, there.y - here.y) < kAtEdge ||
                             feet_[model::otherSide(moving)].s > land.obstacle));
  }

  // Short of an obstacle, the moving foot crosses it from where it stands when the legs reach
  // its landing from the other foot's place (-1: they do not): that saves the steps up to its
  // edge and alongside.
  double crossingFromHere(const FootstepLimits& lim, model::Side moving) const {
    return crossingLanding(m_, path_, lim, feet_[model::otherSide(moving)], moving, feet_[moving].s,
                           s_end_, over_)
        .s;
  }

  Outcome cross(const FootstepLimits& lim, model::Side& moving, std::string* why) {
    const Crossing c = crossOver(m_, path_, lim, feet_, moving, s_end_, over_);
    if (c.side < 0) {
      if (why) *why = crossingFailure(feet_[moving].s, c.failure, over_);
      return kStuck;
    }
    return crossed(c, moving);
  }

  Outcome crossed(const Crossing& c, model::Side& moving) {
    const model::Side side = static_cast<model::Side>(c.side);
    put(side, c.s);
    stalled_ = 0;
    if (done()) return kDone;
    moving = model::otherSide(side);
    return kStepped;
  }

  // Greedy steps can corner the other foot where the path turns, which then shuffles on a few
  // millimetres a step. The landing s shortened until the other foot can then come at least
  // alongside it; where even a step in place leaves it no such step, until it can advance at
  // all. (The other foot steps with the stride where it stands.)
  double keptUp(model::Side moving, double s) const {
    const model::Side stance = model::otherSide(moving);
    const Footprint& waiting = feet_[stance];
    const FootstepLimits lim = limitsAt(waiting.s);
    const double to = dropAfter(waiting.s);
    // The other foot's reach once this one lands at `at`; unbounded when either foot is done.
    auto reach = [&](double at) {
      if (at >= s_end_ || waiting.s >= s_end_) return std::numeric_limits<double>::infinity();
      const Footprint f = landingAt(moving, at);
      return farthestAllowed(m_, path_, lim, f, waiting, to, s_end_, over_).s;
    };
    auto advances = [&](double, double r) { return r > waiting.s + min_progress_; };
    auto keepsUp = [&](double at, double r) {
      return advances(at, r) && r >= std::min(at, to) - min_progress_;
    };
    auto shortenUntil = [&](auto&& ok) {  // the farthest landing in [here, s] that is ok
      double lo = feet_[moving].s, hi = s;
      for (int k = 0; k < 12; ++k) {
        const double mid = 0.5 * (lo + hi);
        (ok(mid, reach(mid)) ? lo : hi) = mid;
      }
      return lo;
    };
    if (const double r = reach(s); !keepsUp(s, r)) {
      if (keepsUp(feet_[moving].s, reach(feet_[moving].s))) return shortenUntil(keepsUp);
      if (!advances(s, r)) return shortenUntil(advances);
    }
    return s;
  }

  // Cornered behind the other foot (the path turns under greedy steps): come alongside it, to
  // the path's own stance there, as a piece's start does, and walk on from both feet.
  double alongsideIfCornered(const FootstepLimits& lim, model::Side moving, double s) const {
    const Footprint& ahead = feet_[model::otherSide(moving)];
    if (s - feet_[moving].s >= min_progress_ || feet_[moving].s >= ahead.s) return s;
    const Footprint alongside = footprintsAt(m_, path_, ahead.s)[moving];
    return lim.allows(ahead, alongside) && over_.blocking(alongside, lim.sole) < 0 ? ahead.s : s;
  }

  const model::RobotModel& m_;
  const planning::SlidingPath& path_;
  double s_begin_, s_end_;
  const FootstepLimits& nominal_;
  const StrideProfile& profile_;
  const StepOvers& over_;
  double min_progress_;
  std::array<Footprint, 2> feet_;
  std::vector<Footprint> out_;
  int stalled_ = 0;
};

}  // namespace

std::vector<Footprint> placeFootsteps(const model::RobotModel& m, const planning::SlidingPath& path,
                                      double s_begin, double s_end, FootstepLimits nominal,
                                      const StrideProfile& profile, const StepOvers* over_or_null,
                                      std::string* why) {
  static const StepOvers kNothing;
  if (s_end <= s_begin) return {};
  nominal.sole = m.feet[model::kLeft].sole_size;
  Stepper stepper(m, path, s_begin, s_end, nominal, profile,
                  over_or_null ? *over_or_null : kNothing);
  model::Side moving = stepper.firstToMove();
  for (int guard = 0; guard < 10000; ++guard) {
    switch (stepper.step(moving, why)) {
      case Stepper::kDone:
        return std::move(stepper).footprints();
      case Stepper::kStuck:
        return {};
      case Stepper::kStepped:
        break;
    }
  }
  return {};
}

}  // namespace glissade::walk
