#include "core/walk/scene_replan.h"

#include <algorithm>
#include <chrono>

#include "core/planning/path_repair.h"

namespace glissade::walk {

namespace {

constexpr double kRepairShare = 0.25;

double since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

Replan replanScene(const scene::Scene& edited, const collision::CollisionModel& cm,
                   const ScenePlan& before, const planning::Termination& stop,
                   const planning::SlidingOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  Replan out;
  if (before.sliding.status == planning::Status::kSolved && before.method == "glissade") {
    const std::unique_ptr<collision::CollisionModel> stepping = cm.steppingOver();
    scene::Scene sc = edited;
    sc.planner.clearance = std::max(edited.planner.clearance, before.clearance);
    ScenePlan& p = out.plan;
    p.search = before.search;
    p.clearance = sc.planner.clearance;
    // The repair gets a share of the time: where the edit closed the stretch's way, the whole
    // scene may still have another.
    p.sliding =
        planning::repairSliding(sc, stepping ? *stepping : cm, before.sliding.path, options,
                                stop.within(kRepairShare * edited.planner.timeout), &out.replanned);
    out.path_seconds = since(t0);
    p.stage1_seconds = out.path_seconds;
    if (p.sliding.status == planning::Status::kSolved) {
      p.walk = planWalk(cm, p.sliding.path, p.sliding.start, sc.walk, sceneWalkOptions(edited, cm),
                        stop);
      p.stage2_seconds = p.walk->seconds;
      if (p.walk->ok) {
        out.repaired = true;
        out.walk_seconds = since(t0);
        return out;
      }
    }
    if (stop()) return out;
  }
  out.plan = planScene(edited, cm, true, stop, options);
  out.path_seconds = since(t0) - out.plan.stage2_seconds;
  out.walk_seconds = since(t0);
  out.replanned = 0;
  return out;
}

}  // namespace glissade::walk
