#include "core/walk/walk_planner.h"

#include <chrono>
#include <limits>

#include "core/collision/queries.h"
#include "core/model/kinematics.h"
#include "core/walk/multibody_zmp.h"

namespace glissade::walk {

std::pair<double, size_t> fillMultibodyZmp(const model::RobotModel& m, WalkTrajectory& traj) {
  std::vector<Eigen::VectorXd> qs;
  qs.reserve(traj.samples.size());
  for (const auto& s : traj.samples) qs.push_back(s.q);
  const std::vector<Eigen::Vector2d> zmp = multibodyZmp(m, qs, traj.dt);
  const Eigen::Vector2d sole = m.feet[model::kLeft].sole_size;
  std::pair<double, size_t> worst{std::numeric_limits<double>::infinity(), 0};
  for (size_t k = 0; k < zmp.size(); ++k) {
    traj.samples[k].zmp = zmp[k];
    const double margin = polygonMargin(supportPolygon(traj.samples[k], sole), zmp[k]);
    if (margin < worst.first) worst = {margin, k};
  }
  return worst;
}

WalkPlan planWalk(const collision::CollisionModel& cm, const planning::SlidingPath& path,
                  const Eigen::VectorXd& start, const scene::WalkParameters& wp,
                  const WalkPlanOptions& o, const planning::Termination& stop) {
  const auto t0 = std::chrono::steady_clock::now();
  WalkResult r = animateSlidingPath(cm, path, start, wp, o.algorithm, stop);
  WalkPlan p;
  p.ok = r.ok;
  p.status = r.ok               ? planning::Status::kSolved
             : stop.cancelled() ? planning::Status::kCancelled
             : stop()           ? planning::Status::kTimeout
                                : planning::Status::kFailed;
  p.message = r.message;
  p.cuts = r.cuts;
  p.pieces = r.pieces;
  p.min_step_ratio = r.min_step_ratio;
  p.trajectory = std::move(r.trajectory);
  if (p.ok) {
    const model::RobotModel& m = cm.robot();
    const auto [margin, k] = fillMultibodyZmp(m, p.trajectory);
    p.min_zmp_margin = margin;
    p.min_zmp_margin_t = p.trajectory.samples[k].t;
    model::RobotData rd(m);
    collision::CollisionData cd(cm);
    p.min_clearance.distance = std::numeric_limits<double>::infinity();
    const auto& samples = p.trajectory.samples;
    const size_t every = std::max<long>(1, std::lround(o.clearance_every / p.trajectory.dt));
    for (size_t i = 0; i < samples.size(); i += every) {
      model::forwardKinematics(m, rd, samples[i].q);
      collision::updatePlacements(cm, rd, cd);
      const collision::Contact c = collision::minimumDistance(cm, cd);
      if (c.distance < p.min_clearance.distance) p.min_clearance = c;
    }
  }
  p.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return p;
}

}  // namespace glissade::walk
