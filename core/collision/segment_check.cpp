#include "core/collision/segment_check.h"

#include <algorithm>
#include <limits>

#include "core/model/configuration.h"
#include "core/model/kinematics.h"

namespace glissade::collision {

namespace {

// Per-geometry displacement bound; `translation` false drops the base's linear part, which
// moves every geometry alike and so cannot bring two robot shapes closer.
std::vector<double> bounds(const CollisionModel& model, const Eigen::VectorXd& dv,
                           bool translation) {
  std::vector<double> out;
  out.reserve(model.geometries().size());
  const bool ff = model.robot().free_flyer;
  const double v = ff && translation ? dv.head<3>().norm() : 0.0;
  const double w = ff ? dv.segment<3>(3).norm() : 0.0;
  for (const auto& g : model.geometries()) {
    // Body twist (v, w): a point at lever r from the base moves at most |v| + |w| r.
    double b = v + w * g.base_lever;
    for (const auto& [iv, lever] : g.levers) b += std::abs(dv[iv]) * lever;
    out.push_back(b);
  }
  return out;
}

// A robot-obstacle or robot-robot pair, certified free on [0, t_safe].
struct Pair {
  int a, b;
  bool self;
  double rate;  // upper bound on how fast the pair's distance can shrink, per unit t
  double t_safe = 0;
};

}  // namespace

std::vector<double> displacementBounds(const CollisionModel& model, const Eigen::VectorXd& dv) {
  return bounds(model, dv, true);
}

SegmentCheckResult checkSegment(const CollisionModel& model, model::RobotData& rdata,
                                CollisionData& cdata, const Eigen::VectorXd& q0,
                                const Eigen::VectorXd& q1, const SegmentCheckOptions& options) {
  const model::RobotModel& robot = model.robot();
  const Eigen::VectorXd dv = model::difference(robot, q0, q1);
  const std::vector<double> rate = bounds(model, dv, true);
  const std::vector<double> rate_self = bounds(model, dv, false);
  const auto& gs = model.geometries();
  std::vector<Pair> pairs;
  for (size_t g = 0; g < gs.size(); ++g)
    for (size_t k = 0; k < model.obstacles().size(); ++k)
      pairs.push_back({static_cast<int>(g), static_cast<int>(k), false, rate[g]});
  if (options.check_self)
    for (const auto& [a, b] : model.selfPairs())
      pairs.push_back({a, b, true, rate_self[a] + rate_self[b]});

  // Conservative advancement per pair (Schwarzer, Saha and Latombe 2005): a pair at distance d
  // whose points approach at most at `rate` stays above margin / 2 until t + (d - margin/2) / rate.
  // Only the pairs whose certificate has run out are evaluated again.
  const double half = 0.5 * options.margin;
  SegmentCheckResult res;
  double t = 0;
  while (res.steps < options.max_steps) {
    ++res.steps;
    model::forwardKinematics(robot, rdata, t == 0 ? q0 : model::integrate(robot, q0, t * dv));
    updatePlacements(model, rdata, cdata);
    const double remaining = 1 - t;
    double next = 1;
    for (Pair& p : pairs) {
      if (p.t_safe > t) {
        next = std::min(next, p.t_safe);
        continue;
      }
      const double reach = p.rate * remaining + options.margin;
      double d = p.self ? (cdata.centers[p.a] - cdata.centers[p.b]).norm() - gs[p.a].radius -
                              gs[p.b].radius
                        : obstacleDistanceLowerBound(model, cdata, p.a, p.b);
      if (d <= reach) {
        d = p.self ? selfDistance(model, cdata, p.a, p.b)
                   : obstacleDistance(model, cdata, p.a, p.b);
        if (d <= options.margin) {
          const auto& links = robot.links;
          res.contact = {links[gs[p.a].link].name,
                         p.self ? links[gs[p.b].link].name : model.obstacles()[p.b].name, p.self,
                         d};
          res.t = t;
          return res;
        }
      }
      p.t_safe = p.rate > 0 ? t + (d - half) / p.rate : 1.0;
      if (p.t_safe >= 1) p.t_safe = 1;
      next = std::min(next, p.t_safe);
    }
    if (next >= 1) {
      res.free = true;
      res.t = 1;
      return res;
    }
    t = next;
  }
  res.t = t;  // out of steps: not certified, no pair to blame
  return res;
}

}  // namespace glissade::collision
