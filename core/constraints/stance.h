#pragma once
#include <string>

#include "core/model/robot_model.h"

namespace glissade::constraints {

/// How far a profile's half-sitting was from a statically stable stance (before) and what
/// projecting it onto one moved (after). Lengths in metres, angles in radians.
struct StanceReport {
  double sole_height[2] = {0, 0};  ///< before: each sole centre's height once both rest on z = 0
  double sole_tilt[2] = {0, 0};    ///< before: each sole's angle from flat
  double com_offset = 0;           ///< before: CoM x-y distance from the support centre
  double waist_tilt = 0;           ///< before: the waist's angle from vertical
  bool projected = false;          ///< the posture was off the stance and was moved onto it
  bool failed = false;             ///< no stance was found near it: half-sitting is as published
  std::string failure;             ///< then: the constraint left unmet and its residual
  double sole_moved = 0;           ///< largest sole-centre displacement
  double com_moved = 0;
  double point_moved = 0;  ///< largest displacement of any point of the robot's geometry
  double joint_change = 0;
  std::string joint;  ///< the joint that changed most
};

/// The stance Glissade plans from: both soles flat on z = 0, the CoM x-y over their midpoint,
/// the waist vertical, locked joints unmoved; the other joints kept near their published values
/// (a soft posture level). A published half-sitting is usually a little off it (rounded joint
/// values, a CoM model that differs from the URDF's masses).
StanceReport projectStance(model::RobotModel& robot);

/// loadRobot, then projectStance on its half-sitting.
model::RobotModelPtr loadRobotOnStance(const std::string& profile_path,
                                       StanceReport* report = nullptr);

}  // namespace glissade::constraints
