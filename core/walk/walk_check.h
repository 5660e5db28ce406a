#pragma once
#include <limits>
#include <string>

#include "core/collision/queries.h"
#include "core/scene/scene.h"
#include "core/walk/joint_torques.h"
#include "core/walk/walk_trajectory.h"

namespace glissade::walk {

struct WalkCheckOptions {
  double max_motion = 0.005;  ///< no robot point moves more than this between collision checks (m)
  double slip = 1e-4;         ///< a supporting sole moves less than this while it supports (m, rad)
  double contact = 1e-4;      ///< supporting soles lie this close to the floor and level (m, rad)
  double com_height = 1e-4;   ///< CoM height stays within this of its start (m)
  /// or sinks by at most the legs' drop (model::StepOver) where the scene has obstacles to step
  /// over, whose lower legs keep this far from them (m)
  double step_over_clearance = 0.02;
  double waist = 1e-4;            ///< waist tilt from vertical (rad)
  double start_tolerance = 0.05;  ///< configuration distance from the scene's start
  double goal_tolerance = 1e-3;   ///< as for sliding paths
};

struct WalkCheck {
  bool ok = true;
  std::string violation;  ///< the first one: what, when (t and CSV line), which links, what value
  double at = 0;          ///< its time (s)
  long samples = 0;       ///< configurations checked for collisions
  double max_slip = 0, max_contact = 0, max_com_height = 0, max_waist = 0;
  double min_zmp_margin = 0;  ///< multibody ZMP recomputed from the configurations
  /// Smallest distance of the feet and shins (model::lowerLeg) to what they step over, and the
  /// pair; infinite when the scene has nothing to step over.
  collision::Contact step_over_clearance = {"", "", false, std::numeric_limits<double>::infinity()};
  /// Each joint's peak torque by inverse dynamics (joint_torques.h), highest share of its limit
  /// first; over a published limit (profile effort_limits) is a violation.
  std::vector<TorquePeak> torques;
};

/// Re-checks a walk from its configurations, times and support labels alone: it starts at the
/// scene's start and ends at its goal; dense collision checks (FCL) between samples, joint
/// limits; supporting soles flat on the floor and not slipping; CoM height at most the start's
/// and sunk no deeper than the gait's duck (and the legs' drop, where there is something to step
/// over, the lower legs step_over_clearance off it); waist
/// vertical; the multibody ZMP inside the support polygon of the supporting soles (their poses
/// by forward kinematics); joint torques within the effort limits when the profile publishes them.
WalkCheck checkWalk(const scene::Scene& scene, const collision::CollisionModel& cm,
                    const WalkTrajectory& walk, const WalkCheckOptions& options = {});

}  // namespace glissade::walk
