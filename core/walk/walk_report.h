#pragma once
#include <nlohmann/json.hpp>

#include "core/walk/walk_planner.h"

namespace glissade::walk {

/// Adds stage 2's keys to a stage-1 report: status and message of the whole plan,
/// stage2_seconds, walk_duration, footsteps, cuts, pieces, min_step_ratio, max_task_residual
/// (per task), min_zmp_margin (multibody) and its time, and min_clearance of the walk (the
/// sliding path's moves to path_min_clearance).
void addWalkReport(nlohmann::json& report, const WalkPlan& plan);

}  // namespace glissade::walk
