#pragma once
#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/collision/collision_model.h"
#include "core/model/polygon.h"
#include "core/model/step_over.h"
#include "core/walk/footsteps.h"

namespace glissade::walk {

/// The obstacles the feet step over (the steppable ones), seen from above, and what the legs can
/// do: footprints keep legs.margin from their outlines, and a swing that passes over one lifts
/// the sole legs.clearance above its top.
struct StepOvers {
  std::vector<model::Polygon> outlines;
  std::vector<double> tops;
  std::vector<std::string> names;
  model::StepOver legs;
  bool empty() const { return outlines.empty(); }
  /// Index of an outline the sole at f comes within legs.margin of, or -1.
  int blocking(const Footprint& f, const Eigen::Vector2d& sole) const;
  /// The highest top among the outlines the sole passes over from `from` to `to` (the hull of
  /// both footprints within half the margin), or -inf when it passes over none.
  double crossedTop(const Footprint& from, const Footprint& to, const Eigen::Vector2d& sole) const;
};

/// The steppable obstacles of a collision model, with what the robot's legs step over (`legs`,
/// as scene::Scene::step_over measured it; measured here when not given).
StepOvers stepOvers(const collision::CollisionModel& cm, const model::StepOver* legs = nullptr);

/// A crossing step's landing on the sliding path (crossingLanding), or why there is none.
struct CrossingLanding {
  double s = -1;      ///< the landing's path parameter; -1: none
  int obstacle = -1;  ///< the one crossed
  double needed = 0;  ///< without a landing: the step it would take (m), against
  double reach = 0;   ///< the legs' crossing reach over that obstacle's top
};

/// The nearest landing of `side`'s sole past the obstacle ahead of it on the path from
/// parameter `from` (to `to`) that the legs reach from `stance`: no farther from the stance sole
/// than their crossing step over its top (its lateral offset counted against the gait's own,
/// which the measured reach stands on), within the limits' lateral range grown by 5 cm and
/// turning at most 0.15 rad (a long step that also turns stretches the knee).
CrossingLanding crossingLanding(const model::RobotModel& m, const planning::SlidingPath& path,
                                FootstepLimits lim, const Footprint& stance, model::Side side,
                                double from, double to, const StepOvers& over);

/// Why no step crosses the obstacle ahead of a foot at path parameter s: which it is, how deep
/// and high, and the step it needs against the legs' reach over it.
std::string crossingFailure(double s, const CrossingLanding& l, const StepOvers& over);

}  // namespace glissade::walk
