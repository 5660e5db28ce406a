#pragma once
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "core/walk/walk_planner.h"

namespace glissade::walk {

/// Both stages on a scene, as plan, bench and the app run them.
struct ScenePlan {
  planning::SlidingResult sliding;
  std::optional<WalkPlan> walk;  ///< when stage 2 ran
  /// Stage 1 planned again with more clearance after a walk that failed (0 or more), and the
  /// clearance the returned sliding path keeps (the first attempt's at the scene's clearance,
  /// when none succeeded).
  int replans = 0;
  planning::Search search = planning::Search::kGlissade;
  std::string method = "glissade";  ///< or a baseline's name (baselines.h)
  double clearance = 0;
  double stage1_seconds = 0, stage2_seconds = 0;  ///< over every attempt, by the clock
  bool ok(bool walk_too) const;
  nlohmann::json report(unsigned seed) const;
};

/// Stage 2's options for a scene: what the feet step over, with the legs the scene measured.
WalkPlanOptions sceneWalkOptions(const scene::Scene& scene, const collision::CollisionModel& cm);

/// Stage 1, then stage 2 when `walk_too`. Stage 1's clearance is the room left for the walk's
/// sway around the sliding path. With Glissade's search, stage 1 first looks for a path keeping
/// options.room, its yaws drawn around the way to the goal, within options.room_samples samples;
/// where none is found (a passage narrower than that), it plans with the scene's clearance and
/// uniform yaws, a search run meanwhile on a second core (options.search_beside) and dropped when
/// the first finds its path; stage1_seconds is then the clock's time over both. When the walk fails
/// (a piece collides even at its shortest strides), stage 1 is planned again keeping twice that
/// room, up to kReplans times, within the same time budget. Without success the first attempt at
/// the scene's clearance is returned.
constexpr int kReplans = 2;
ScenePlan planScene(const scene::Scene& scene, const collision::CollisionModel& cm, bool walk_too,
                    const planning::Termination& stop,
                    const planning::SlidingOptions& options = {});

}  // namespace glissade::walk
