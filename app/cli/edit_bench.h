#pragma once
#include <nlohmann/json.hpp>
#include <string>

namespace glissade::cli {

/// bench --edits N (issue 38): plans the scene once (its seed), then applies N random small
/// edits one after another, as a user dragging in the app would: an obstacle moved 2-10 cm or
/// turned up to 5 degrees about its centre, the goal moved 5-20 cm within the planner's bounds,
/// or the hand target 2-5 cm. An edit that puts the start or the goal pose in collision is drawn
/// again (`redrawn`).
/// Each edit is replanned from the last plan that succeeded (walk::replanScene), and every new
/// walk is verified against the edited scene. An edit whose replan fails is undone, as a user
/// undoes a drag that broke the plan. Returns {scene, edits,
/// edit_path_seconds_median, _p95, edit_walk_seconds_median, _p95, collision_model_seconds_median,
/// repaired, held (repaired with nothing to plan again), fell_back (planned whole), failed,
/// unsound, last_failure}; the latencies include rebuilding the scene's
/// collision model.
nlohmann::json editLatency(const std::string& scene_path, int edits);

}  // namespace glissade::cli
