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

/// The steppable obstacles of a collision model, with the robot's measured StepOver.
StepOvers stepOvers(const collision::CollisionModel& cm);

}  // namespace glissade::walk
