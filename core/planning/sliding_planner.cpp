#include "core/planning/sliding_planner.h"

#include <ompl/base/PlannerData.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/goals/GoalStates.h>
#include <ompl/datastructures/NearestNeighborsLinear.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Console.h>

#include <chrono>

#include "core/constraints/stability.h"
#include "core/io/format.h"
#include "core/model/configuration.h"
#include "core/model/kinematics.h"
#include "core/planning/floor_way.h"
#include "core/planning/goals.h"
#include "core/planning/ompl_constrained.h"
#include "core/planning/ompl_space.h"
#include "core/planning/passages.h"
#include "core/planning/path_check.h"
#include "core/planning/reach.h"
#include "core/planning/shortcut.h"
#include "core/planning/square_crossings.h"

namespace glissade::planning {

namespace ob = ompl::base;
namespace og = ompl::geometric;

const char* statusName(Status s) {
  switch (s) {
    case Status::kSolved:
      return "solved";
    case Status::kTimeout:
      return "timeout";
    case Status::kCancelled:
      return "cancelled";
    case Status::kInvalidStart:
      return "invalid_start";
    case Status::kInvalidGoal:
      return "invalid_goal";
    case Status::kFailed:
      return "failed";
  }
  return "failed";
}

std::string describeContacts(const std::vector<collision::Contact>& contacts) {
  std::string out;
  for (size_t i = 0; i < contacts.size() && i < 4; ++i)
    out += (i ? ", " : "") + contacts[i].first + " - " + contacts[i].second;
  if (contacts.size() > 4) out += " and " + std::to_string(contacts.size() - 4) + " more";
  return out;
}

namespace {

using io::fmt;

// Goals nearer than this (m) to the start have no way to face.
constexpr double kHeadingDistance = 0.3;

double since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// The start must lie on the manifold it defines: soles flat, CoM over the support centre,
// waist vertical. A start that projecting moves by at most kStartMove (no point of the robot
// farther) is projected; farther is an error that says how far and which constraint.
bool checkStart(Manifold& mf, Eigen::VectorXd& q, double& moved, std::string& why) {
  const model::RobotModel& m = mf.robot();
  if (const int j = model::jointOutsideLimits(m, q, 1e-6); j >= 0) {
    why = "start: joint " + m.q_names[j] + " = " + fmt(q[j]) + " outside its limits [" +
          fmt(m.lower[j]) + ", " + fmt(m.upper[j]) + "]";
    return false;
  }
  std::string worst;
  const double r = mf.projector().residual(q, &worst);
  moved = 0;
  if (r > mf.options().tolerance) {
    Eigen::VectorXd p = q;
    if (!mf.project(p)) {
      why =
          "start is not statically stable and no stable configuration was found near it: " + worst +
          " residual " + fmt(r);
      return false;
    }
    moved = model::largestPointMove(m, q, p);
    if (moved > kStartMove) {
      why = "start is not statically stable: making it so moves the robot " + fmt(moved) +
            " m (more than " + fmt(kStartMove) + " m); " + worst + " residual " + fmt(r);
      return false;
    }
    q = p;
  }
  if (const auto c = mf.contacts(q); !c.empty()) {
    why = "start is in collision: " + describeContacts(c);
    return false;
  }
  if (why = mf.overloaded(q); !why.empty()) {
    why = "start: " + why;
    return false;
  }
  if (std::string close; !mf.roomy(q, close)) {
    why = "start is too close: " + close;
    return false;
  }
  return true;
}

// Dense path through the RRT's waypoints: the certified chains recorded while planning.
bool densify(const ConfigurationSpace& cs, const std::vector<Eigen::VectorXd>& waypoints,
             std::vector<Eigen::VectorXd>& dense) {
  dense.assign(1, waypoints.front());
  std::vector<Eigen::VectorXd> chain;
  for (size_t i = 0; i + 1 < waypoints.size(); ++i) {
    if (!cs.storedChain(waypoints[i], waypoints[i + 1], chain) &&
        !cs.manifold().join(waypoints[i], waypoints[i + 1], chain))
      return false;
    dense.insert(dense.end(), chain.begin() + 1, chain.end());
  }
  return true;
}

}  // namespace

void measurePath(Manifold& mf, SlidingResult& res) {
  res.min_clearance.distance = std::numeric_limits<double>::infinity();
  for (const auto& q : res.path.configurations) {
    res.path.residuals.push_back(mf.projector().residual(q));
    res.max_residual = std::max(res.max_residual, res.path.residuals.back());
    const auto c = mf.clearance(q);
    if (c.distance < res.min_clearance.distance) res.min_clearance = c;
  }
}

ManifoldOptions slidingManifold(const scene::Scene& sc, const model::RobotModel& m,
                                const SlidingOptions& options) {
  ManifoldOptions mo = options.manifold;
  mo.margin = sc.planner.margin;
  mo.obstacle_margin = sc.planner.clearance;
  // With published efforts, every configuration must be one the upper body's motors can hold
  // still; the walk's accelerations on top are stage 2's to keep within them (slower steps).
  if (m.effort_limits_published) mo.load_limit = std::min(mo.load_limit, 1.0);
  return mo;
}

const char* searchName(Search s) {
  switch (s) {
    case Search::kGlissade:
      return "glissade";
    case Search::kOmplProjected:
      return "ompl-projected";
    case Search::kOmplAtlas:
      return "ompl-atlas";
    case Search::kOmplTangentBundle:
      return "ompl-tangent";
  }
  return "";
}

bool searchFromName(const std::string& name, Search& out) {
  for (Search s :
       {Search::kGlissade, Search::kOmplProjected, Search::kOmplAtlas, Search::kOmplTangentBundle})
    if (name == searchName(s)) {
      out = s;
      return true;
    }
  return false;
}

SlidingResult planSliding(const scene::Scene& sc, const collision::CollisionModel& cm,
                          const SlidingOptions& options, const Termination& stop) {
  const auto t0 = std::chrono::steady_clock::now();
  const model::RobotModel& m = cm.robot();
  SlidingResult res;
  res.start = sc.start_configuration;
  // Samples are added to the counter, not written: stage-1 searches run one after the other or
  // side by side (planScene) count on from each other.
  if (Progress* p = stop.progress(); p && p->stage != 1) {
    p->samples = 0;
    p->stage = 1;
  }
  Manifold mf(cm, {{constraints::staticStability(m, res.start), true}},
              slidingManifold(sc, m, options));
  auto finish = [&](Status s, std::string message) {
    res.status = s;
    res.message = std::move(message);
    res.stats.work = mf.stats();
    res.seconds = since(t0);
    return res;
  };
  std::string why;
  if (why = startOutsideRegion(sc, res.start); !why.empty())
    return finish(Status::kInvalidStart, why);
  if (!checkStart(mf, res.start, res.start_moved, why)) return finish(Status::kInvalidStart, why);
  if (why = goalOutsideRegion(sc); !why.empty()) return finish(Status::kInvalidGoal, why);

  std::mt19937_64 rng(sc.planner.seed);
  GoalSet goals = makeGoals(sc, res.start, mf, options.hand_goals, options.hand_goal_attempts,
                            options.joint_spread, rng, stop, options.heading_share);
  if (!goals.ok) {
    if (stop())
      return finish(stop.cancelled() ? Status::kCancelled : Status::kTimeout,
                    "stopped while generating goal configurations");
    return finish(Status::kInvalidGoal, goals.message);
  }
  res.goals = goals.configurations;
  res.stats.goals = static_cast<int>(res.goals.size());
  if (const FloorWay way = floorWay(sc, cm, res.start, res.goals); !way.open)
    return finish(Status::kFailed, way.message);

  ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
  SamplingRegion region;
  region.lo = sc.planner.bounds_lo;
  region.hi = sc.planner.bounds_hi;
  region.yaw_lo = sc.planner.yaw_lo;
  region.yaw_hi = sc.planner.yaw_hi;
  region.reference = res.start;
  region.joint_spread = options.joint_spread;
  // Yaws drawn around the way to the goals: a walk is fast facing its way, slow sideways.
  Eigen::Vector2d way = -res.start.head<2>();
  for (const auto& g : res.goals) way += g.head<2>() / static_cast<double>(res.goals.size());
  if (way.norm() > kHeadingDistance) {
    region.heading_share = options.heading_share;
    region.heading = std::atan2(way.y(), way.x());
    region.heading_sigma = options.heading_sigma;
  }
  if (options.search != Search::kGlissade) {
    const long budget = sc.planner.max_samples;
    ConstrainedSearch cs = searchConstrained(
        options.search, mf, region, res.start, res.goals, options.range, sc.planner.seed, [&] {
          // OMPL's samplers do not count into ours: the budget is the tree's size.
          return stop() || (budget > 0 && mf.stats().state_checks >= budget);
        });
    res.stats.rrt_seconds = since(t0);
    res.stats.start_tree = cs.tree_nodes;
    if (!cs.solved) {
      if (stop.cancelled()) return finish(Status::kCancelled, "cancelled during the search");
      return finish(stop.timedOut() ? Status::kTimeout : Status::kFailed, cs.message);
    }
    res.stats.waypoints = static_cast<int>(cs.path.size());
    res.path.configurations = std::move(cs.path);
    computeParameter(m, res.path);
    const PathCheck check = checkSlidingPath(sc, cm, res.path);
    if (!check.ok)
      return finish(Status::kFailed, std::string(searchName(options.search)) +
                                         "'s path fails the certified check: " + check.violation);
    measurePath(mf, res);
    return finish(Status::kSolved, "sliding path found: " + std::to_string(res.path.size()) +
                                       " configurations, length " + fmt(res.path.length()));
  }
  auto space = std::make_shared<ConfigurationSpace>(mf, region, sc.planner.seed);
  auto si = std::make_shared<ob::SpaceInformation>(space);
  si->setStateValidityChecker(std::make_shared<ValidityChecker>(si, mf));
  si->setMotionValidator(std::make_shared<CertifiedMotionValidator>(si));
  si->setup();
  const long budget = sc.planner.max_samples;
  bool spent = false;
  long counted = 0;
  // One RRTConnect search from `from` to `targets`, its samples within `leg_budget` (0: none but
  // the scene's); appends its waypoints after the first to `out`.
  auto leg = [&](const Eigen::VectorXd& from, const std::vector<Eigen::VectorXd>& targets,
                 long leg_budget, std::vector<Eigen::VectorXd>& out, unsigned& nodes) {
    // A leg to a passage draws its bases near its two roots: a search over the whole region
    // wanders, and its path with it. Its upper bodies are drawn between the roots' postures: a
    // leg from arms raised over the boxes to arms down past the chest bar rarely met such
    // postures drawn around the start's (corridor seeds 1-48: a search rooted in passages
    // failed on 13, then on 7).
    if (leg_budget > 0) {
      const Eigen::Vector2d a = from.head<2>(), b = targets.front().head<2>();
      const Eigen::Vector2d pad = Eigen::Vector2d::Constant(options.passage_pad);
      space->setBaseBounds((a.cwiseMin(b) - pad).cwiseMax(region.lo),
                           (a.cwiseMax(b) + pad).cwiseMin(region.hi));
      space->setReferences(from, targets.front());
    } else {
      space->setBaseBounds(region.lo, region.hi);
      space->setReferences(region.reference, {});
    }
    auto pdef = std::make_shared<ob::ProblemDefinition>(si);
    ob::ScopedState<> s(space);
    space->vec(s.get()) = from;
    pdef->addStartState(s);
    auto goal = std::make_shared<ob::GoalStates>(si);
    for (const auto& g : targets) {
      ob::ScopedState<> gs(space);
      space->vec(gs.get()) = g;
      goal->addState(gs);
    }
    pdef->setGoal(goal);
    auto rrt = std::make_shared<og::RRTConnect>(si);
    rrt->setRange(options.range);
    // Exact and deterministic: OMPL's GNAT draws pivots from a process-wide seed.
    rrt->setNearestNeighbors<ompl::NearestNeighborsLinear>();
    rrt->setProblemDefinition(pdef);
    rrt->setup();
    const long leg_start = mf.stats().samples;
    const ob::PlannerStatus ps = rrt->solve(ob::PlannerTerminationCondition([&] {
      const long samples = mf.stats().samples;
      if (Progress* p = stop.progress()) p->samples += samples - counted;
      counted = samples;
      spent = spent || (budget > 0 && samples >= budget);
      return spent || stop() || (leg_budget > 0 && samples - leg_start >= leg_budget);
    }));
    ob::PlannerData data(si);
    rrt->getPlannerData(data);
    nodes = data.numVertices();
    for (unsigned i = 0; i < data.numVertices(); ++i)
      (data.getVertex(i).getTag() == 1 ? res.stats.start_tree : res.stats.goal_tree)++;
    if (ps != ob::PlannerStatus::EXACT_SOLUTION) return false;
    const auto& sol = *pdef->getSolutionPath()->as<og::PathGeometric>();
    for (size_t i = 1; i < sol.getStateCount(); ++i) out.emplace_back(space->vec(sol.getState(i)));
    return true;
  };
  // The straight way's passages first: the search runs from root to root (start, each passage's
  // entrance and exit, the goals), a passage whose leg fails within its budget left out; a leg
  // whose straight local path is certified needs no search.
  std::vector<Passage> passages;
  if (options.passage_samples > 0) {
    std::mt19937_64 passage_rng(sc.planner.seed ^ 0x9e3779b97f4a7c15ULL);
    passages =
        findPassages(mf, region, res.start, res.goals.front(), options.passage, passage_rng, stop);
  }
  res.stats.passages_found = static_cast<int>(passages.size());
  std::vector<Eigen::VectorXd> waypoints{res.start};
  // A leg without search: the straight local path, or the posture changed where the robot stands
  // and then slid to the other base pose, or the other way round (a slide on the floor keeps
  // static stability).
  auto direct = [&](const Eigen::VectorXd& from, const Eigen::VectorXd& to) {
    std::vector<Eigen::VectorXd> one;
    if (mf.join(from, to, one)) {
      space->storeChain(one);
      waypoints.push_back(to);
      return true;
    }
    for (const Eigen::VectorXd& mid :
         {model::withBasePose(to, from[0], from[1], model::baseYaw(from)),
          model::withBasePose(from, to[0], to[1], model::baseYaw(to))}) {
      std::vector<Eigen::VectorXd> two;
      if (mf.join(from, mid, one) && mf.join(mid, to, two)) {
        space->storeChain(one);
        space->storeChain(two);
        waypoints.push_back(mid);
        waypoints.push_back(to);
        return true;
      }
    }
    return false;
  };
  unsigned nodes = 0;
  bool solved = false;
  for (size_t next = 0; !solved; ++next) {
    if (next == passages.size()) {
      if (options.passage_samples > 0)
        for (const auto& g : res.goals) solved = solved || direct(waypoints.back(), g);
      solved = solved || leg(waypoints.back(), res.goals, 0, waypoints, nodes);
      break;
    }
    const size_t mark = waypoints.size();
    const Passage& p = passages[next];
    if ((direct(waypoints.back(), p.entrance) ||
         leg(waypoints.back(), {p.entrance}, options.passage_samples, waypoints, nodes)) &&
        (direct(p.entrance, p.exit) ||
         leg(p.entrance, {p.exit}, options.passage_samples, waypoints, nodes))) {
      ++res.stats.passages_joined;
      continue;
    }
    waypoints.resize(mark);
    if (spent || stop()) break;
  }
  res.stats.rrt_seconds = since(t0);
  if (!solved) {
    if (stop.cancelled()) return finish(Status::kCancelled, "cancelled during the RRT search");
    return finish(stop.timedOut() || spent ? Status::kTimeout : Status::kFailed,
                  "no sliding path found (" + std::to_string(nodes) + " tree nodes, " +
                      std::to_string(mf.stats().samples) + " samples" +
                      (spent ? ": planner.max_samples reached)" : ")"));
  }
  res.stats.waypoints = static_cast<int>(waypoints.size());
  std::vector<Eigen::VectorXd> dense;
  if (!densify(*space, waypoints, dense))
    return finish(Status::kFailed, "internal: a solution edge could not be re-certified");

  const auto t1 = std::chrono::steady_clock::now();
  res.stats.shortcuts =
      shortcutPath(mf, dense, options.shortcut_attempts, options.shortcut_room, rng, stop);
  res.stats.shortcut_seconds = since(t1);
  const auto t_limb = std::chrono::steady_clock::now();
  // Its own copy of the draws: the base's shortcuts draw what they drew before it came in.
  std::mt19937_64 limb_rng = rng;
  res.stats.limb_shortcuts = straightenLimbs(mf, dense, options.limb_shortcut_attempts,
                                             options.shortcut_room, limb_rng, stop);
  res.stats.limb_shortcut_seconds = since(t_limb);
  const auto t_base = std::chrono::steady_clock::now();
  res.stats.base_shortcuts =
      straightenBase(mf, dense, options.base_shortcut_attempts, options.shortcut_room, rng, stop);
  res.stats.base_shortcut_seconds = since(t_base);
  const auto t2 = std::chrono::steady_clock::now();
  res.stats.turned = faceTravel(mf, dense, options.face, stop);
  res.stats.squared = squareCrossings(mf, dense, options.crossing_approach, stop);
  res.stats.turn_seconds = since(t2);
  const auto t3 = std::chrono::steady_clock::now();
  res.stats.cleared = raiseClearance(mf, dense, options.clearance, stop);
  res.stats.clearance_seconds = since(t3);
  // Cancel pressed while the path was shaped: a partly shaped path is not what was asked for (a
  // timeout keeps it: it is valid, and the run is out of time).
  if (stop.cancelled()) return finish(Status::kCancelled, "cancelled while shaping the path");

  res.path.configurations = std::move(dense);
  computeParameter(m, res.path);
  measurePath(mf, res);
  return finish(Status::kSolved, "sliding path found: " + std::to_string(res.path.size()) +
                                     " configurations, length " + fmt(res.path.length()));
}

}  // namespace glissade::planning
