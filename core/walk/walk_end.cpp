#include "core/walk/walk_end.h"

#include "core/model/kinematics.h"

namespace glissade::walk {

double trimStandingEnd(const model::RobotModel& m, WalkTrajectory& walk, double tolerance) {
  std::vector<WalkSample>& s = walk.samples;
  if (s.size() < 2 || tolerance <= 0) return 0;
  const WalkSample& last = s.back();
  model::RobotData at_end(m), here(m);
  model::forwardKinematics(m, at_end, last.q);
  auto moves = [&](const WalkSample& w) {
    model::forwardKinematics(m, here, w.q);
    return model::largestPointMove(m, here, at_end) > tolerance;
  };
  size_t keep = s.size() - 1;  // the first sample of the still tail
  while (keep > 0) {
    const WalkSample& w = s[keep - 1];
    if (w.support != Support::kDouble || (w.zmp_ref - last.zmp_ref).norm() > 1e-9 || moves(w))
      break;
    --keep;
  }
  const double cut = last.t - s[keep].t;
  s.resize(keep + 1);
  return cut;
}

}  // namespace glissade::walk
