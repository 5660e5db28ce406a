#pragma once
#include <string>

#include "core/model/robot_model.h"

namespace glissade::model {

/// Loads a humanoid from its YAML profile (see README, "Robot profiles"): the URDF with a
/// free-flyer root, the SRDF if named, feet, hands, half-sitting, locked joints and disabled
/// collision pairs. Throws LoadError naming the file, the key and what was expected.
RobotModelPtr loadRobot(const std::string& profile_path);

/// Link pairs never checked for self-collision: adjacent links (parent and child, seen through
/// fixed joints), plus the model's disabled_collisions.
bool collisionPairDisabled(const RobotModel& model, int a, int b);

}  // namespace glissade::model
