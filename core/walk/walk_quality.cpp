#include "core/walk/walk_quality.h"

#include <cmath>

#include "core/model/configuration.h"

namespace glissade::walk {

namespace {

Eigen::Vector2d baseXy(const Eigen::VectorXd& q) {
  return q.head<2>();
}

// Interior double-support intervals longer than one step period: the feet stand still for
// longer than the gait ever keeps them, so the robot has stopped.
int countStops(const WalkTrajectory& w, const scene::WalkParameters& wp) {
  const double step = wp.single_support + wp.double_support;
  int stops = 0;
  size_t i = 0;
  const size_t n = w.samples.size();
  while (i < n) {
    if (w.samples[i].support != Support::kDouble) {
      ++i;
      continue;
    }
    size_t j = i;
    while (j + 1 < n && w.samples[j + 1].support == Support::kDouble) ++j;
    const bool interior = i > 0 && j + 1 < n;
    if (interior && w.samples[j].t - w.samples[i].t > step) ++stops;
    i = j + 1;
  }
  return stops;
}

}  // namespace

WalkQuality measureQuality(const model::RobotModel& m, const planning::SlidingPath& path,
                           const WalkTrajectory& walk, const scene::WalkParameters& wp) {
  WalkQuality q;
  if (!m.free_flyer || path.configurations.empty()) return q;
  const auto& c = path.configurations;
  q.straight_distance = (baseXy(c.back()) - baseXy(c.front())).norm();
  q.base_path_length = model::baseArc(c, 0, static_cast<int>(c.size()) - 1).back();
  const double duration = walk.duration();
  q.walk_speed = duration > 0 ? q.straight_distance / duration : 0;
  q.stops = countStops(walk, wp);
  const std::vector<bool> leg = m.onFootChains();
  for (size_t l = 0; l < m.links.size(); ++l) {
    const auto& link = m.links[l];
    if (link.idx_q < 0 || link.joint_type == model::JointType::FreeFlyer || leg[l]) continue;
    for (size_t k = 1; k < walk.samples.size(); ++k)
      q.upper_body_motion +=
          std::abs(walk.samples[k].q[link.idx_q] - walk.samples[k - 1].q[link.idx_q]);
  }
  for (const Step& s : walk.steps) {
    const Eigen::Vector2d d(s.to.x - s.from.x, s.to.y - s.from.y);
    const Eigen::Vector2d forward(std::cos(s.from.yaw), std::sin(s.from.yaw));
    const double along = d.dot(forward), across = d.x() * forward.y() - d.y() * forward.x();
    if (std::abs(across) > std::abs(along)) q.sideways_distance += 0.5 * d.norm();
  }
  return q;
}

}  // namespace glissade::walk
