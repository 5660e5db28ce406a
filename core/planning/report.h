#pragma once
#include <nlohmann/json.hpp>

#include "core/planning/sliding_planner.h"

namespace glissade::planning {

/// The stage-1 keys of report.json: status, message, seed, stage1_seconds, path_length,
/// max_residual, min_clearance (with its pair) and stats.
nlohmann::json slidingReport(const SlidingResult& r, unsigned seed);

}  // namespace glissade::planning
