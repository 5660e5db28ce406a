#pragma once
#include <Eigen/Geometry>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "core/collision/collision_model.h"
#include "core/model/robot_model.h"
#include "core/model/step_over.h"

namespace glissade::scene {

/// Something drawn in the environment (visual geometry at a world pose).
struct VisualItem {
  std::string name;
  model::Geometry geometry;  ///< origin already folded into pose
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  int object = -1;  ///< index in Scene::objects it comes from
};

/// One entry of the scene's environment list, as written (kept so scenes can be saved).
struct ObjectSpec {
  std::string name;
  std::string urdf;                      ///< a URDF of objects, or empty
  std::map<std::string, double> joints;  ///< URDF joint values (drawers, doors); others 0
  model::Geometry geometry;              ///< for a primitive or a mesh (uri relative to scene)
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  /// What its meshes become for collision checks (key collision): as written by default, as a
  /// table's hull would fill the space under it; hull or decomposition where the user asks.
  model::CollisionGeometry collision = model::CollisionGeometry::Exact;
  /// Key steppable: whether the feet may step over it; unset, its size decides
  /// (collision::steppableBySize with the robot's StepOver).
  std::optional<bool> steppable;
};

struct BasePose {
  double x = 0, y = 0, yaw = 0;
};

/// Where the robot starts or must go.
struct Goal {
  enum class Kind { kBase, kConfiguration, kHand };
  Kind kind = Kind::kBase;
  BasePose base;                                       ///< kBase
  Eigen::VectorXd configuration;                       ///< kConfiguration (nq)
  std::string hand;                                    ///< kHand: profile hand name
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  ///< kHand target point, world
  std::optional<Eigen::Vector3d> rpy;  ///< kHand optional orientation (roll, pitch, yaw)
};

struct PlannerParameters {
  unsigned seed = 1;
  double timeout = 30;   ///< s
  double margin = 1e-3;  ///< clearance every certified segment keeps (m)
  /// Clearance the sliding path keeps from the environment, if larger (m): room for the walk's
  /// sway around it (0: the margin).
  double clearance = 0;
  Eigen::Vector2d bounds_lo = Eigen::Vector2d(-5, -5);  ///< base x-y sampling region
  Eigen::Vector2d bounds_hi = Eigen::Vector2d(5, 5);
  /// Base yaw the sliding path keeps to (rad): a robot that must walk forward, not sideways.
  double yaw_lo = -M_PI, yaw_hi = M_PI;
  /// Stage 1 stops after this many sampled configurations (0: no limit): a limit on work, so a
  /// seed gives the same verdict on any machine, however fast, which a timeout does not.
  long max_samples = 0;
};

/// The walk of a scene: the robot's gait (its profile's, or derived from its dimensions) with
/// the scene's `walk:` keys over it, and the preview controller's period and window.
struct WalkParameters : model::Gait {
  double dt = 0.005;     ///< preview control period (s)
  double preview = 1.6;  ///< preview window (s)
};

/// The robot's gait with the default period and window.
WalkParameters walkParameters(const model::RobotModel& robot);

/// A planning problem: robot, environment, start, goal and parameters.
struct Scene {
  std::string path;
  std::string name;
  std::string robot_profile;  ///< as written in the file (relative to it)
  model::RobotModelPtr robot;
  model::StepOver step_over;  ///< what the robot's legs step over (measured on loading)
  std::vector<ObjectSpec> objects;
  std::vector<VisualItem> visuals;
  std::vector<collision::Obstacle> obstacles;
  Goal start;                           ///< kBase or kConfiguration
  Eigen::VectorXd start_configuration;  ///< (nq)
  Goal goal;
  PlannerParameters planner;
  WalkParameters walk;
};

/// Loads a scene file (see docs/scenes.md). Throws LoadError naming the file, the key and
/// what was expected.
Scene loadScene(const std::string& path);

/// Rebuilds visuals and obstacles from the objects (after an edit), loading meshes and URDFs
/// not loaded yet. Throws LoadError naming the scene file and the object.
void rebuildEnvironment(Scene& s);

/// Sets start_configuration from start (half-sitting at a base pose, or the configuration).
void updateStart(Scene& s);

/// A path as written in the scene (relative to its folder) made usable from here.
std::string sceneRelative(const Scene& s, const std::string& p);

/// A file (absolute, or relative to the working folder) relative to `dir` where it can be,
/// else absolute: how scene files refer to what they use.
std::string relativePath(const std::string& file, const std::string& dir);

/// A full configuration from a map of column names (root_x.. and joint names) over half-sitting.
Eigen::VectorXd configurationFromColumns(const model::RobotModel& robot,
                                         const std::map<std::string, double>& columns,
                                         const std::string& where);

}  // namespace glissade::scene
