#include "core/walk/walk_report.h"

namespace glissade::walk {

void addWalkReport(nlohmann::json& j, const WalkPlan& p) {
  j["status"] = planning::statusName(p.status);
  j["message"] = p.ok ? p.message : "stage 2: " + p.message;
  j["stage2_seconds"] = p.seconds;
  j["path_min_clearance"] = j["min_clearance"];
  j["path_min_clearance_pair"] = j["min_clearance_pair"];
  const auto& tr = p.trajectory;
  j["walk_duration"] = p.ok ? tr.duration() : 0.0;
  j["footsteps"] = p.ok ? tr.steps.size() : 0;
  j["cuts"] = p.cuts;
  j["pieces"] = p.pieces;
  j["relaxed"] = p.relaxed;
  j["min_step_ratio"] = p.min_step_ratio;
  const auto& r = tr.residuals;
  j["max_task_residual"] = {
      {"feet", r.feet}, {"com_xy", r.com_xy}, {"com_z", r.com_z}, {"waist", r.waist}};
  // JSON has no infinity: null where no walk was made.
  auto orNull = [&](double v) { return p.ok ? nlohmann::json(v) : nlohmann::json(); };
  j["min_zmp_margin"] = orNull(p.min_zmp_margin);
  j["min_zmp_margin_t"] = orNull(p.min_zmp_margin_t);
  j["min_clearance"] = orNull(p.min_clearance.distance);
  j["min_clearance_pair"] =
      p.ok ? nlohmann::json({p.min_clearance.first, p.min_clearance.second}) : nlohmann::json();
  const WalkQuality& wq = p.quality;
  j["straight_distance"] = orNull(wq.straight_distance);
  j["base_path_length"] = orNull(wq.base_path_length);
  j["walk_speed"] = orNull(wq.walk_speed);
  j["stops"] = p.ok ? nlohmann::json(wq.stops) : nlohmann::json();
  j["upper_body_motion"] = orNull(wq.upper_body_motion);
  j["sideways_distance"] = orNull(wq.sideways_distance);
  j["real_time_factor"] = orNull(p.seconds > 0 ? tr.duration() / p.seconds : 0.0);
}

}  // namespace glissade::walk
