#include "core/walk/algorithm1.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/collision/segment_check.h"
#include "core/io/format.h"
#include "core/model/kinematics.h"
#include "core/walk/walk_end.h"

namespace glissade::walk {

namespace {

using io::fmt;

constexpr double kNone = std::numeric_limits<double>::quiet_NaN();

struct Recursion {
  const collision::CollisionModel& cm;
  const planning::SlidingPath& path;
  const scene::WalkParameters& wp;
  const Algorithm1Options& o;
  const planning::Termination& stop;
  PreviewGains gains;
  model::RobotData rd;
  collision::CollisionData cd;
  WalkResult& out;
  // A piece with its stride scale and, when its strides were shortened for a failure inside
  // it, the path parameter of that failure (NaN otherwise); `tried`: relax gave up on it.
  struct Span {
    double a, b, scale, hit;
    bool tried = false;
    bool windowed = false;  ///< its strides were given back outside a window about `hit`
  };
  std::vector<Span> spans;  // the pieces animated, in order, with their stride scales
  long samples_before = 0;  // made by an earlier pass (progress counts work, so it only grows)

  // Where to cut [a, b]: its middle, or the nearest parameter to it where neither foot stands
  // on what the feet step over (the pieces start and end there on both feet).
  double cutBetween(double a, double b) const {
    const double mid = 0.5 * (a + b);
    const StepOvers& over = o.animation.step_overs;
    if (over.empty()) return mid;
    auto clear = [&](double s) {
      const auto feet = footprintsAt(cm.robot(), path, s);
      return over.blocking(feet[0], cm.robot().feet[0].sole_size) < 0 &&
             over.blocking(feet[1], cm.robot().feet[1].sole_size) < 0;
    };
    const double step = 0.01, room = 0.5 * (b - a) - o.min_piece;
    for (double d = 0; d <= room; d += step) {
      if (clear(mid + d)) return mid + d;
      if (clear(mid - d)) return mid - d;
    }
    return mid;
  }

  // Animates [a, b] from q (the end of the walk so far) and appends it; false on failure.
  bool run(double a, double b, const Eigen::VectorXd& q, double scale, double hit) {
    if (stop()) {
      out.message = stop.cancelled() ? "cancelled" : "timeout during stage 2";
      return false;
    }
    AnimationOptions ao = o.animation;
    ao.step_scale = scale;
    return animate(a, b, q, ao, scale, hit);
  }

  static std::vector<StrideSpan> strides(const std::vector<Span>& spans) {
    std::vector<StrideSpan> out;
    for (const Span& p : spans) out.push_back({p.a, p.b, p.scale});
    return out;
  }

  // The warm profile walked as one from the start; false (and the walk cleared, its samples
  // counted as work) where it is not certified.
  bool warm(const std::vector<StrideSpan>& profile, const Eigen::VectorXd& start) {
    std::vector<Span> spans;
    for (const StrideSpan& p : profile) spans.push_back({p.a, p.b, p.scale, kNone});
    if (asOne(spans, 0, spans.size() - 1, start)) {
      out.profile = profile;
      return true;
    }
    samples_before += static_cast<long>(out.trajectory.samples.size());
    const double dt = out.trajectory.dt;
    out = WalkResult{};
    out.trajectory.dt = dt;
    return false;
  }

  // Pieces k0..k1 walked as one from q, each with its strides.
  bool asOne(const std::vector<Span>& spans, size_t k0, size_t k1, const Eigen::VectorXd& q) {
    AnimationOptions ao = o.animation;
    for (size_t k = k0; k <= k1; ++k) {
      ao.strides.s.push_back(spans[k].a);
      ao.strides.scale.push_back(spans[k].scale);
    }
    return animate(spans[k0].a, spans[k1].b, q, ao, 0, kNone);
  }

  // Pieces k0..k1 walked as one from q, else each half (a new start at rest between them).
  bool join(const std::vector<Span>& spans, size_t k0, size_t k1, const Eigen::VectorXd& q) {
    if (asOne(spans, k0, k1, q)) return true;
    if (k0 == k1 || stop()) return false;
    const size_t mid = (k0 + k1) / 2;
    return join(spans, k0, mid, q) && join(spans, mid + 1, k1, out.trajectory.samples.back().q);
  }

