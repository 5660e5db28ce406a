#include "core/planning/path_repair.h"

#include <algorithm>
#include <chrono>

#include "core/constraints/stability.h"
#include "core/io/format.h"
#include "core/model/configuration.h"
#include "core/planning/path_check.h"

namespace glissade::planning {

namespace {

// A start or goal moved by less than this is where it was (configuration distance; m or rad).
constexpr double kSame = 1e-6;
constexpr double kGoalTolerance = 1e-3;  // as checkSlidingPath's

}  // namespace

PathHold checkHold(Manifold& mf, const scene::Scene& sc, const std::vector<Eigen::VectorXd>& path,
                   int pad) {
  const model::RobotModel& m = mf.robot();
  const int n = static_cast<int>(path.size());
  PathHold h;
  if (n == 0) {
    h.starts = h.ends = false;
    return h;
  }
  h.configuration.resize(n);
  h.segment.assign(n - 1, false);
  for (int k = 0; k < n; ++k) h.configuration[k] = mf.valid(path[k]);
  for (int k = 0; k + 1 < n; ++k)
    h.segment[k] =
        h.configuration[k] && h.configuration[k + 1] && mf.checkSegment(path[k], path[k + 1]).free;
  h.starts = model::distance(m, path.front(), sc.start_configuration) < kSame;
  model::RobotData d(m);
  std::string what;
  h.ends = goalError(sc, m, d, path.back(), what) <= kGoalTolerance;
  // Every configuration that does not hold, or ends a segment that does not.
  int lo = n, hi = -1;
  auto broken = [&](int k) {
    lo = std::min(lo, k);
    hi = std::max(hi, k);
  };
  if (!h.starts) broken(0);
  if (!h.ends) broken(n - 1);
  for (int k = 0; k < n; ++k)
    if (!h.configuration[k]) broken(k);
  for (int k = 0; k + 1 < n; ++k)
    if (!h.segment[k]) broken(k), broken(k + 1);
  if (hi < 0) return h;
  // The start and the goal stay where they hold: the stretch is planned between them.
  h.first = lo == 0 ? 0 : std::max(1, lo - pad);
  h.last = hi == n - 1 ? n - 1 : std::min(n - 2, hi + pad);
  return h;
}

SlidingResult repairSliding(const scene::Scene& sc, const collision::CollisionModel& cm,
                            const SlidingPath& before, const SlidingOptions& options,
                            const Termination& stop, int* replanned) {
  const auto t0 = std::chrono::steady_clock::now();
  const model::RobotModel& m = cm.robot();
  const std::vector<Eigen::VectorXd>& p = before.configurations;
  const int n = static_cast<int>(p.size());
  Manifold mf(cm, {{constraints::staticStability(m, sc.start_configuration, sc.walk.duck), true}},
              slidingManifold(sc, m, options));
  SlidingResult res;
  if (n == 0) {
    res.message = "no sliding path to repair";
    return res;
  }
  const PathHold hold = checkHold(mf, sc, p);
  if (replanned) *replanned = hold.holds() ? 0 : hold.last - hold.first + 1;
  if (hold.holds()) {
    res.status = Status::kSolved;
    res.path = before;
    res.start = p.front();
    res.goals = {p.back()};
    res.message = "sliding path holds in the edited scene";
  } else {
    // The stretch alone: from the configuration before it (or the start) to the one after it
    // (or the goal). Passages are for a whole way; a stretch is short.
    scene::Scene sub = sc;
    if (hold.first > 0) sub.start_configuration = p[hold.first - 1];
    if (hold.last < n - 1) {
      sub.goal = scene::Goal{};
      sub.goal.kind = scene::Goal::Kind::kConfiguration;
      sub.goal.configuration = p[hold.last + 1];
    }
    SlidingOptions o = options;
    o.passage_samples = 0;
    res = planSliding(sub, cm, o, stop);
    if (res.status != Status::kSolved) {
      res.message = "repair of configurations " + std::to_string(hold.first) + "-" +
                    std::to_string(hold.last) + ": " + res.message;
      return res;
    }
    // The stretch's path ends at the configuration after it, which it replaces.
    std::vector<Eigen::VectorXd> joined(p.begin(), p.begin() + hold.first);
    joined.insert(joined.end(), res.path.configurations.begin(), res.path.configurations.end());
    if (hold.last + 2 < n) joined.insert(joined.end(), p.begin() + hold.last + 2, p.end());
    res.path = SlidingPath{};
    res.path.configurations = std::move(joined);
    computeParameter(m, res.path);
    if (hold.first > 0) res.start = p.front();
    if (hold.last < n - 1) res.goals = {p.back()};
    res.message = "sliding path repaired: configurations " + std::to_string(hold.first) + "-" +
                  std::to_string(hold.last) + " of " + std::to_string(n) + " planned again";
  }
  res.path.residuals.clear();
  res.max_residual = 0;
  measurePath(mf, res);
  res.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return res;
}

}  // namespace glissade::planning
