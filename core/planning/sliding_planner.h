#pragma once
#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/planning/manifold.h"
#include "core/planning/sliding_options.h"
#include "core/planning/sliding_path.h"
#include "core/planning/termination.h"
#include "core/scene/scene.h"

namespace glissade::planning {

enum class Status { kSolved, kTimeout, kCancelled, kInvalidStart, kInvalidGoal, kFailed };
/// "solved", "timeout", "cancelled", "invalid_start", "invalid_goal", "failed".
const char* statusName(Status s);

/// A start off the stability manifold is projected when that moves no point of the robot more
/// than this (m): rounding in a hand-typed or published posture, not a different stance.
constexpr double kStartMove = 0.05;
/// Share of its published effort an upper-body joint may spend holding a configuration of the
/// sliding path still: the rest is for the walk's accelerations and the servos' corrections.
constexpr double kStaticLoadShare = 0.8;

struct SlidingResult {
  Status status = Status::kFailed;
  std::string message;
  SlidingPath path;
  SlidingStats stats;
  double seconds = 0;
  double max_residual = 0;
  collision::Contact min_clearance;  ///< smallest distance over the path's configurations
  Eigen::VectorXd start;             ///< the start as planned (projected when it was close)
  double start_moved = 0;            ///< how far projecting the start moved the robot (m)
  std::vector<Eigen::VectorXd> goals;
};

/// Stage 1 (Dalibard et al. 2011, section III): a statically stable, collision-free sliding path
/// from the scene's start to its goal with OMPL's RRTConnect on the constraint manifold, every
/// local path certified, then shortcut. Seed, margin and sampling bounds from scene.planner.
SlidingResult planSliding(const scene::Scene& scene, const collision::CollisionModel& cm,
                          const SlidingOptions& options, const Termination& stop);

/// The manifold stage 1 plans on for a scene: its margins and, with published effort limits,
/// the upper body's static load held within them.
ManifoldOptions slidingManifold(const scene::Scene& scene, const model::RobotModel& robot,
                                const SlidingOptions& options);
/// Fills the path's residuals, max_residual and min_clearance.
void measurePath(Manifold& manifold, SlidingResult& result);

/// Names the colliding pairs: "LARM_LINK3 - chair_left, ...".
std::string describeContacts(const std::vector<collision::Contact>& contacts);

}  // namespace glissade::planning
