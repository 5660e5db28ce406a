#include "core/walk/scene_planner.h"

#include <algorithm>

#include "core/planning/report.h"
#include "core/walk/walk_report.h"

namespace glissade::walk {

bool ScenePlan::ok(bool walk_too) const {
  return sliding.status == planning::Status::kSolved && (!walk_too || (walk && walk->ok));
}

nlohmann::json ScenePlan::report(unsigned seed) const {
  nlohmann::json j = planning::slidingReport(sliding, seed);
  if (walk) addWalkReport(j, *walk);
  j["replans"] = replans;
  j["planner"] = planning::searchName(search);
  j["method"] = method;
  j["stage1_clearance"] = clearance;
  j["stage1_seconds_total"] = stage1_seconds;
  j["stage2_seconds_total"] = stage2_seconds;
  return j;
}

ScenePlan planScene(const scene::Scene& scene, const collision::CollisionModel& cm, bool walk_too,
                    const planning::Termination& stop, const planning::SlidingOptions& options) {
  scene::Scene sc = scene;
  ScenePlan first;
  for (int attempt = 0;; ++attempt) {
    ScenePlan p;
    p.replans = attempt;
    p.search = options.search;
    p.clearance = sc.planner.clearance;
    p.sliding = planning::planSliding(sc, cm, options, stop);
    p.stage1_seconds = first.stage1_seconds + p.sliding.seconds;
    p.stage2_seconds = first.stage2_seconds;
    if (p.sliding.status == planning::Status::kSolved && walk_too) {
      p.walk = planWalk(cm, p.sliding.path, p.sliding.start, sc.walk, {}, stop);
      p.stage2_seconds += p.walk->seconds;
    }
    if (p.ok(walk_too)) return p;
    if (attempt == 0) {
      first = p;
    } else {
      first.replans = attempt;  // the first outcome, with the attempts made after it
      first.stage1_seconds = p.stage1_seconds;
      first.stage2_seconds = p.stage2_seconds;
    }
    // Only a walk that failed on a found path asks for more room; a timeout or a Cancel stops.
    const bool walk_failed = p.walk && p.walk->status == planning::Status::kFailed;
    if (attempt == kReplans || stop() || !walk_failed) return first;
    sc.planner.clearance = std::max(2 * sc.planner.clearance, 0.005);
  }
}

}  // namespace glissade::walk
