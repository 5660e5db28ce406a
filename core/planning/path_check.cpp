#include "core/planning/path_check.h"

#include <cmath>

#include "core/collision/queries.h"
#include "core/collision/segment_check.h"
#include "core/constraints/projector.h"
#include "core/constraints/stability.h"
#include "core/io/format.h"
#include "core/model/configuration.h"
#include "core/model/kinematics.h"
#include "core/planning/sliding_planner.h"

namespace glissade::planning {

namespace {

std::string fmtd(double v) {
  return io::fmt(v, 4);
}

}  // namespace

double goalError(const scene::Scene& sc, const model::RobotModel& m, model::RobotData& d,
                 const Eigen::VectorXd& q, std::string& what) {
  switch (sc.goal.kind) {
    case scene::Goal::Kind::kBase: {
      what = "base pose";
      const double dyaw = std::remainder(model::baseYaw(q) - sc.goal.base.yaw, 2 * M_PI);
      return std::max(
          {std::abs(q[0] - sc.goal.base.x), std::abs(q[1] - sc.goal.base.y), std::abs(dyaw)});
    }
    case scene::Goal::Kind::kConfiguration:
      what = "configuration";
      return model::distance(m, q, sc.goal.configuration) > 0.05 ? 1.0 : 0.0;
    case scene::Goal::Kind::kHand: {
      what = "hand point";
      model::forwardKinematics(m, d, q);
      const auto& h = m.hands.at(m.handIndex(sc.goal.hand));
      return (d.oMf[h.frame].translation() - sc.goal.position).norm();
    }
  }
  return 0;
}

PathCheck checkSlidingPath(const scene::Scene& sc, const collision::CollisionModel& cm,
                           const SlidingPath& path, const PathCheckOptions& o) {
  const model::RobotModel& m = cm.robot();
  PathCheck res;
  auto fail = [&](double at, std::string what) {
    res.ok = false;
    res.at = at;
    res.violation = "s = " + fmtd(at) + ": " + what;
    return res;
  };
  if (path.size() == 0) return fail(0, "empty path");
  const double d0 = model::distance(m, path.configurations.front(), sc.start_configuration);
  if (d0 > o.start_tolerance)
    return fail(
        0, "path does not start at the scene's start (configuration distance " + fmtd(d0) + ")");
  model::RobotData rd(m);
  std::string goal_what;
  const double ge = goalError(sc, m, rd, path.configurations.back(), goal_what);
  if (ge > o.goal_tolerance)
    return fail(path.length(),
                "path does not end at the goal: " + goal_what + " off by " + fmtd(ge));

  constraints::Projector stability(
      cm.robotPtr(),
      {{constraints::staticStability(m, path.configurations.front(), sc.walk.duck), true}});
  collision::CollisionData cd(cm);
  res.min_clearance = std::numeric_limits<double>::infinity();
  std::vector<collision::Contact> contacts;
  for (size_t i = 0; i < path.size(); ++i) {
    const Eigen::VectorXd& q0 = path.configurations[i];
    const bool last = i + 1 == path.size();
    const Eigen::VectorXd dv =
        last ? Eigen::VectorXd::Zero(m.nv) : model::difference(m, q0, path.configurations[i + 1]);
    double motion = 0;
    for (double b : collision::displacementBounds(cm, dv)) motion = std::max(motion, b);
    const int n = last ? 1 : std::max(1, static_cast<int>(std::ceil(motion / o.max_motion)));
    const double s0 = path.s[i], ds = last ? 0.0 : path.s[i + 1] - path.s[i];
    for (int k = 0; k < n; ++k) {
      const double t = static_cast<double>(k) / n, s = s0 + t * ds;
      const Eigen::VectorXd q = k == 0 ? q0 : model::integrate(m, q0, t * dv);
      ++res.samples;
      if (const int j = model::jointOutsideLimits(m, q, 1e-9); j >= 0)
        return fail(s, "joint " + m.q_names[j] + " = " + fmtd(q[j]) + " outside [" +
                           fmtd(m.lower[j]) + ", " + fmtd(m.upper[j]) + "]");
      std::string worst;
      const double r = stability.residual(q, &worst);
      res.max_residual = std::max(res.max_residual, k == 0 ? r : 0.0);
      if (r > (k == 0 ? o.tolerance : o.between))
        return fail(s, "constraint '" + worst + "' residual " + fmtd(r) +
                           (k == 0 ? " at row " + std::to_string(i + 2) : " between rows"));
      model::forwardKinematics(m, rd, q);
      collision::updatePlacements(cm, rd, cd);
      contacts.clear();
      if (collision::inCollision(cm, cd, &contacts))
        return fail(s, "collision " + describeContacts(contacts));
      if (k == 0)
        res.min_clearance =
            std::min(res.min_clearance, collision::minimumDistance(cm, cd).distance);
    }
  }
  return res;
}

}  // namespace glissade::planning
