#pragma once
#include <string>
#include <vector>

#include "core/collision/collision_model.h"
#include "core/model/robot_model.h"

namespace glissade::sim {

/// What the simulated world is made of, besides the robot and the scene.
struct WorldOptions {
  double friction = 1.0;   ///< Coulomb coefficient of every contact
  double timestep = 1e-3;  ///< s
  /// Rotor inertia reflected through each joint's gearbox (kg m^2): a harmonic drive's rotor of
  /// 1e-5 kg m^2 at a 160:1 ratio gives about 0.26. It also keeps the servo of a light link (a
  /// foot, a wrist) stable at 1 ms steps.
  double armature = 0.3;
};

/// The rotor inertia reflected at joint `link` (kg m^2): o.armature for the robot's strongest
/// joint, less in proportion to its effort limit for a smaller one (a rotor's inertia grows with
/// its torque: a 3 N m wrist drive reflects a hundredth of a knee's). o.armature for all where
/// the URDF gives no limits.
double jointArmature(const model::RobotModel& robot, int link, const WorldOptions& o);

/// MuJoCo names of what the builder writes, so the simulator can find them in the compiled model.
std::string soleGeomName(int side);  ///< "sole_left", "sole_right"
/// The obstacle index of a geom name the builder wrote ("obstacle_3_0": obstacle 3, piece 0),
/// -1 for any other name.
int obstacleOfGeom(const char* name);

/// MJCF of the robot (bodies = links, joint frames and axes, URDF masses and inertias, the
/// collision shapes, a thin box under each sole, mimic joints as joint equalities; a free joint
/// at the root) standing on a floor among the obstacles as static geoms (meshes split into their
/// convex pieces, since MuJoCo collides a mesh as its hull). Robot geoms touch the floor and
/// the obstacles but not each other (self-collision is checked by verify); a foot touches the
/// floor only through its sole box, so the measured centre of pressure is the sole's.
std::string buildMjcf(const model::RobotModel& robot,
                      const std::vector<collision::Obstacle>& obstacles, const WorldOptions& o);

}  // namespace glissade::sim
