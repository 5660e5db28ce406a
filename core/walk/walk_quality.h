#pragma once
#include "core/planning/sliding_path.h"
#include "core/scene/scene.h"
#include "core/walk/walk_trajectory.h"

namespace glissade::walk {

/// How a person would judge a walk (issue #13): is it at the gait's pace, does it stop, does the
/// upper body keep still.
struct WalkQuality {
  double straight_distance = 0;  ///< base, start to end of the sliding path, on the floor (m)
  double base_path_length = 0;   ///< the sliding path's base on the floor (m)
  double walk_speed = 0;         ///< straight distance / walk duration (m/s)
  int stops = 0;                 ///< standing still on both feet longer than a step, mid-walk
  double upper_body_motion = 0;  ///< summed joint travel of every joint not on a leg (rad)
  /// Floor distance covered by steps more sideways than forward (m): half of each such step's
  /// foot displacement, as a step pair moves the body by the mean of its two. HRP-2's gait
  /// covers 0.2 m a step forward and 5 cm sideways, so this is where a slow walk's time goes.
  double sideways_distance = 0;
};

WalkQuality measureQuality(const model::RobotModel& m, const planning::SlidingPath& path,
                           const WalkTrajectory& walk, const scene::WalkParameters& wp);

}  // namespace glissade::walk