  // The walk (in out) of `profile` as one, with shortened strides given back where the
  // failure that shortened them is not: the shortest-strided piece (the longest of those) gets
  // doubled strides outside a window about its failure, else over its half away from it, or
  // whole when the failure was in another piece. A walk that stays certified replaces out when
  // it is shorter; a failed one costs only up to where it fails.
  void relax(std::vector<Span> profile, const Eigen::VectorXd& start) {
    // A window that fails is not counted: the halves keep their tries.
    for (int attempts = 0; attempts < o.relax_attempts && !stop();) {
      int k = -1;
      for (size_t i = 0; i < profile.size(); ++i) {
        const Span& p = profile[i];
        if (p.tried || p.scale >= 1 || p.b - p.a < 2 * o.min_piece) continue;
        if (k < 0 || p.scale < profile[k].scale ||
            (p.scale == profile[k].scale && p.b - p.a > profile[k].b - profile[k].a))
          k = static_cast<int>(i);
      }
      if (k < 0) return;
      const Span p = profile[k];
      const double mid = 0.5 * (p.a + p.b), up = std::min(1.0, 2 * p.scale);
      // First the strides back outside a window about the failure, in one walk, where that
      // gives back more than a half would; then by halves.
      double lo = std::max(p.a, p.hit - o.relax_window), hi = std::min(p.b, p.hit + o.relax_window);
      if (lo - p.a < o.min_piece) lo = p.a;
      if (p.b - hi < o.min_piece) hi = p.b;
      const bool window =
          o.relax_window > 0 && !std::isnan(p.hit) && !p.windowed && hi - lo < 0.5 * (p.b - p.a);
      std::vector<Span> next(profile.begin(), profile.begin() + k);
      if (window) {
        if (lo > p.a) next.push_back({p.a, lo, up, kNone});
        next.push_back({lo, hi, p.scale, p.hit, false, true});
        if (hi < p.b) next.push_back({hi, p.b, up, kNone});
      } else if (std::isnan(p.hit)) {
        next.push_back({p.a, p.b, up, kNone});
      } else {
        const bool low = p.hit < mid;  // the failure's half keeps the strides and the failure
        next.push_back(
            {p.a, mid, low ? p.scale : up, low ? p.hit : kNone, false, low && p.windowed});
        next.push_back(
            {mid, p.b, low ? up : p.scale, low ? kNone : p.hit, false, !low && p.windowed});
      }
      next.insert(next.end(), profile.begin() + k + 1, profile.end());
      WalkResult kept = std::move(out);
      out = WalkResult{};
      out.trajectory.dt = kept.trajectory.dt;
      samples_before += static_cast<long>(kept.trajectory.samples.size());
      if (asOne(next, 0, next.size() - 1, start) &&
          out.trajectory.duration() < kept.trajectory.duration()) {
        out.ok = true;
        out.cuts = kept.cuts;
        out.relaxed = kept.relaxed + 1;
        out.profile = strides(next);
        profile = std::move(next);
        ++attempts;
      } else {
        out = std::move(kept);
        (window ? profile[k].windowed : profile[k].tried) = true;
        attempts += window ? 0 : 1;
      }
    }
  }

