#pragma once
#include <Eigen/Geometry>
#include <array>
#include <limits>
#include <string>
#include <vector>

#include "core/model/robot_model.h"
#include "core/planning/sliding_path.h"

namespace glissade::walk {

struct StepOvers;

/// A sole on the floor: its centre (x, y), its yaw, and the sliding-path parameter it comes from.
struct Footprint {
  model::Side side = model::kLeft;
  double x = 0, y = 0, yaw = 0;
  double s = 0;
  Eigen::Isometry3d pose() const;  ///< sole frame in the world (on z = 0, flat)
  /// Corners of a sole rectangle (length, width) at this footprint, counter-clockwise.
  std::array<Eigen::Vector2d, 4> corners(const Eigen::Vector2d& sole) const;
  /// The footprint of a sole frame (its position on the floor and its yaw).
  static Footprint fromSole(const Eigen::Isometry3d& sole, model::Side side, double s = 0);
};

/// Where the next right foot may land relative to the left one (the sliding-path animator of
/// Dalibard et al. 2011, ../shared/FACTS.md); mirrored for the left foot. footstepLimits() fills
/// it from the robot's gait and soles.
struct FootstepLimits {
  double x_min = 0, x_max = 0;
  double y_min = 0, y_max = 0;
  double yaw_min = 0, yaw_max = 0;
  Eigen::Vector2d sole = Eigen::Vector2d::Zero();  ///< sole rectangle (length, width)
  /// The two sole rectangles stay this far apart (m). It bounds sidesteps: 0.14 m wide soles
  /// close in to 0.15 m between centres, so a sidestep within HRP-2's 0.13-0.25 m covers 0.1 m.
  /// The walk's certified check covers the feet themselves.
  double clearance = 0.01;
  /// How far the moving foot may go from where it stood (m, rad): Algorithm 1 shortens steps
  /// with these where a walk collides.
  double max_stride = std::numeric_limits<double>::infinity();
  double max_turn = std::numeric_limits<double>::infinity();
  /// True when `next` (a right foot, or a left one mirrored) lies within the limits from
  /// `stance` and the two soles keep their clearance.
  bool allows(const Footprint& stance, const Footprint& next) const;
  /// True when `next`, not allowed, lies only too near `stance` (across, or soles too close) or
  /// too far behind it: a landing farther along the way may come within the limits, as when the
  /// way turns or goes sideways toward the stance foot's side.
  bool short_of(const Footprint& stance, const Footprint& next) const;
  /// True when the swing from `from` to `to` keeps the soles the clearance apart at the poses
  /// swingPose interpolates: a swing foot passes the stance foot low, and feet stand as tall as
  /// swings rise. Not judged where the foot starts within the clearance already.
  bool swingClears(const Footprint& stance, const Footprint& from, const Footprint& to) const;
};

/// Stride scales along the sliding path: scale[i] from s[i] (ascending, s[0] = 0) to the next.
/// Algorithm 1 finds where steps must be short; one walk then takes them there and nominal
/// steps elsewhere. Empty: 1 everywhere.
struct StrideProfile {
  std::vector<double> s, scale;
  double at(double param) const;
  /// The first parameter after `param` where the scale falls below at(param); infinity if none.
  double nextDrop(double param) const;
};

/// The limits with their stride and turn cut to `scale` of the nominal (1: unchanged).
FootstepLimits scaledLimits(const FootstepLimits& nominal, double scale);

/// Sole footprints of the sliding path's configuration at parameter s.
std::array<Footprint, 2> footprintsAt(const model::RobotModel& m, const planning::SlidingPath& path,
                                      double s);

/// Alternating footprints from s_begin to s_end (Dalibard et al. 2011, section V): each one is
/// the moving foot's pose on the sliding path at the farthest parameter that stays within the
/// limits from the stance foot; the last two bring the feet side by side at s_end. Footprints
/// lie on the path, so they are collision-free where the path is, and keep the soles apart (the
/// limits' sole size is taken from the model), except where a foot turns so far from the other
/// that their soles would meet: it is then set out sideways, off the path, and Algorithm 1's
/// certification covers it. Each landing leaves the other foot a swing clear of it to come
/// alongside. The first to move is the foot that goes farther. Empty when no step makes
/// progress.
/// With a stride profile, each step takes the scale where its moving foot stands, and lands
/// no farther than where a shorter scale begins.
/// Footprints keep off what the feet step over (`over`, when given): a foot stops short of such an
/// obstacle, and once the other is alongside it crosses to the nearest landing past it, within
/// the legs' crossing reach; where none is, the result is empty and `why` names the obstacle.
std::vector<Footprint> placeFootsteps(const model::RobotModel& m, const planning::SlidingPath& path,
                                      double s_begin, double s_end, FootstepLimits limits,
                                      const StrideProfile& profile = {},
                                      const StepOvers* over = nullptr, std::string* why = nullptr);

/// The limits of a gait's steps for the robot's soles (the larger of the two).
FootstepLimits footstepLimits(const model::RobotModel& m, const model::Gait& gait);

}  // namespace glissade::walk
