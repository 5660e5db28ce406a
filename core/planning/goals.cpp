#include "core/planning/goals.h"

#include <algorithm>
#include <cmath>

#include "core/constraints/stability.h"
#include "core/io/format.h"
#include "core/model/configuration.h"
#include "core/planning/sliding_planner.h"
#include "core/planning/walk_time.h"

namespace glissade::planning {

namespace {

using io::fmt;

using scene::Goal;

constexpr double kApproachSigma = 0.6;  // rad around the way from the start to the target

GoalSet single(Manifold& mf, Eigen::VectorXd q, const std::string& what) {
  GoalSet out;
  const auto res = mf.projector().project(q);
  if (!res.success) {
    out.message = what + " is not statically stable: " + res.worst + " residual " +
                  fmt(res.residual) + " after projection";
    return out;
  }
  if (const auto c = mf.contacts(q); !c.empty()) {
    out.message = what + " is in collision: " + describeContacts(c);
    return out;
  }
  if (std::string why; !mf.roomy(q, why)) {
    out.message = what + " is too close: " + why;
    return out;
  }
  if (const std::string why = mf.overloaded(q); !why.empty()) {
    out.message = what + ": " + why;
    return out;
  }
  out.ok = true;
  out.configurations.push_back(q);
  return out;
}

// The required levels with the reference posture (every one-dof joint at half-sitting) as a
// soft level below them: a goal reached from a random posture relaxes toward the reference in
// the null space of stability and the hand task.
constraints::Projector naturalPosture(const model::RobotModelPtr& robot,
                                      const constraints::Projector& p) {
  const model::RobotModel& m = *robot;
  std::vector<int> joints;
  for (size_t l = 0; l < m.links.size(); ++l)
    if (m.links[l].idx_q >= 0 && m.links[l].joint_type != model::JointType::FreeFlyer)
      joints.push_back(static_cast<int>(l));
  std::vector<constraints::Level> levels = p.levels();
  levels.push_back({{constraints::lockedJoints(m, joints, m.half_sitting, "posture")}, false});
  constraints::ProjectorOptions o = p.options();
  o.soft_iterations = 30;
  o.max_iterations = std::max(o.max_iterations, 2 * o.soft_iterations + 20);
  return constraints::Projector(robot, std::move(levels), o);
}

GoalSet handGoals(const scene::Scene& sc, const Eigen::VectorXd& start, Manifold& mf, int count,
                  int attempts, double spread, std::mt19937_64& rng, const Termination& stop,
                  double heading_share) {
  const model::RobotModel& m = mf.robot();
  const Goal& g = sc.goal;
  GoalSet out;
  const int hand = m.handIndex(g.hand);
  std::optional<Eigen::Matrix3d> rot;
  if (g.rpy)
    rot = (Eigen::AngleAxisd((*g.rpy)[2], Eigen::Vector3d::UnitZ()) *
           Eigen::AngleAxisd((*g.rpy)[1], Eigen::Vector3d::UnitY()) *
           Eigen::AngleAxisd((*g.rpy)[0], Eigen::Vector3d::UnitX()))
              .toRotationMatrix();
  std::vector<constraints::Level> levels = mf.projector().levels();
  levels.push_back({constraints::handTask(m, hand, g.position, rot), true});
  Manifold reach(mf.collisionModel(), levels, mf.options());
  constraints::Projector natural = naturalPosture(sc.robot, reach.projector());
  std::uniform_real_distribution<double> u(-1, 1);
  std::normal_distribution<double> normal(0, 1);
  const double approach = std::atan2(g.position.y() - start[1], g.position.x() - start[0]);
  const Eigen::VectorXd spreads = Eigen::VectorXd::Constant(m.nq, spread);
  double best = std::numeric_limits<double>::infinity();
  std::string best_name, last_contact;
  int reached = 0;
  bool overloads = false;  // a configuration failed for the load it puts on a joint
  std::vector<bool> free_joint = m.onFootChains();  // neither a leg nor the hand's chain
  for (int l = m.hands[hand].link; l >= 0; l = m.links[l].parent) free_joint[l] = true;
  for (size_t l = 0; l < m.links.size(); ++l)
    free_joint[l] = !free_joint[l] && m.links[l].idx_q >= 0 &&
                    m.links[l].joint_type != model::JointType::FreeFlyer;
  std::vector<Eigen::VectorXd> unsettled;  // valid goals whose free joints stay random
  for (int i = 0;
       i < attempts && static_cast<int>(out.configurations.size() + unsettled.size()) < count;
       ++i) {
    if (stop()) break;
    // Stand 0.25-0.6 m from the target, roughly facing it; the projection settles the rest. Most
    // stand on the start's side, facing the way there: a walk that arrives facing its goal
    // turns least (walk_time.h).
    const double dir = 0.5 * (u(rng) + 1) < heading_share ? approach + kApproachSigma * normal(rng)
                                                          : M_PI * u(rng);
    const double r = 0.425 + 0.175 * u(rng);
    const double x = g.position.x() - r * std::cos(dir), y = g.position.y() - r * std::sin(dir);
    Eigen::VectorXd q = model::withBasePose(start, x, y, dir + 0.6 * u(rng));
    model::perturbJoints(m, q, spreads, rng);
    const auto res = reach.projector().project(q);
    if (res.residual < best) {
      best = res.residual;
      best_name = res.worst;
    }
    if (!res.success) continue;
    ++reached;
    // Collision-free and not too close (every certified motion out of it would fail at once).
    auto valid = [&](const Eigen::VectorXd& c) {
      if (const auto cs = reach.contacts(c); !cs.empty()) {
        last_contact = describeContacts(cs);
        return false;
      }
      std::string why;
      if (!reach.roomy(c, why)) last_contact = why;
      if (why.empty() && !(why = reach.overloaded(c)).empty()) {
        last_contact = why;
        overloads = true;
      }
      return why.empty();
    };
    // The random posture only seeds the search; what the hand task leaves free goes back to the
    // reference wherever that stays valid. Joints off the legs and the hand's chain start from
    // the reference, since the damped posture level takes them back only slowly.
    Eigen::VectorXd settled = q;
    for (size_t l = 0; l < m.links.size(); ++l)
      if (free_joint[l]) settled[m.links[l].idx_q] = m.half_sitting[m.links[l].idx_q];
    const bool natural_ok = natural.project(settled).success && valid(settled);
    if (natural_ok)
      q = settled;
    else if (!valid(q))
      continue;
    bool diverse = true;
    for (const auto& o : out.configurations) diverse = diverse && model::distance(m, o, q) > 0.3;
    for (const auto& o : unsettled) diverse = diverse && model::distance(m, o, q) > 0.3;
    if (diverse) (natural_ok ? out.configurations : unsettled).push_back(q);
  }
  // Random postures only where none settled: the search reaches any of the goals.
  if (out.configurations.empty()) out.configurations = std::move(unsettled);
  out.ok = !out.configurations.empty();
  const WalkRates rates = walkRates(sc.walk);
  std::stable_sort(out.configurations.begin(), out.configurations.end(),
                   [&](const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
                     return directWalkTime(rates, start, a) < directWalkTime(rates, start, b);
                   });
  const std::string target = "hand target (" + fmt(g.position.x()) + ", " + fmt(g.position.y()) +
                             ", " + fmt(g.position.z()) + ") for hand '" + g.hand + "'";
  if (out.ok) return out;
  if (reached == 0)
    out.message = target + " out of reach: best residual " + fmt(best) + " (" + best_name + ")";
  else
    out.message = target + ": all " + std::to_string(reached) +
                  " stable configurations reaching it collide" +
                  (overloads ? " or overload a joint" : "") + " (last: " + last_contact + ")";
  return out;
}

}  // namespace

GoalSet makeGoals(const scene::Scene& sc, const Eigen::VectorXd& start, Manifold& mf, int count,
                  int attempts, double spread, std::mt19937_64& rng, const Termination& stop,
                  double heading_share) {
  switch (sc.goal.kind) {
    case Goal::Kind::kBase:
      return single(mf,
                    model::withBasePose(start, sc.goal.base.x, sc.goal.base.y, sc.goal.base.yaw),
                    "goal pose");
    case Goal::Kind::kConfiguration:
      return single(mf, sc.goal.configuration, "goal configuration");
    case Goal::Kind::kHand:
      return handGoals(sc, start, mf, count, attempts, spread, rng, stop, heading_share);
  }
  return {};
}

}  // namespace glissade::planning
