#pragma once
#include <string>

#include "core/planning/sliding_path.h"
#include "core/scene/scene.h"
#include "core/walk/preview_control.h"
#include "core/walk/walk_trajectory.h"

namespace glissade::walk {

struct AnimationOptions {
  FootstepLimits limits;
  double min_ratio = 0.2;   ///< shortest steps keep this share of the nominal time and height
  double zmp_edge = 0.02;   ///< short steps move the ZMP up to this far from the sole's inner edge
  double start_hold = 1.6;  ///< standing still first, as long as the preview window: less makes the
                            ///< preview's anticipation jerk the CoM at t = 0 (cm of ZMP error)
  double start_time = 0.4;  ///< first weight transfer (s)
  double end_time = 0.4;    ///< last weight transfer back to both feet (s)
  double settle = 0.8;      ///< standing still at the end, so the CoM comes to rest (s)
  double ik_tolerance = 1e-7;
};

struct PieceResult {
  bool ok = false;
  std::string message;
  WalkTrajectory trajectory;
};

/// Animates the sliding path between s_a and s_b into a walk that starts and ends at rest on
/// both feet (Dalibard et al. 2011, section V): footsteps on the path, a ZMP reference through
/// the sole centres (moving during double support), the CoM from preview control, swing feet,
/// and whole-body IK at every sample with the paper's priorities: (1) feet, (2) CoM x-y,
/// (3) CoM height, (4) waist vertical, (5) posture toward the path configuration at the
/// matching parameter. q_start is the configuration it starts from (IK warm start).
PieceResult animatePiece(const model::RobotModelPtr& m, const planning::SlidingPath& path,
                         double s_a, double s_b, const Eigen::VectorXd& q_start,
                         const scene::WalkParameters& wp, const PreviewGains& gains,
                         const AnimationOptions& options = {});

}  // namespace glissade::walk
