#include "core/walk/algorithm1.h"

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

  // Animates [a, b] from q (the end of the walk so far) and appends it; false on failure.
  bool run(double a, double b, const Eigen::VectorXd& q) {
    if (stop()) {
      out.message = stop.cancelled() ? "cancelled" : "timeout during stage 2";
      return false;
    }
    PieceResult piece = animatePiece(cm.robotPtr(), path, a, b, q, wp, gains, o.animation);
    std::string why = piece.message;
    if (piece.ok) {
      std::vector<Eigen::VectorXd> qs;
      if (!out.trajectory.samples.empty()) qs.push_back(out.trajectory.samples.back().q);
      for (const auto& s : piece.trajectory.samples) qs.push_back(s.q);
      collision::SegmentCheckOptions so;
      so.margin = o.margin;
      const auto c = collision::checkTrajectory(cm, rd, cd, qs, so);
      if (c.free) {
        for (const auto& st : piece.trajectory.steps)
          out.min_step_ratio =
              std::min(out.min_step_ratio, (st.t_land - st.t_lift) / wp.single_support);
        out.trajectory.append(piece.trajectory);
        ++out.pieces;
        return true;
      }
      why = "collision " + c.contact.first + " - " + c.contact.second;
    }
    if (b - a < 2 * o.min_piece) {
      out.message = "cannot animate the sliding path between s = " + fmt(a) + " and " + fmt(b) +
                    ": " + why + " (piece below the minimum length)";
      return false;
    }
    ++out.cuts;
    const double mid = 0.5 * (a + b);
    if (!run(a, mid, q)) return false;
    return run(mid, b, out.trajectory.samples.back().q);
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
              out};
  out.trajectory.dt = wp.dt;
  out.ok = r.run(0, path.length(), start);
  if (out.ok)
    out.message = "walk of " + fmt(out.trajectory.duration()) + " s, " +
                  std::to_string(out.trajectory.steps.size()) + " steps, " +
                  std::to_string(out.cuts) + " cuts";
  return out;
}

}  // namespace glissade::walk
