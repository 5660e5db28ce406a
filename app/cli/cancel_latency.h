#pragma once
#include <nlohmann/json.hpp>
#include <string>

namespace glissade::cli {

/// bench --cancels N: plans the scene (both stages) on a worker thread, as the app does, and
/// presses Cancel from this thread at N moments drawn uniformly over an uncancelled plan's
/// duration (seeded: the same moments every run). Measures how long each plan takes to stop
/// after Cancel. Returns {scene, cancels, stopped_stage1, stopped_stage2, finished_first,
/// median_stop_seconds, max_stop_seconds}.
nlohmann::json cancelLatency(const std::string& scene_path, int cancels);

}  // namespace glissade::cli
