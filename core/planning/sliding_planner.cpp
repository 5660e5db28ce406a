#include "core/planning/sliding_planner.h"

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
#include "core/planning/path_check.h"
#include "core/planning/path_shaping.h"
#include "core/planning/reach.h"
#include "core/planning/rooted_search.h"
#include "core/planning/walk_time.h"

namespace glissade::planning {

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
  const double r = mf.residual(q, &worst);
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

// Where stage 1 draws its samples: the scene's bounds and yaws, upper bodies around the start's,
// yaws around the way to the goals (a walk is fast facing its way, slow sideways).
SamplingRegion samplingRegion(const scene::Scene& sc, const SlidingOptions& o,
                              const Eigen::VectorXd& start,
                              const std::vector<Eigen::VectorXd>& goals) {
  SamplingRegion region;
  region.lo = sc.planner.bounds_lo;
  region.hi = sc.planner.bounds_hi;
  region.yaw_lo = sc.planner.yaw_lo;
  region.yaw_hi = sc.planner.yaw_hi;
  region.reference = start;
  region.joint_spread = o.joint_spread;
  Eigen::Vector2d way = -start.head<2>();
  for (const auto& g : goals) way += g.head<2>() / static_cast<double>(goals.size());
  if (way.norm() > kHeadingDistance) {
    region.heading_share = o.heading_share;
    region.heading = std::atan2(way.y(), way.x());
    region.heading_sigma = o.heading_sigma;
  }
  return region;
}

std::string solvedMessage(const SlidingPath& path) {
  return "sliding path found: " + std::to_string(path.size()) + " configurations, length " +
         fmt(path.length());
}

// One of OMPL's constrained spaces in place of Glissade's search (a baseline): its path, checked
// after the search, into res.path; else why not.
Status planConstrained(Manifold& mf, const SamplingRegion& region, const scene::Scene& sc,
                       const SlidingOptions& o, const Termination& stop, SlidingResult& res,
                       std::string& why) {
  ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
  const long budget = sc.planner.max_samples;
  ConstrainedSearch cs =
      searchConstrained(o.search, mf, region, res.start, res.goals, o.range, sc.planner.seed, [&] {
        // OMPL's samplers do not count into ours: the budget is the tree's size.
        return stop() || (budget > 0 && mf.stats().state_checks >= budget);
      });
  res.stats.start_tree = cs.tree_nodes;
  if (!cs.solved) {
    why = stop.cancelled() ? "cancelled during the search" : cs.message;
    return stop.cancelled()  ? Status::kCancelled
           : stop.timedOut() ? Status::kTimeout
                             : Status::kFailed;
  }
  res.stats.waypoints = static_cast<int>(cs.path.size());
  res.path.configurations = std::move(cs.path);
  computeParameter(mf.robot(), res.path);
  const PathCheck check = checkSlidingPath(sc, mf.collisionModel(), res.path);
  if (!check.ok) {
    why =
        std::string(searchName(o.search)) + "'s path fails the certified check: " + check.violation;
    return Status::kFailed;
  }
  return Status::kSolved;
}

}  // namespace

void measurePath(Manifold& mf, SlidingResult& res) {
  res.min_clearance.distance = std::numeric_limits<double>::infinity();
  for (const auto& q : res.path.configurations) {
    res.path.residuals.push_back(mf.residual(q));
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
  // still with a share to spare: the walk's accelerations add 20-30 % to the static load of a
  // chest bent under a bar, and a servo at its limit sags in simulation (the base drifts and
  // the walk touches what it passes).
  if (m.effort_limits_published) mo.load_limit = std::min(mo.load_limit, kStaticLoadShare);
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
  // OMPL's constrained spaces take equations of a fixed rank: their CoM stays at its height.
  const double duck = options.search == Search::kGlissade ? sc.walk.duck : 0;
  Manifold mf(cm, {{constraints::staticStability(m, res.start, duck), true}},
              slidingManifold(sc, m, options));
  auto finish = [&](Status s, std::string message) {
    res.status = s;
    res.message = std::move(message);
    res.stats.work = mf.stats();
    res.seconds = since(t0);
    return res;
  };
  // The passes: the ends checked, the goals made, the floor's way looked for, the search, the
  // path shaped.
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
  const SamplingRegion region = samplingRegion(sc, options, res.start, res.goals);
  if (options.search != Search::kGlissade) {
    const Status st = planConstrained(mf, region, sc, options, stop, res, why);
    res.stats.rrt_seconds = since(t0);
    if (st != Status::kSolved) return finish(st, why);
    measurePath(mf, res);
    return finish(Status::kSolved, solvedMessage(res.path));
  }
  RootedSearchResult found = searchRooted(mf, region, res.start, res.goals, options,
                                          sc.planner.seed, sc.planner.max_samples, stop, res.stats);
  res.stats.rrt_seconds = since(t0);
  if (!found.solved) {
    if (stop.cancelled()) return finish(Status::kCancelled, "cancelled during the RRT search");
    return finish(stop.timedOut() || found.spent ? Status::kTimeout : Status::kFailed,
                  "no sliding path found (" + std::to_string(found.nodes) + " tree nodes, " +
                      std::to_string(mf.stats().samples) + " samples" +
                      (found.spent ? ": planner.max_samples reached)" : ")"));
  }
  if (found.path.empty())
    return finish(Status::kFailed, "internal: a solution edge could not be re-certified");
  shapePath(mf, found.path, options, walkRates(sc.walk), rng, stop, res.stats);
  // Cancel pressed while the path was shaped: a partly shaped path is not what was asked for (a
  // timeout keeps it: it is valid, and the run is out of time).
  if (stop.cancelled()) return finish(Status::kCancelled, "cancelled while shaping the path");
  res.path.configurations = std::move(found.path);
  computeParameter(m, res.path);
  measurePath(mf, res);
  return finish(Status::kSolved, solvedMessage(res.path));
}

}  // namespace glissade::planning
