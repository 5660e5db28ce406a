#pragma once
#include <map>
#include <string>

#include "core/model/robot_model.h"

namespace glissade::model {

/// Loads a humanoid from its YAML profile (see docs/robots.md): the URDF with a
/// free-flyer root, the SRDF if named, feet, hands, half-sitting, locked joints and disabled
/// collision pairs. Throws LoadError naming the file, the key and what was expected.
RobotModelPtr loadRobot(const std::string& profile_path);

/// Sets q's joints to an SRDF group state's values; mimic joints are skipped (they follow their
/// masters). Throws LoadError naming the SRDF, the state and a joint that is not a movable joint.
void applyGroupState(const RobotModel& model, const std::string& srdf_path,
                     const std::string& state, const std::map<std::string, double>& values,
                     Eigen::VectorXd& q);

/// Link pairs never checked for self-collision: adjacent links (parent and child, seen through
/// fixed joints), plus the model's disabled_collisions.
bool collisionPairDisabled(const RobotModel& model, int a, int b);

}  // namespace glissade::model
