#pragma once
#include <string>

#include "core/model/robot_data.h"
#include "core/planning/sliding_path.h"
#include "core/scene/scene.h"

namespace glissade::planning {

struct PathCheckOptions {
  double max_motion = 0.005;  ///< no robot point moves more than this between two checks (m)
  double tolerance = 1e-4;    ///< constraint residual at the path's configurations
  double between = 1e-3;  ///< residual allowed between them (interpolation bows off the manifold)
  double start_tolerance = 0.05;  ///< configuration distance from the scene's start
  double goal_tolerance = 1e-3;   ///< base pose (m, rad) or hand point (m) at the end
};

struct PathCheck {
  bool ok = true;
  std::string violation;  ///< the first one: what, where, which links, what value
  double at = 0;          ///< path parameter of the violation
  long samples = 0;       ///< configurations checked
  double max_residual = 0;
  double min_clearance = 0;  ///< at the path's configurations
};

/// Distance of q from the scene's goal in the goal's own unit (base pose: max of m and rad; hand
/// point: m; configuration: 0 or 1 beyond 0.05), naming what was measured.
double goalError(const scene::Scene& scene, const model::RobotModel& m, model::RobotData& d,
                 const Eigen::VectorXd& q, std::string& what);

/// Re-checks a sliding path independently of the planner: it starts at the scene's start and
/// ends at its goal; dense interpolation (displacement bounds keep every robot point's motion
/// between checks under max_motion) checked for collisions with FCL, joint limits and the
/// static-stability constraints defined by its first configuration.
PathCheck checkSlidingPath(const scene::Scene& scene, const collision::CollisionModel& cm,
                           const SlidingPath& path, const PathCheckOptions& options = {});

}  // namespace glissade::planning
