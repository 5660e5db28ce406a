#pragma once
#include <Eigen/Geometry>
#include <memory>
#include <string>
#include <vector>

#include "core/model/robot_data.h"
#include "core/model/robot_model.h"
#include "core/planning/sliding_path.h"
#include "core/scene/scene.h"
#include "core/walk/walk_trajectory.h"
#include "render/image.h"

namespace glissade::render {

/// Pick tags of meshes that are not scene objects.
constexpr int kPickNone = -1, kPickRobot = -2, kPickHandTarget = -3;

/// A triangle mesh drawn with one colour unless the mesh has per-vertex colours.
struct DrawMesh {
  std::shared_ptr<const model::Mesh> mesh;
  Eigen::Matrix4f model = Eigen::Matrix4f::Identity();  ///< mesh frame (scale included) to world
  Eigen::Vector4f color = Eigen::Vector4f(0.7f, 0.7f, 0.7f, 1.f);
  std::shared_ptr<const Image> texture;  ///< the mesh's texture image, if it has one
  bool tinted = false;   ///< drawn in `color` alone, without its vertex colours (ghosts)
  int pick = kPickNone;  ///< what a click on it selects: an object index (>= 0) or a kPick tag
};

/// Line segments (pairs of points), drawn unlit.
struct DrawLines {
  std::vector<Eigen::Vector3f> points;
  Eigen::Vector4f color = Eigen::Vector4f::Ones();
  bool on_top = false;  ///< drawn over everything (editing handles)
};

/// What one frame shows; plain data, built without any GL (unit-tested), drawn by GlRenderer.
struct DrawList {
  std::vector<DrawMesh> meshes;
  std::vector<DrawLines> lines;
  Eigen::Vector4f background = Eigen::Vector4f(0.93f, 0.94f, 0.96f, 1.f);
  Eigen::AlignedBox3d bounds;  ///< of everything added
  /// The world's axes as the camera sees them, in the bottom-left corner (x red, y green,
  /// z blue): an interactive view's compass.
  bool axes_triad = false;
};

/// Overlays that can be switched on and off.
struct Overlays {
  bool com = true, zmp = true, footprints = true, support = true, path = true, ghosts = false,
       goal = true;
};

/// Colours of the overlays: distinct from the robot's grey and the floor.
namespace colors {
const Eigen::Vector4f kCom(0.85f, 0.1f, 0.1f, 1.f);
const Eigen::Vector4f kZmpRef(0.1f, 0.35f, 0.9f, 1.f);
const Eigen::Vector4f kZmpCart(0.1f, 0.7f, 0.9f, 1.f);
const Eigen::Vector4f kZmp(0.95f, 0.6f, 0.05f, 1.f);
const Eigen::Vector4f kLeft(0.15f, 0.65f, 0.2f, 1.f);
const Eigen::Vector4f kRight(0.7f, 0.2f, 0.7f, 1.f);
const Eigen::Vector4f kSupport(0.1f, 0.1f, 0.1f, 1.f);
const Eigen::Vector4f kPath(0.2f, 0.2f, 0.6f, 1.f);
const Eigen::Vector4f kGhost(0.62f, 0.7f, 0.88f, 1.f);
const Eigen::Vector4f kGoal(0.1f, 0.6f, 0.3f, 1.f);
const Eigen::Vector4f kBounds(0.45f, 0.5f, 0.6f, 1.f);
const Eigen::Vector4f kReplay(1.0f, 0.45f, 0.1f, 0.45f);  ///< translucent: the plan shows through
const Eigen::Vector4f kCop(0.8f, 0.05f, 0.45f, 1.f);
/// What a failed plan collides with, and the robot where it does (see-through).
const Eigen::Vector4f kFailure(0.9f, 0.12f, 0.08f, 1.f);
const Eigen::Vector4f kFailureRobot(0.9f, 0.12f, 0.08f, 0.55f);
}  // namespace colors

/// Another run of the walk (a physics simulation's), drawn translucent over the planned robot.
struct Replay {
  std::vector<double> t;
  std::vector<Eigen::VectorXd> q;
  std::vector<Eigen::Vector2d> cop;  ///< measured centre of pressure per sample, or empty
  /// The last sample at or before `time` (the first before it starts).
  size_t at(double time) const;
};

/// Unit meshes of the primitives (box of side 1, cylinder of radius 1 and length 1 along z,
/// sphere of radius 1), shared.
std::shared_ptr<const model::Mesh> unitBox();
std::shared_ptr<const model::Mesh> unitCylinder();
std::shared_ptr<const model::Mesh> unitSphere();

/// Adds a geometry at a world pose (primitives scaled from the unit meshes), with its mesh's
/// texture (meshTexture: one that cannot be read is a warning, and the material colour shows).
void addGeometry(DrawList& list, const model::Geometry& g, const Eigen::Isometry3d& pose,
                 const Eigen::Vector4f* color = nullptr);
/// The robot's visual geometry at the configuration forward kinematics put in data.
void addRobot(DrawList& list, const model::RobotModel& m, const model::RobotData& data,
              const Eigen::Vector4f* color = nullptr);
/// The scene's visuals; returns where each one's meshes start in list.meshes (and, last, where
/// the environment ends).
std::vector<size_t> addEnvironment(DrawList& list, const scene::Scene& scene);
/// A floor grid of lines every `step` metres over the x-y extent of `area`.
void addFloorGrid(DrawList& list, const Eigen::AlignedBox3d& area, double step = 0.5);
/// The walk's overlays at time t: CoM trajectory and current CoM with its floor projection, the
/// three ZMP trajectories and the current multibody ZMP, footprints, the support polygon.
void addWalkOverlays(DrawList& list, const model::RobotModel& m, const walk::WalkTrajectory& walk,
                     double t, const Overlays& on);
/// The replay's robot at t, translucent, and (with the ZMP overlay) its measured CoP: the trace
/// and the current point as a diagonal cross.
void addReplay(DrawList& list, const model::RobotModel& m, const Replay& r, double t,
               const Overlays& on);
/// The sliding path: the base's line and, with on.ghosts, the robot at `ghosts` configurations
/// spread along it.
void addSlidingPath(DrawList& list, const model::RobotModel& m, const planning::SlidingPath& path,
                    const Overlays& on, int ghosts = 5);
/// The goal: a ring with an arrow on the floor for a base pose, a ball for a hand target.
void addGoal(DrawList& list, const scene::Scene& scene);
/// planner.bounds, where stage 1 draws its bases: a dashed rectangle on the floor.
void addPlannerBounds(DrawList& list, const scene::Scene& scene);
/// The sample of a walk at time t (clamped).
size_t sampleAt(const walk::WalkTrajectory& walk, double t);

}  // namespace glissade::render
