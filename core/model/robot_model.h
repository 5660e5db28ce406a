#pragma once
#include <Eigen/Geometry>
#include <array>
#include <memory>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "core/model/gait.h"
#include "core/model/mesh.h"

namespace glissade::model {

enum class JointType { Fixed, Revolute, Continuous, Prismatic, FreeFlyer };

/// A visual or collision shape attached to a link (URDF conventions).
struct Geometry {
  enum class Shape { Box, Cylinder, Sphere, Mesh };
  Shape shape = Shape::Box;
  Eigen::Vector3d size =
      Eigen::Vector3d::Zero();       ///< box: sides; cylinder: (r, length, 0); sphere: (r, 0, 0)
  std::shared_ptr<const Mesh> mesh;  ///< Shape::Mesh only
  /// A collision proxy's convex pieces (collision_geometry), mesh holding them all; empty else.
  std::vector<std::shared_ptr<const Mesh>> pieces;
  Eigen::Vector3d scale = Eigen::Vector3d::Ones();           ///< mesh scale
  std::string uri;                                           ///< mesh URI as written in the file
  Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();  ///< placement in the link frame
  Eigen::Vector4f color = Eigen::Vector4f(0.7f, 0.7f, 0.7f, 1.f);  ///< RGBA
  /// Largest distance from the geometry origin to any of its points.
  double boundingRadius() const;
  /// Axis-aligned box of the shape in its own frame (scale applied).
  Eigen::AlignedBox3d localBox() const;
  /// Points of the shape in the link frame (origin applied) whose convex hull is the shape:
  /// mesh vertices, box corners, cylinder end circles as 24-gons, sphere poles and equator.
  std::vector<Eigen::Vector3d> points() const;
};

/// A rigid body with the joint that joins it to its parent.
struct Link {
  std::string name;
  int parent = -1;         ///< parent link index, -1 for the root
  std::string joint_name;  ///< URDF name of the joint to the parent ("root" for the root)
  JointType joint_type = JointType::Fixed;
  Eigen::Isometry3d placement = Eigen::Isometry3d::Identity();  ///< joint frame in parent frame
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();              ///< unit axis, joint frame
  int idx_q = -1;  ///< first position index, -1 if the joint has no dof
  int idx_v = -1;  ///< first velocity index, -1 if the joint has no dof
  /// URDF <mimic>: the link whose joint this one follows (value = multiplier * master + offset),
  /// -1 if independent. A mimic joint has no dof of its own (idx_q = idx_v = -1).
  int mimic = -1;
  double multiplier = 1;
  double offset = 0;
  double mass = 0;
  Eigen::Vector3d com = Eigen::Vector3d::Zero();      ///< centre of mass, link frame
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();  ///< about the com, link axes
  std::vector<Geometry> visuals;
  std::vector<Geometry> collisions;       ///< what collision checks use (collision_geometry)
  std::vector<Geometry> urdf_collisions;  ///< as the URDF writes them, when collisions differ
  int nq() const { return joint_type == JointType::FreeFlyer ? 7 : (idx_q < 0 ? 0 : 1); }
  int nv() const { return joint_type == JointType::FreeFlyer ? 6 : (idx_v < 0 ? 0 : 1); }
};

/// A named frame rigidly attached to a link.
struct Frame {
  std::string name;
  int link = 0;
  Eigen::Isometry3d placement = Eigen::Isometry3d::Identity();  ///< in the link frame
};

/// A foot of the humanoid profile: the sole rectangle lies in the link's x-y plane.
/// What a robot link's collision mesh becomes before collision checking (profile key
/// collision_geometry). Convex pieces contain the mesh, so a certificate for them holds for it.
enum class CollisionGeometry {
  Exact,          ///< the mesh as written
  Hull,           ///< one convex hull per mesh
  Decomposition,  ///< the hull where it is tight, else a few hulls of parts of the mesh
};

/// What one collision mesh of a link became (collision_geometry): for check-robot's report.
struct CollisionProxySummary {
  int link = -1;
  std::string uri;       ///< the mesh as the URDF names it
  size_t triangles = 0;  ///< of the mesh
  int pieces = 1;  ///< convex pieces it became (1: its hull, or itself when convex; 0: no hull)
  double mesh_volume = 0;    ///< enclosed volume (estimated on a grid when the mesh is open)
  double pieces_volume = 0;  ///< summed volumes of the pieces
  bool convex = false;       ///< the mesh was convex already and is kept as it is
};

struct Foot {
  int link = -1;
  int frame = -1;  ///< frame at the sole centre, link-aligned
  Eigen::Vector3d sole_center = Eigen::Vector3d::Zero();
  Eigen::Vector2d sole_size = Eigen::Vector2d::Zero();  ///< (length along x, width along y)
};

struct Hand {
  std::string name;
  int link = -1;
  int frame = -1;  ///< frame at the hand point, link-aligned
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
};

enum Side { kLeft = 0, kRight = 1 };
/// The other foot's side.
inline Side otherSide(Side side) {
  return side == kLeft ? kRight : kLeft;
}

/// Everything constant about a robot: built by the loaders, never changed afterwards.
/// Links come in topological order (a parent before its children).
struct RobotModel {
  std::string name;
  std::string urdf_path;
  std::vector<Link> links;
  std::vector<Frame> frames;  ///< frame i < links.size() is link i itself; soles and hands follow
  int nq = 0;
  int nv = 0;
  bool free_flyer = false;
  Eigen::VectorXd lower;           ///< position limits (nq); free-flyer position -inf..inf
  Eigen::VectorXd upper;           ///< (nq)
  Eigen::VectorXd velocity_limit;  ///< (nv)
  Eigen::VectorXd effort_limit;    ///< (nv) URDF <limit effort>, inf where absent or 0
  /// Profile key effort_limits: published (the motors' real limits: a walk that needs more
  /// fails verify, simulate clamps at them) or placeholder (the default: reported, not held).
  bool effort_limits_published = false;
  std::vector<std::string> q_names;  ///< configuration column names (nq)
  /// Per link: links root..itself whose joint moves (has a dof or mimics one).
  std::vector<std::vector<int>> supports;
  std::vector<std::vector<int>> subtree;  ///< per link: itself and all its descendants

