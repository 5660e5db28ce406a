#pragma once
#include <functional>
#include <string>

#include "core/planning/sliding_path.h"
#include "core/scene/scene.h"
#include "core/walk/preview_control.h"
#include "core/walk/step_overs.h"
#include "core/walk/walk_trajectory.h"

namespace glissade::walk {

/// How a piece is animated; the gait itself (footstep limits, timing, step height, the ZMP's
/// inner edge) is the scene's WalkParameters.
struct AnimationOptions {
  double step_scale = 1;   ///< scales the limits' forward and yaw ranges: Algorithm 1 halves it
                           ///< where a walk collides, for shorter, faster, lower steps
  StrideProfile strides;   ///< when not empty, the scale along the path (step_scale unused)
  double min_ratio = 0.1;  ///< shortest steps keep this share of the nominal time and height
  /// and double support at least this share of its own: a short step's weight moves from one
  /// sole to the other no faster than a nominal step's (at 0.25 the simulated CoP lagged the
  /// ZMP by 4-19 cm rms through runs of short steps, and the base drifted 3-7 cm)
  double min_double_ratio = 1.0;
  /// Standing still first (s), while the CoM leaves rest for the preview's trajectory
  /// (previewTrackAtRest). The preview starts preview_lead earlier, 1.2 s before the first
  /// transfer with the stand, on a reference held still: its gains that far ahead hold
  /// 0.8-1.7 % of their sum (zc 0.65-1 m), so it starts nearly at rest. Begun from rest 0.8-1 s
  /// before (4-8 %), it took the multibody ZMP of some walks out of the polygon at t = 0.01 s,
  /// by up to 4 cm.
  double start_hold = 0.6;
  double preview_lead = 0.6;
  /// First weight transfer of nominal steps (s), and the last, back onto both feet: twice the
  /// gait's double support. The CoM is under way by then (preview_lead). At 0.4 s each the
  /// development half walked 48 s longer over its 113 walks; at 0.1 s, 23 s shorter with the
  /// same median pace, and the cart's ZMP farther off its reference at the end.
  double start_time = 0.2;
  double end_time = 0.2;
  /// Standing still at the end (s), while the CoM comes to rest on the feet's centre. The
  /// preview's CoM alone settles with the closed loop's time constant (0.29 s): it took 1.6 s to
  /// come within the 1 mm the goal allows.
  double settle = 0.5;
  int rock_half_cycles = 3;  ///< short steps start (end) rocking on both feet this many times with
                             ///< growing (falling) amplitude: the section-IV transient, so the
                             ///< first weight shift does not swing the CoM out
  /// Peak joint speed of the posture during a swing (rad/s): a quarter of the shipped robots'
  /// lowest URDF limit (4 rad/s). At 0.5 the swings that raise an arm between the chairs took up
  /// to 2.6 s (seeds 1-16: 352.1 s of walk, against 269.9 s at 1 rad/s).
  double posture_speed = 1.0;
  double posture_acceleration = 8.0;  ///< and its peak acceleration (rad/s^2)
  double posture_gain = 0.2;      ///< share of the posture error the upper body closes per sample
  double waist_smoothing = 0.05;  ///< the waist's yaw rounds the path's corners over +-this (s)
  /// Where the sliding path ducks, the CoM's height follows it smoothed over +-this (s): about
  /// two steps to sink 10 cm, its vertical acceleration a few % of g.
  double duck_window = 0.3;
  double ik_tolerance = 1e-7;
  /// A piece whose multibody ZMP comes closer than this to the support polygon's edge (m) is
  /// generated again from a preview pass that corrects the ZMP error; 0 or less: no correction
  /// (a ZMP outside the polygon still fails the piece).
  double zmp_correction_below = 0.01;
  int zmp_corrections = 2;  ///< at most this many passes; a ZMP still outside fails the piece
  /// What the feet step over: footsteps keep off it, and a swing over it lifts the sole over
  /// its top, rising and falling in place (crossing_rise of the swing each), within a swing
  /// crossing_time times the nominal and weight transfers crossing_transfer times theirs.
  StepOvers step_overs;
  double crossing_rise = 0.25;
  double crossing_time = 1.0;
  double crossing_transfer = 3;
};

struct PieceResult {
  bool ok = false;
  std::string message;
  WalkTrajectory trajectory;
};

/// Watches a piece as it is generated, every few samples: given the samples [begin, end) made
/// since the last call, returns the index of the first bad one (setting why), or -1. Algorithm 1
/// certifies collisions this way, so a colliding piece stops where it collides.
using SampleMonitor =
    std::function<long(const WalkTrajectory& piece, size_t begin, size_t end, std::string& why)>;

/// Animates the sliding path between s_a and s_b into a walk that starts and ends at rest on
/// both feet (Dalibard et al. 2011, section V): footsteps on the path, a ZMP reference through
/// the sole centres (moving during double support), the CoM from preview control, swing feet,
/// and whole-body IK at every sample with the paper's priorities: (1) feet, (2) CoM x-y,
/// (3) CoM height, (4) waist vertical, (5) posture toward the path configuration at the
/// matching parameter. q_start is the configuration it starts from (IK warm start).
PieceResult animatePiece(const model::RobotModelPtr& m, const planning::SlidingPath& path,
                         double s_a, double s_b, const Eigen::VectorXd& q_start,
                         const scene::WalkParameters& wp, const PreviewGains& gains,
                         const AnimationOptions& options = {}, const SampleMonitor& monitor = {});

}  // namespace glissade::walk
