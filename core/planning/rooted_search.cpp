#include "core/planning/rooted_search.h"

#include <ompl/base/PlannerData.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/goals/GoalStates.h>
#include <ompl/datastructures/NearestNeighborsLinear.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Console.h>

#include <random>

#include "core/model/configuration.h"
#include "core/planning/passages.h"

namespace glissade::planning {

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace {

// The search's legs on one OMPL space: each a straight join or an RRTConnect between roots,
// their samples counted into the progress and the budget.
class Legs {
 public:
  Legs(Manifold& mf, const SamplingRegion& region, const SlidingOptions& o, unsigned seed,
       long budget, const Termination& stop, SlidingStats& stats)
      : mf_(mf), region_(region), o_(o), budget_(budget), stop_(stop), stats_(stats) {
    space_ = std::make_shared<ConfigurationSpace>(mf, region, seed);
    si_ = std::make_shared<ob::SpaceInformation>(space_);
    si_->setStateValidityChecker(std::make_shared<ValidityChecker>(si_, mf));
    si_->setMotionValidator(std::make_shared<CertifiedMotionValidator>(si_));
    si_->setup();
  }

  bool spent() const { return spent_; }
  unsigned nodes() const { return nodes_; }

  // A leg without search: the straight local path, or the posture changed where the robot
  // stands and then slid to the other base pose, or the other way round (a slide on the floor
  // keeps static stability). Appends the waypoints after `from`.
  bool direct(const Eigen::VectorXd& from, const Eigen::VectorXd& to,
              std::vector<Eigen::VectorXd>& out) {
    std::vector<Eigen::VectorXd> one;
    if (mf_.join(from, to, one)) {
      space_->storeChain(one);
      out.push_back(to);
      return true;
    }
    for (const Eigen::VectorXd& mid :
         {model::withBasePose(to, from[0], from[1], model::baseYaw(from)),
          model::withBasePose(from, to[0], to[1], model::baseYaw(to))}) {
      std::vector<Eigen::VectorXd> two;
      if (mf_.join(from, mid, one) && mf_.join(mid, to, two)) {
        space_->storeChain(one);
        space_->storeChain(two);
        out.push_back(mid);
        out.push_back(to);
        return true;
      }
    }
    return false;
  }

  // One RRTConnect search from `from` to `targets`, its samples within `leg_budget` (0: none but
  // the scene's); appends its waypoints after the first to `out`.
  bool search(const Eigen::VectorXd& from, const std::vector<Eigen::VectorXd>& targets,
              long leg_budget, std::vector<Eigen::VectorXd>& out) {
    // A leg to a passage draws its bases near its two roots: a search over the whole region
    // wanders, and its path with it. Its upper bodies are drawn between the roots' postures: a
    // leg from arms raised over boxes to arms down past a bar at chest height rarely met such
    // postures drawn around the start's (48 seeds of such a room: a search rooted in passages
    // failed on 13, then on 7).
    if (leg_budget > 0) {
      const Eigen::Vector2d a = from.head<2>(), b = targets.front().head<2>();
      const Eigen::Vector2d pad = Eigen::Vector2d::Constant(o_.passage_pad);
      space_->setBaseBounds((a.cwiseMin(b) - pad).cwiseMax(region_.lo),
                            (a.cwiseMax(b) + pad).cwiseMin(region_.hi));
      space_->setReferences(from, targets.front());
    } else {
      space_->setBaseBounds(region_.lo, region_.hi);
      space_->setReferences(region_.reference, {});
    }
    auto pdef = std::make_shared<ob::ProblemDefinition>(si_);
    ob::ScopedState<> s(space_);
    space_->vec(s.get()) = from;
    pdef->addStartState(s);
    auto goal = std::make_shared<ob::GoalStates>(si_);
    for (const auto& g : targets) {
      ob::ScopedState<> gs(space_);
      space_->vec(gs.get()) = g;
      goal->addState(gs);
    }
    pdef->setGoal(goal);
    auto rrt = std::make_shared<og::RRTConnect>(si_);
    rrt->setRange(o_.range);
    // Exact and deterministic: OMPL's GNAT draws pivots from a process-wide seed.
    rrt->setNearestNeighbors<ompl::NearestNeighborsLinear>();
    rrt->setProblemDefinition(pdef);
    rrt->setup();
    const long leg_start = mf_.stats().samples;
    const ob::PlannerStatus ps = rrt->solve(ob::PlannerTerminationCondition([&] {
      const long samples = mf_.stats().samples;
      if (Progress* p = stop_.progress()) p->samples += samples - counted_;
      counted_ = samples;
      spent_ = spent_ || (budget_ > 0 && samples >= budget_);
      return spent_ || stop_() || (leg_budget > 0 && samples - leg_start >= leg_budget);
    }));
    ob::PlannerData data(si_);
    rrt->getPlannerData(data);
    nodes_ = data.numVertices();
    for (unsigned i = 0; i < data.numVertices(); ++i)
      (data.getVertex(i).getTag() == 1 ? stats_.start_tree : stats_.goal_tree)++;
    if (ps != ob::PlannerStatus::EXACT_SOLUTION) return false;
    const auto& sol = *pdef->getSolutionPath()->as<og::PathGeometric>();
    for (size_t i = 1; i < sol.getStateCount(); ++i) out.emplace_back(space_->vec(sol.getState(i)));
    return true;
  }

  // The dense path through the waypoints: the certified chains recorded while planning.
  bool densify(const std::vector<Eigen::VectorXd>& waypoints,
               std::vector<Eigen::VectorXd>& dense) const {
    dense.assign(1, waypoints.front());
    std::vector<Eigen::VectorXd> chain;
    for (size_t i = 0; i + 1 < waypoints.size(); ++i) {
      if (!space_->storedChain(waypoints[i], waypoints[i + 1], chain) &&
          !mf_.join(waypoints[i], waypoints[i + 1], chain))
        return false;
      dense.insert(dense.end(), chain.begin() + 1, chain.end());
    }
    return true;
  }

 private:
  Manifold& mf_;
  const SamplingRegion& region_;
  const SlidingOptions& o_;
  long budget_;
  const Termination& stop_;
  SlidingStats& stats_;
  std::shared_ptr<ConfigurationSpace> space_;
  std::shared_ptr<ob::SpaceInformation> si_;
  bool spent_ = false;
  long counted_ = 0;
  unsigned nodes_ = 0;
};

}  // namespace

RootedSearchResult searchRooted(Manifold& mf, const SamplingRegion& region,
                                const Eigen::VectorXd& start,
                                const std::vector<Eigen::VectorXd>& goals, const SlidingOptions& o,
                                unsigned seed, long budget, const Termination& stop,
                                SlidingStats& stats) {
  ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
  Legs legs(mf, region, o, seed, budget, stop, stats);
  // The straight way's passages first.
  std::vector<Passage> passages;
  if (o.passage_samples > 0) {
    std::mt19937_64 passage_rng(seed ^ 0x9e3779b97f4a7c15ULL);
    passages = findPassages(mf, region, start, goals.front(), o.passage, passage_rng, stop);
  }
  stats.passages_found = static_cast<int>(passages.size());
  std::vector<Eigen::VectorXd> waypoints{start};
  RootedSearchResult res;
  for (size_t next = 0;; ++next) {
    if (next == passages.size()) {
      if (o.passage_samples > 0)
        for (const auto& g : goals)
          res.solved = res.solved || legs.direct(waypoints.back(), g, waypoints);
      res.solved = res.solved || legs.search(waypoints.back(), goals, 0, waypoints);
      break;
    }
    const size_t mark = waypoints.size();
    const Passage& p = passages[next];
    auto reach = [&](const Eigen::VectorXd& from, const Eigen::VectorXd& to) {
      return legs.direct(from, to, waypoints) ||
             legs.search(from, {to}, o.passage_samples, waypoints);
    };
    if (reach(waypoints.back(), p.entrance) && reach(p.entrance, p.exit)) {
      ++stats.passages_joined;
      continue;
    }
    waypoints.resize(mark);
    if (legs.spent() || stop()) break;
  }
  res.spent = legs.spent();
  res.nodes = legs.nodes();
  if (!res.solved) return res;
  stats.waypoints = static_cast<int>(waypoints.size());
  if (!legs.densify(waypoints, res.path)) res.path.clear();
  return res;
}

}  // namespace glissade::planning