  // One piece [a, b] with the given options, certified as it is made, appended when good (as
  // the recursion's piece of scale `scale`); otherwise cut or shortened as Algorithm 1 says,
  // when scale > 0, or reported as failed.
  bool animate(double a, double b, const Eigen::VectorXd& q, const AnimationOptions& ao,
               double scale, double hit) {
    // Certify each new stretch of the walk as it is made (joined to the walk so far), so a
    // colliding piece stops where it collides. Each stretch is measured afresh: carried over
    // a swaying walk, the pairs' approach bounds add up its back-and-forth motion and would ask
    // for more measurements, not fewer.
    collision::Contact closest = out.min_clearance;
    auto certify = [&](const WalkTrajectory& t, size_t begin, size_t end, std::string& why) {
      if (planning::Progress* p = stop.progress())
        p->samples = samples_before + static_cast<long>(out.trajectory.samples.size() + end);
      if (stop()) {  // the recursion reports it
        why = "stopped";
        return static_cast<long>(end) - 1;
      }
      std::vector<Eigen::VectorXd> qs;
      const bool joined = begin > 0 || !out.trajectory.samples.empty();
      if (joined)
        qs.push_back(begin > 0 ? t.samples[begin - 1].q : out.trajectory.samples.back().q);
      for (size_t i = begin; i < end; ++i) qs.push_back(t.samples[i].q);
      collision::SegmentCheckOptions so;
      so.margin = o.margin;
      const auto c = collision::checkTrajectory(cm, rd, cd, qs, so);
      if (c.closest.distance < closest.distance) closest = c.closest;
      if (c.free) return -1L;
      why = "collision " + c.contact.first + " - " + c.contact.second;
      // Segment i ends at qs[i + 1]; qs[0] is sample begin - 1 when joined.
      const long k = static_cast<long>(begin) + static_cast<long>(c.t) + (joined ? 0 : 1);
      return std::clamp(k, 0L, static_cast<long>(end) - 1);
    };
    const PieceResult piece = animatePiece(cm.robotPtr(), path, a, b, q, wp, gains, ao, certify);
    if (piece.ok) {
      for (const auto& st : piece.trajectory.steps)
        out.min_step_ratio =
            std::min(out.min_step_ratio, (st.t_land - st.t_lift) / wp.single_support);
      out.trajectory.append(piece.trajectory);
      out.min_clearance = closest;
      ++out.pieces;
      spans.push_back({a, b, scale, hit});
      return true;
    }
    const std::string& why = piece.message;
    if (scale <= 0) {
      out.message = why;
      return false;
    }
    // Path parameter where it failed: the strides are halved on that side of the cut only.
    const double where = piece.trajectory.samples.empty() ? a : piece.trajectory.samples.back().s;
    const bool can_cut = b - a >= 2 * o.min_piece, can_shorten = scale > o.min_step_scale;
    if (!can_cut && !can_shorten) {
      out.message = "cannot animate the sliding path between s = " + fmt(a) + " and " + fmt(b) +
                    ": " + why + " (shortest piece and strides)";
      return false;
    }
    const double shorter = std::max(0.5 * scale, o.min_step_scale);
    if (!can_cut) return run(a, b, q, shorter, where);
    ++out.cuts;
    if (planning::Progress* p = stop.progress()) p->cuts = out.cuts;
    const double mid = cutBetween(a, b);
    // A half that keeps the strides keeps the failure that shortened them, if it holds it.
    auto inside = [&](double lo, double hi) { return hit >= lo && hit <= hi ? hit : kNone; };
    if (!run(a, mid, q, where <= mid ? shorter : scale, where <= mid ? where : inside(a, mid)))
      return false;
    return run(mid, b, out.trajectory.samples.back().q, where >= mid ? shorter : scale,
               where >= mid ? where : inside(mid, b));
  }
};

}  // namespace

WalkResult animateSlidingPath(const collision::CollisionModel& cm,
                              const planning::SlidingPath& path, const Eigen::VectorXd& start,
                              const scene::WalkParameters& wp, const Algorithm1Options& o,
                              const planning::Termination& stop) {
  WalkResult out;
  const model::RobotModel& m = cm.robot();
  Algorithm1Options with_steps = o;
  if (with_steps.animation.step_overs.empty())  // a caller may have them from the scene
    with_steps.animation.step_overs = stepOvers(cm);
  model::RobotData d(m);
  model::forwardKinematics(m, d, start);
  PreviewParameters pp;
  pp.zc = model::centerOfMass(m, d).z();
  pp.dt = wp.dt;
  pp.preview = wp.preview;
  Recursion r{cm,
              path,
              wp,
              with_steps,
              stop,
              computePreviewGains(pp),
              model::RobotData(m),
              collision::CollisionData(cm),
              out,
              {},
              0};
  out.trajectory.dt = wp.dt;
  out.warm = !o.warm.empty() && r.warm(o.warm, start);
  out.ok = out.warm || r.run(0, path.length(), start, o.animation.step_scale, kNone);
  if (out.ok && !out.warm) out.profile = Recursion::strides(r.spans);
  if (out.ok && !out.warm && out.pieces > 1 && !stop()) {
    // The recursion stops on both feet at every cut. Consecutive pieces walked again as one,
    // each with its own strides, keep walking through; where such a walk is not certified, its
    // halves are tried, down to single pieces. Should a single piece then fail from its new
    // start, the recursion's walk stands.
    WalkResult pieces = std::move(out);
    const std::vector<Recursion::Span> spans = std::move(r.spans);
    r.samples_before = static_cast<long>(pieces.trajectory.samples.size());
    out = WalkResult{};
    out.trajectory.dt = wp.dt;
    if (r.join(spans, 0, spans.size() - 1, start)) {
      out.ok = true;
      out.cuts = pieces.cuts;
      out.profile = Recursion::strides(spans);
      if (out.pieces == 1) r.relax(spans, start);
    } else {
      out = std::move(pieces);
    }
  }
  if (out.ok) trimStandingEnd(m, out.trajectory, o.end_still);
  if (out.ok)
    out.message = "walk of " + fmt(out.trajectory.duration()) + " s, " +
                  std::to_string(out.trajectory.steps.size()) + " steps, " +
                  std::to_string(out.cuts) + " cuts";
  return out;
}

}  // namespace glissade::walk
