#include "core/planning/reach.h"

#include <algorithm>
#include <cmath>

#include "core/io/format.h"
#include "core/model/configuration.h"
#include "core/model/kinematics.h"

namespace glissade::planning {

namespace {

using io::fmt;

std::string basePoseOutside(const scene::PlannerParameters& p, double x, double y, double yaw,
                            const std::string& what) {
  constexpr double tol = 1e-9;
  if (x < p.bounds_lo.x() - tol || x > p.bounds_hi.x() + tol || y < p.bounds_lo.y() - tol ||
      y > p.bounds_hi.y() + tol)
    return what + " base (" + fmt(x) + ", " + fmt(y) + ") is outside planner.bounds [" +
           fmt(p.bounds_lo.x()) + ", " + fmt(p.bounds_lo.y()) + ", " + fmt(p.bounds_hi.x()) + ", " +
           fmt(p.bounds_hi.y()) + "]";
  const double a = std::remainder(yaw, 2 * M_PI);
  if (a < p.yaw_lo - tol || a > p.yaw_hi + tol)
    return what + " base yaw " + fmt(a) + " rad is outside planner.yaw [" + fmt(p.yaw_lo) + ", " +
           fmt(p.yaw_hi) + "]";
  return "";
}

}  // namespace

double chainReach(const model::RobotModel& m, int frame) {
  double r = m.frames[frame].placement.translation().norm();
  for (int l = m.frames[frame].link; l >= 0 && m.links[l].parent >= 0; l = m.links[l].parent) {
    const model::Link& link = m.links[l];
    r += link.placement.translation().norm();
    if (link.joint_type == model::JointType::Prismatic) {
      const auto [lo, hi] = m.jointRange(l);
      r += std::max(std::abs(lo), std::abs(hi));
    }
  }
  return r;
}

double handExtent(const model::RobotModel& m, int hand) {
  const model::Hand& h = m.hands.at(hand);
  model::RobotData d(m);
  model::forwardKinematics(m, d, m.half_sitting);
  const Eigen::Vector3d point = d.oMf[h.frame].translation();
  double most = 0;
  for (int l : m.subtree[h.link])
    for (const model::Geometry& g : m.links[l].collisions)
      for (const Eigen::Vector3d& p : g.points())
        most = std::max(most, (d.oMl[l] * p - point).norm());
  return most;
}

std::string startOutsideRegion(const scene::Scene& s, const Eigen::VectorXd& q) {
  return basePoseOutside(s.planner, q[0], q[1], model::baseYaw(q), "start");
}

std::string goalOutsideRegion(const scene::Scene& s) {
  const scene::Goal& g = s.goal;
  const model::RobotModel& m = *s.robot;
  switch (g.kind) {
    case scene::Goal::Kind::kBase:
      return basePoseOutside(s.planner, g.base.x, g.base.y, g.base.yaw, "goal");
    case scene::Goal::Kind::kConfiguration:
      return basePoseOutside(s.planner, g.configuration[0], g.configuration[1],
                             model::baseYaw(g.configuration), "goal");
    case scene::Goal::Kind::kHand:
      break;
  }
  const model::Hand& hand = m.hands[m.handIndex(g.hand)];
  const double arm = chainReach(m, hand.frame);
  const double leg = std::max(chainReach(m, m.feet[model::kLeft].frame),
                              chainReach(m, m.feet[model::kRight].frame));
  const Eigen::Vector3d lo(s.planner.bounds_lo.x(), s.planner.bounds_lo.y(), 0);
  const Eigen::Vector3d hi(s.planner.bounds_hi.x(), s.planner.bounds_hi.y(), leg);
  const double gap = (g.position - g.position.cwiseMax(lo).cwiseMin(hi)).norm() - arm;
  if (gap <= 0) return "";
  return "hand target (" + fmt(g.position.x()) + ", " + fmt(g.position.y()) + ", " +
         fmt(g.position.z()) + ") is " + fmt(gap) + " m beyond the reach of hand '" + g.hand +
         "': it is at most " + fmt(arm) + " m from the base, and the base stays within " +
         "planner.bounds and " + fmt(leg) + " m of the floor";
}

}  // namespace glissade::planning
