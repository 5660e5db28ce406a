#include "core/planning/walk_time.h"

#include <algorithm>
#include <cmath>

#include "core/model/configuration.h"

namespace glissade::planning {

WalkRates walkRates(const model::Gait& g) {
  const double t = g.single_support + g.double_support;
  if (t <= 0) return {};
  return {std::max(g.step_x[1], 0.0) / t, std::max(-g.step_x[0], 0.0) / t,
          0.5 * (g.step_y[1] - g.step_y[0]) / t, 0.25 * (g.step_yaw[1] - g.step_yaw[0]) / t};
}

double walkTime(const WalkRates& r, const Eigen::VectorXd& q0, const Eigen::VectorXd& q1) {
  return walkTime(r, q1.head<2>() - q0.head<2>(), model::baseYaw(q0), model::baseYaw(q1));
}

double walkTime(const WalkRates& r, const Eigen::Vector2d& d, double y0, double y1) {
  const double turn = std::remainder(y1 - y0, 2 * M_PI);
  const double heading = y0 + 0.5 * turn;
  const double along = std::cos(heading) * d.x() + std::sin(heading) * d.y();
  const double across = -std::sin(heading) * d.x() + std::cos(heading) * d.y();
  auto over = [](double x, double rate) {
    return x == 0 ? 0.0 : rate > 0 ? std::abs(x) / rate : INFINITY;
  };
  return std::max({over(along, along >= 0 ? r.forward : r.backward), over(across, r.sideways),
                   over(turn, r.turn)});
}

double walkTime(const WalkRates& r, const std::vector<Eigen::VectorXd>& path) {
  double t = 0;
  for (size_t k = 1; k < path.size(); ++k) t += walkTime(r, path[k - 1], path[k]);
  return t;
}

double directWalkTime(const WalkRates& r, const Eigen::VectorXd& q0, const Eigen::VectorXd& q1) {
  const Eigen::Vector2d d = q1.head<2>() - q0.head<2>();
  if (r.turn <= 0 || d.norm() < 1e-9) return walkTime(r, q0, q1);
  const double way = std::atan2(d.y(), d.x());
  const double y0 = model::baseYaw(q0), y1 = model::baseYaw(q1);
  const double turns =
      std::abs(std::remainder(way - y0, 2 * M_PI)) + std::abs(std::remainder(y1 - way, 2 * M_PI));
  const double facing = turns / r.turn + (r.forward > 0 ? d.norm() / r.forward : INFINITY);
  return std::min(facing, walkTime(r, q0, q1));
}

}  // namespace glissade::planning
