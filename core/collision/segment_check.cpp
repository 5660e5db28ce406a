#include "core/collision/segment_check.h"

#include <algorithm>
#include <limits>

#include "core/model/configuration.h"
#include "core/model/kinematics.h"

namespace glissade::collision {

namespace {

// Per-geometry displacement bound.
std::vector<double> bounds(const CollisionModel& model, const Eigen::VectorXd& dv) {
  std::vector<double> out;
  out.reserve(model.geometries().size());
  const bool ff = model.robot().free_flyer;
  const double v = ff ? dv.head<3>().norm() : 0.0;
  const double w = ff ? dv.segment<3>(3).norm() : 0.0;
  for (const auto& g : model.geometries()) {
    // Body twist (v, w): a point at lever r from the base moves at most |v| + |w| r.
    double b = v + w * g.base_lever;
    for (const auto& [iv, lever] : g.levers) b += std::abs(dv[iv]) * lever;
    out.push_back(b);
  }
  return out;
}

// A robot-obstacle or robot-robot pair.
struct Pair {
  int a, b;
  bool self;
  int index;          // in selfPairs() when self
  double rate = 0;    // upper bound on how fast its distance can shrink, per unit parameter
  double slack = -1;  // distance it may still close from the segment start (m); < 0: measure
};

}  // namespace

std::vector<double> displacementBounds(const CollisionModel& model, const Eigen::VectorXd& dv) {
  return bounds(model, dv);
}

SegmentCheckResult checkTrajectory(const CollisionModel& model, model::RobotData& rdata,
                                   CollisionData& cdata, const std::vector<Eigen::VectorXd>& qs,
                                   const SegmentCheckOptions& options) {
  const model::RobotModel& robot = model.robot();
  const auto& gs = model.geometries();
  std::vector<Pair> pairs;
  for (size_t g = 0; g < gs.size(); ++g)
    for (size_t k = 0; k < model.obstacles().size(); ++k)
      if (!model.skips(static_cast<int>(g), static_cast<int>(k)))
        pairs.push_back({static_cast<int>(g), static_cast<int>(k), false, -1});
  if (options.check_self)
    for (size_t i = 0; i < model.selfPairs().size(); ++i)
      pairs.push_back(
          {model.selfPairs()[i].first, model.selfPairs()[i].second, true, static_cast<int>(i)});
  // Conservative advancement per pair (Schwarzer, Saha and Latombe 2005): a pair measured at
  // distance d keeps a slack d - margin/2 that its approach rate (per unit parameter of the
  // current segment) uses up; it is measured again only when the slack runs out, so pairs far
  // from contact are measured once for the whole trajectory. Slack is kept relative to the
  // start of the current segment: certified on [0, slack / rate].
  SegmentCheckResult res;
  if (qs.empty()) return res;
  double closest_d = std::numeric_limits<double>::infinity();
  const Pair* closest = nullptr;
  auto name = [&](const Pair& p) -> Contact {
    const auto& links = robot.links;
    return {links[gs[p.a].link].name,
            p.self ? links[gs[p.b].link].name : model.obstacles()[p.b].name, p.self, closest_d};
  };
  const double obstacle_margin = std::max(options.margin, options.obstacle_margin);
  const size_t segments = std::max<size_t>(1, qs.size() - 1);
  for (size_t seg = 0; seg < segments; ++seg) {
    const Eigen::VectorXd& q0 = qs[seg];
    const Eigen::VectorXd& q1 = qs[std::min(seg + 1, qs.size() - 1)];
    const Eigen::VectorXd dv = model::difference(robot, q0, q1);
    const std::vector<double> rate = bounds(model, dv);
    for (Pair& p : pairs) {
      if (!p.self) {
        p.rate = rate[p.a];
        continue;
      }
      p.rate = 0;
      for (const auto& [iv, lever] : model.selfPairLevers()[p.index])
        p.rate += std::abs(dv[iv]) * lever;
    }
    auto safeUntil = [](const Pair& p) {
      if (p.slack < 0) return -1.0;  // never measured: measure now
      return p.rate > 0 ? p.slack / p.rate : std::numeric_limits<double>::infinity();
    };
    double t = 0;
    for (;;) {
      bool need = false;
      for (const Pair& p : pairs) need = need || safeUntil(p) <= t;
      if (!need) break;
      if (res.steps >= options.max_steps) {
        res.t = static_cast<double>(seg) + t;  // out of steps: not certified, no pair to blame
        return res;
      }
      ++res.steps;
      model::forwardKinematics(robot, rdata, t == 0 ? q0 : model::integrate(robot, q0, t * dv));
      updatePlacements(model, rdata, cdata);
      double next = 1;
      for (Pair& p : pairs) {
        if (safeUntil(p) > t) {
          next = std::min(next, safeUntil(p));
          continue;
        }
        const double margin = p.self ? options.margin : obstacle_margin;
        const double reach = p.rate * (1 - t) + margin;
        double d = p.self ? (cdata.centers[p.a] - cdata.centers[p.b]).norm() - gs[p.a].radius -
                                gs[p.b].radius
                          : obstacleDistanceLowerBound(model, cdata, p.a, p.b);
        if (d <= reach) {
          d = p.self ? selfDistance(model, cdata, p.a, p.b)
                     : obstacleDistance(model, cdata, p.a, p.b);
          if (d < closest_d) {
            closest_d = d;
            closest = &p;
          }
          if (d <= margin) {
            res.contact = name(p);
            res.closest = res.contact;
            res.t = static_cast<double>(seg) + t;
            return res;
          }
        }
        p.slack = d - 0.5 * margin + p.rate * t;
        next = std::min(next, safeUntil(p));
      }
      if (next >= 1) break;
      t = next;
    }
    for (Pair& p : pairs) p.slack -= p.rate;  // carried to the next segment's start
  }
  res.free = true;
  res.t = static_cast<double>(segments);
  if (closest) res.closest = name(*closest);
  return res;
}

SegmentCheckResult checkSegment(const CollisionModel& model, model::RobotData& rdata,
                                CollisionData& cdata, const Eigen::VectorXd& q0,
                                const Eigen::VectorXd& q1, const SegmentCheckOptions& options) {
  return checkTrajectory(model, rdata, cdata, {q0, q1}, options);
}

}  // namespace glissade::collision
