#pragma once
#include <Eigen/Core>
#include <array>
#include <string>
#include <vector>

#include "core/walk/footsteps.h"

namespace glissade::walk {

/// Which feet carry the robot: both, or the named one alone.
enum class Support { kDouble, kLeft, kRight };
const char* supportName(Support s);  ///< "double", "left", "right"

struct WalkSample {
  double t = 0;
  Eigen::VectorXd q;
  Eigen::Vector3d com = Eigen::Vector3d::Zero();  ///< of the whole-body configuration
  Eigen::Vector2d zmp_ref = Eigen::Vector2d::Zero();
  Eigen::Vector2d zmp_cart = Eigen::Vector2d::Zero();  ///< cart-table ZMP of the preview CoM
  Eigen::Vector2d zmp = Eigen::Vector2d::Zero();       ///< multibody ZMP (filled afterwards)
  Support support = Support::kDouble;
  std::array<Footprint, 2> feet;  ///< where each foot is, or last stood while it swings
  double s = 0;                   ///< sliding-path parameter the posture follows
};

/// One step: the swing foot's lift-off and touch-down. A step over an obstacle (rise > 0)
/// lifts the sole to `height` and lowers it in place, over `rise` of the swing each.
struct Step {
  Footprint from, to;
  double t_lift = 0, t_land = 0, height = 0;
  double rise = 0;
};

/// Max residual of each IK task over the samples.
struct TaskResiduals {
  double feet = 0, com_xy = 0, com_z = 0, waist = 0;
  void merge(const TaskResiduals& o);
};

struct WalkTrajectory {
  double dt = 0.005;
  std::vector<WalkSample> samples;
  std::vector<Step> steps;
  TaskResiduals residuals;
  double duration() const { return samples.empty() ? 0.0 : samples.back().t - samples.front().t; }
  /// Appends another trajectory, shifting its times to follow this one.
  void append(const WalkTrajectory& next);
};

}  // namespace glissade::walk
