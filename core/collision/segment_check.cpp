#include "core/collision/segment_check.h"

#include <limits>

#include "core/model/configuration.h"
#include "core/model/kinematics.h"

namespace glissade::collision {

std::vector<double> displacementBounds(const CollisionModel& model, const Eigen::VectorXd& dv) {
  std::vector<double> bounds;
  bounds.reserve(model.geometries().size());
  const bool ff = model.robot().free_flyer;
  for (const auto& g : model.geometries()) {
    // Body twist (v, w): a point at lever r from the base moves at most |v| + |w| r.
    double b = ff ? dv.head<3>().norm() + dv.segment<3>(3).norm() * g.base_lever : 0.0;
    for (const auto& [iv, lever] : g.levers) b += std::abs(dv[iv]) * lever;
    bounds.push_back(b);
  }
  return bounds;
}

SegmentCheckResult checkSegment(const CollisionModel& model, model::RobotData& rdata,
                                CollisionData& cdata, const Eigen::VectorXd& q0,
                                const Eigen::VectorXd& q1, const SegmentCheckOptions& options) {
  const model::RobotModel& robot = model.robot();
  const Eigen::VectorXd dv = model::difference(robot, q0, q1);
  const std::vector<double> rate = displacementBounds(model, dv);
  const auto& gs = model.geometries();
  const auto& links = robot.links;
  const int nk = static_cast<int>(model.obstacles().size());
  SegmentCheckResult res;
  double t = 0;
  while (res.steps < options.max_steps) {
    ++res.steps;
    model::forwardKinematics(robot, rdata, t == 0 ? q0 : model::integrate(robot, q0, t * dv));
    updatePlacements(model, rdata, cdata);
    const double remaining = 1 - t;
    double step = remaining;
    // Free until t + d / rate for a pair at distance d whose points approach at most at `rate`.
    auto consider = [&](double d, double r, const Contact& c) {
      if (d <= options.margin) {
        res.contact = c;
        res.contact.distance = d;
        return false;
      }
      if (r > 0) step = std::min(step, d / r);
      return true;
    };
    for (size_t g = 0; g < gs.size(); ++g) {
      const int gi = static_cast<int>(g);
      const double reach = rate[g] * remaining + options.margin;
      for (int k = 0; k < nk; ++k) {
        if (obstacleDistanceLowerBound(model, cdata, gi, k) > reach) continue;
        if (!consider(obstacleDistance(model, cdata, gi, k), rate[g],
                      {links[gs[g].link].name, model.obstacles()[k].name, false, 0})) {
          res.t = t;
          return res;
        }
      }
    }
    if (options.check_self) {
      for (const auto& [a, b] : model.selfPairs()) {
        const double r = rate[a] + rate[b];
        const double lb =
            (cdata.centers[a] - cdata.centers[b]).norm() - gs[a].radius - gs[b].radius;
        if (lb > r * remaining + options.margin) continue;
        if (!consider(selfDistance(model, cdata, a, b), r,
                      {links[gs[a].link].name, links[gs[b].link].name, true, 0})) {
          res.t = t;
          return res;
        }
      }
    }
    if (step >= remaining) {
      res.free = true;
      res.t = 1;
      return res;
    }
    t += step;
  }
  res.t = t;  // out of steps: not certified, no pair to blame
  return res;
}

}  // namespace glissade::collision
