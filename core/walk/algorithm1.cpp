#include "core/walk/algorithm1.h"

#include <algorithm>

#include "core/collision/segment_check.h"
#include "core/io/format.h"
#include "core/model/kinematics.h"

namespace glissade::walk {

namespace {

using io::fmt;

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
  struct Span {
    double a, b, scale;
  };
  std::vector<Span> spans;  // the pieces animated, in order, with their stride scales
  long samples_before = 0;  // made by an earlier pass (progress counts work, so it only grows)

  // Animates [a, b] from q (the end of the walk so far) and appends it; false on failure.
  bool run(double a, double b, const Eigen::VectorXd& q, double scale) {
    if (stop()) {
      out.message = stop.cancelled() ? "cancelled" : "timeout during stage 2";
      return false;
    }
    AnimationOptions ao = o.animation;
    ao.step_scale = scale;
    return animate(a, b, q, ao, scale);
  }

  // Pieces k0..k1 walked as one from q, else each half (a new start at rest between them).
  bool join(const std::vector<Span>& spans, size_t k0, size_t k1, const Eigen::VectorXd& q) {
    AnimationOptions ao = o.animation;
    for (size_t k = k0; k <= k1; ++k) {
      ao.strides.s.push_back(spans[k].a);
      ao.strides.scale.push_back(spans[k].scale);
    }
    if (animate(spans[k0].a, spans[k1].b, q, ao, 0)) return true;
    if (k0 == k1 || stop()) return false;
    const size_t mid = (k0 + k1) / 2;
    return join(spans, k0, mid, q) && join(spans, mid + 1, k1, out.trajectory.samples.back().q);
  }

  // One piece [a, b] with the given options, certified as it is made, appended when good (as
  // the recursion's piece of scale `scale`); otherwise cut or shortened as Algorithm 1 says,
  // when scale > 0, or reported as failed.
  bool animate(double a, double b, const Eigen::VectorXd& q, const AnimationOptions& ao,
               double scale) {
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
      spans.push_back({a, b, scale});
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
    if (!can_cut) return run(a, b, q, shorter);
    ++out.cuts;
    if (planning::Progress* p = stop.progress()) p->cuts = out.cuts;
    const double mid = 0.5 * (a + b);
    if (!run(a, mid, q, where <= mid ? shorter : scale)) return false;
    return run(mid, b, out.trajectory.samples.back().q, where >= mid ? shorter : scale);
  }
};

}  // namespace

WalkResult animateSlidingPath(const collision::CollisionModel& cm,
                              const planning::SlidingPath& path, const Eigen::VectorXd& start,
                              const scene::WalkParameters& wp, const Algorithm1Options& o,
                              const planning::Termination& stop) {
  WalkResult out;
  const model::RobotModel& m = cm.robot();
  model::RobotData d(m);
  model::forwardKinematics(m, d, start);
  PreviewParameters pp;
  pp.zc = model::centerOfMass(m, d).z();
  pp.dt = wp.dt;
  pp.preview = wp.preview;
  Recursion r{cm,
              path,
              wp,
              o,
              stop,
              computePreviewGains(pp),
              model::RobotData(m),
              collision::CollisionData(cm),
              out,
              {},
              0};
  out.trajectory.dt = wp.dt;
  out.ok = r.run(0, path.length(), start, o.animation.step_scale);
  if (out.ok && out.pieces > 1 && !stop()) {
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
    } else {
      out = std::move(pieces);
    }
  }
  if (out.ok)
    out.message = "walk of " + fmt(out.trajectory.duration()) + " s, " +
                  std::to_string(out.trajectory.steps.size()) + " steps, " +
                  std::to_string(out.cuts) + " cuts";
  return out;
}

}  // namespace glissade::walk
