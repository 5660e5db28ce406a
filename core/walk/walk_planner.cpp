#include "core/walk/walk_planner.h"

#include <chrono>

#include "core/walk/multibody_zmp.h"

namespace glissade::walk {

WalkPlan planWalk(const collision::CollisionModel& cm, const planning::SlidingPath& path,
                  const Eigen::VectorXd& start, const scene::WalkParameters& wp,
                  const WalkPlanOptions& o, const planning::Termination& stop) {
  const auto t0 = std::chrono::steady_clock::now();
  if (planning::Progress* pr = stop.progress()) {
    pr->stage = 2;
    pr->samples = 0;
  }
  WalkResult r = animateSlidingPath(cm, path, start, wp, o.algorithm, stop);
  WalkPlan p;
  p.ok = r.ok;
  p.status = r.ok               ? planning::Status::kSolved
             : stop.cancelled() ? planning::Status::kCancelled
             : stop()           ? planning::Status::kTimeout
                                : planning::Status::kFailed;
  p.message = r.message;
  p.cuts = r.cuts;
  p.relaxed = r.relaxed;
  p.pieces = r.pieces;
  p.min_step_ratio = r.min_step_ratio;
  p.trajectory = std::move(r.trajectory);
  p.min_clearance = r.min_clearance;
  p.profile = std::move(r.profile);
  p.warm = r.warm;
  if (p.ok) {
    // Each piece filled its samples' multibody ZMP (it checks them); pieces join at rest.
    const auto [margin, k] = minZmpMargin(cm.robot(), p.trajectory);
    p.min_zmp_margin = margin;
    p.min_zmp_margin_t = p.trajectory.samples[k].t;
    p.quality = measureQuality(cm.robot(), path, p.trajectory, wp);
  }
  p.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return p;
}

}  // namespace glissade::walk
