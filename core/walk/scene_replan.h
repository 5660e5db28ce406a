#pragma once
#include "core/walk/scene_planner.h"

namespace glissade::walk {

/// Both stages after an edit, as the app's live mode and bench --edits run them.
struct Replan {
  ScenePlan plan;
  bool repaired = false;    ///< the previous sliding path repaired, not planned whole
  int replanned = 0;        ///< its configurations planned again (0: it held as it was)
  bool walk_kept = false;   ///< the path held and the walk before, still certified, kept
  double path_seconds = 0;  ///< until the new sliding path, by the clock
  double walk_seconds = 0;  ///< until the new walk (both stages)
};

/// A walk's stride profile on the path `before`, mapped onto `after`, a repair of it: spans on
/// the configurations both paths share from the start keep their parameters, spans on those they
/// share to the end move with them, and the spans over the stretch between become one, at the
/// shortest of their strides. Empty when the paths share neither end.
std::vector<StrideSpan> mapProfile(const std::vector<StrideSpan>& profile,
                                   const planning::SlidingPath& before,
                                   const planning::SlidingPath& after);

/// Plans `edited` from the plan made before the edit (issue 38). The sliding path is repaired
/// (repairSliding) at the clearance it kept, within a quarter of the scene's timeout, and walked
/// again. Where the repair or its walk fails, the whole scene is planned (planScene), within
/// the same stop.
Replan replanScene(const scene::Scene& edited, const collision::CollisionModel& cm,
                   const ScenePlan& before, const planning::Termination& stop,
                   const planning::SlidingOptions& options = {});

}  // namespace glissade::walk
