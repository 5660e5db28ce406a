#include "core/planning/walk_time.h"

#include <algorithm>
#include <cmath>

#include "core/model/configuration.h"

namespace glissade::planning {

namespace {

double over(double x, double rate) {
  return x == 0 ? 0.0 : rate > 0 ? std::abs(x) / rate : INFINITY;
}

// Time to advance `along` while the base turns `turn` (>= 0), a step pair advancing what its
// inward and its outward step each allow (walk_time.h).
double alongTime(const WalkRates& r, double along, double turn) {
  if (turn == 0) return over(along, along >= 0 ? r.forward : r.backward);
  if (along == 0) return over(turn, r.turn);
  const double a = std::abs(along), stride = (along > 0 ? r.forward : r.backward) * r.step;
  const double pair =
      std::min(stride, r.inward * a / turn) + std::min(stride, r.outward * a / turn);
  return pair > 0 ? 2 * r.step * a / pair : INFINITY;
}

}  // namespace

WalkRates walkRates(const model::Gait& g) {
  const double t = g.single_support + g.double_support;
  if (t <= 0) return {};
  WalkRates r;
  r.forward = std::max(g.step_x[1], 0.0) / t;
  r.backward = std::max(-g.step_x[0], 0.0) / t;
  r.sideways = 0.5 * (g.step_y[1] - g.step_y[0]) / t;
  r.step = t;
  r.inward = std::max(g.step_yaw[1], 0.0);
  r.outward = std::max(-g.step_yaw[0], 0.0);
  r.turn = (r.inward + r.outward) / (2 * t);
  return r;
}

double walkTime(const WalkRates& r, const Eigen::VectorXd& q0, const Eigen::VectorXd& q1) {
  return walkTime(r, q1.head<2>() - q0.head<2>(), model::baseYaw(q0), model::baseYaw(q1));
}

double walkTime(const WalkRates& r, const Eigen::Vector2d& d, double y0, double y1) {
  const double turn = std::remainder(y1 - y0, 2 * M_PI);
  const double heading = y0 + 0.5 * turn;
  const double along = std::cos(heading) * d.x() + std::sin(heading) * d.y();
  const double across = -std::sin(heading) * d.x() + std::cos(heading) * d.y();
  return std::max(alongTime(r, along, std::abs(turn)), over(across, r.sideways));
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
