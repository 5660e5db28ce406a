#include "core/planning/report.h"

namespace glissade::planning {

nlohmann::json slidingReport(const SlidingResult& r, unsigned seed) {
  const bool solved = r.status == Status::kSolved;
  nlohmann::json j;
  j["status"] = statusName(r.status);
  j["message"] = r.message;
  j["seed"] = seed;
  j["stage1_seconds"] = r.seconds;
  j["path_length"] = r.path.length();
  j["path_configurations"] = r.path.size();
  j["max_residual"] = r.max_residual;
  j["start_moved"] = r.start_moved;
  // JSON has no infinity: null when there is no path to measure.
  j["min_clearance"] = solved ? nlohmann::json(r.min_clearance.distance) : nlohmann::json();
  j["min_clearance_pair"] =
      solved ? nlohmann::json({r.min_clearance.first, r.min_clearance.second}) : nlohmann::json();
  const auto& s = r.stats;
  j["stats"] = {{"samples", s.work.samples},
                {"projections", s.work.projections},
                {"projection_failures", s.work.projection_failures},
                {"state_checks", s.work.state_checks},
                {"segment_checks", s.work.segment_checks},
                {"segment_steps", s.work.segment_steps},
                {"start_tree", s.start_tree},
                {"goal_tree", s.goal_tree},
                {"waypoints", s.waypoints},
                {"shortcuts", s.shortcuts},
                {"limb_shortcuts", s.limb_shortcuts},
                {"base_shortcuts", s.base_shortcuts},
                {"turned", s.turned},
                {"squared", s.squared},
                {"cleared", s.cleared},
                {"passages_found", s.passages_found},
                {"passages_joined", s.passages_joined},
                {"goals", s.goals},
                {"rrt_seconds", s.rrt_seconds},
                {"shortcut_seconds", s.shortcut_seconds},
                {"limb_shortcut_seconds", s.limb_shortcut_seconds},
                {"base_shortcut_seconds", s.base_shortcut_seconds},
                {"turn_seconds", s.turn_seconds},
                {"clearance_seconds", s.clearance_seconds}};
  return j;
}

}  // namespace glissade::planning
