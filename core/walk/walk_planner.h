#pragma once
#include <string>

#include "core/planning/sliding_planner.h"
#include "core/walk/algorithm1.h"
#include "core/walk/walk_quality.h"

namespace glissade::walk {

struct WalkPlanOptions {
  Algorithm1Options algorithm;
  double clearance_every = 0.1;  ///< time between clearance measurements along the walk (s)
};

/// Stage 2's result: the walk, with the multibody ZMP filled in at every sample.
struct WalkPlan {
  bool ok = false;
  planning::Status status = planning::Status::kFailed;
  std::string message;
  WalkTrajectory trajectory;
  int cuts = 0, pieces = 0;
  int relaxed = 0;  ///< halves of shortened pieces given their strides back
  double min_step_ratio = 1;
  double seconds = 0;
  double min_zmp_margin = 0;    ///< multibody ZMP to the support polygon's edge (m, > 0 inside)
  double min_zmp_margin_t = 0;  ///< where it is smallest (s)
  collision::Contact min_clearance;  ///< smallest distance measured while certifying the walk
  WalkQuality quality;               ///< pace, stops, upper-body motion (ok only)
  std::vector<StrideSpan> profile;   ///< the strides it was made with (Algorithm 1's)
  bool warm = false;                 ///< made from Algorithm1Options::warm as it was
};

/// Runs Algorithm 1 on a sliding path and measures the multibody ZMP's support-polygon margins.
WalkPlan planWalk(const collision::CollisionModel& cm, const planning::SlidingPath& path,
                  const Eigen::VectorXd& start, const scene::WalkParameters& wp,
                  const WalkPlanOptions& options, const planning::Termination& stop);

}  // namespace glissade::walk