  // Humanoid profile (empty for environment models).
  std::array<Foot, 2> feet;  ///< kLeft, kRight
  std::vector<Hand> hands;
  Eigen::VectorXd half_sitting;    ///< (nq), base placed so that both soles rest on z = 0
  std::vector<int> locked_joints;  ///< links whose joint is held at its half-sitting value
  std::set<std::pair<int, int>> disabled_collisions;  ///< link pairs (a < b) never checked
  Gait gait;  ///< the profile's walk: keys over derivedGait's
  /// Planner margins (profile walk: keys; a scene's planner: keys go over them): the clearance
  /// every certified segment keeps, and the room stage 1 leaves the walk's sway (0: the margin).
  double margin = 1e-3;
  double clearance = 0;
  /// Profile key collision_geometry, and what each link's collision meshes became (link order).
  CollisionGeometry collision_geometry = CollisionGeometry::Exact;
  std::vector<CollisionProxySummary> collision_proxies;

  int linkIndex(const std::string& link_name) const;    ///< -1 if absent
  int jointLink(const std::string& joint_name) const;   ///< link of the joint, -1 if absent
  int frameIndex(const std::string& frame_name) const;  ///< -1 if absent
  int handIndex(const std::string& hand_name) const;    ///< -1 if absent
  double totalMass() const;
  int actuatedJoints() const;  ///< joints with a dof, free-flyer excluded
  /// Value of link l's joint (its master's through the mimic relation), 0 when fixed.
  double jointValue(int l, const Eigen::VectorXd& q) const;
  /// Range of link l's own joint value (a mimic's is its master's range mapped).
  std::pair<double, double> jointRange(int l) const;
  /// Velocity index driving link l's joint and d(value)/d(that velocity); (-1, 0) when fixed.
  std::pair<int, double> jointDriver(int l) const;
  /// Per link: on the chain from the root to either foot (the legs, the root included).
  std::vector<bool> onFootChains() const;
  /// Throws std::invalid_argument("expected nq=36, got 35") when the size is wrong.
  void checkConfiguration(const Eigen::VectorXd& q) const;
  /// The half-sitting configuration moved to base pose (x, y, yaw) on the floor.
  Eigen::VectorXd halfSittingAt(double x, double y, double yaw) const;
};

using RobotModelPtr = std::shared_ptr<const RobotModel>;

}  // namespace glissade::model
