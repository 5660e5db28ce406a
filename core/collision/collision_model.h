#pragma once
#include <Eigen/Geometry>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "core/collision/convex.h"
#include "core/model/robot_model.h"

namespace fcl {
template <typename S>
class CollisionGeometry;
template <typename S>
class CollisionObject;
template <typename S>
class BroadPhaseCollisionManager;
}  // namespace fcl

namespace glissade::collision {

using FclGeometryPtr = std::shared_ptr<fcl::CollisionGeometry<double>>;
/// A shape at the identity, copied for each use: FCL's constructors write the shape's local box
/// (computeLocalAABB), which would race with another thread's queries on a shared shape.
using FclObjectPtr = std::shared_ptr<const fcl::CollisionObject<double>>;

/// A fixed obstacle of the environment.
struct Obstacle {
  std::string name;
  model::Geometry geometry;  ///< origin is ignored: pose places it
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  /// Low and shallow enough for a foot to step over (scene key steppable, else by its size):
  /// stage 1 lets the lower legs pass through it, stage 2 steps over it.
  bool steppable = false;
};

/// One collision shape of the robot.
struct RobotGeometry {
  int link = 0;
  Eigen::Isometry3d placement;  ///< in the link frame
  FclObjectPtr fcl;             ///< copied into each CollisionData
  Eigen::Vector3d center;       ///< bounding-sphere centre, link frame
  double radius = 0;            ///< bounding-sphere radius
  /// Displacement bound: any point of the shape moves at most sum |dq_v| * r over these
  /// (velocity index, lever arm) pairs, plus the free-flyer terms below (Schwarzer et al. 2005).
  std::vector<std::pair<int, double>> levers;
  std::vector<int> lever_links;     ///< the link whose joint each lever turns about
  double base_lever = 0;            ///< lever arm about the free-flyer origin
  std::vector<ConvexPiece> pieces;  ///< convex pieces, geometry frame
  bool convex = true;               ///< every piece exact: distances by GJK, else by FCL's BVH
};

/// FCL shapes built once: robot BVHs (OBBRSS) and the environment's broadphase.
/// Immutable and shared between threads; per-thread state is in CollisionData.
class CollisionModel {
 public:
  CollisionModel(model::RobotModelPtr robot, std::vector<Obstacle> obstacles);
  ~CollisionModel();

  const model::RobotModel& robot() const { return *robot_; }
  const model::RobotModelPtr& robotPtr() const { return robot_; }
  const std::vector<RobotGeometry>& geometries() const { return geometries_; }
  const std::vector<Obstacle>& obstacles() const { return obstacles_; }
  const std::vector<std::shared_ptr<fcl::CollisionObject<double>>>& obstacleObjects() const {
    return obstacle_objects_;
  }
  const std::vector<Eigen::AlignedBox3d>& obstacleBoxes() const { return obstacle_boxes_; }
  /// Convex pieces of each obstacle, world frame; obstacleConvex(k) when all are exact.
  const std::vector<std::vector<ConvexPiece>>& obstaclePieces() const { return obstacle_pieces_; }
  bool obstacleConvex(int k) const { return obstacle_convex_[k]; }
  /// Geometry index pairs checked for self-collision.
  const std::vector<std::pair<int, int>>& selfPairs() const { return self_pairs_; }
  /// Per self pair: the levers of both shapes about the joints below their links' common
  /// ancestor. The base and the shared joints move the two rigidly together, so only these
  /// joints can bring them closer.
  const std::vector<std::vector<std::pair<int, double>>>& selfPairLevers() const {
    return self_levers_;
  }
  const fcl::BroadPhaseCollisionManager<double>& broadphase() const { return *broadphase_; }
  /// Total triangles of the environment (primitives count 0).
  size_t obstacleTriangles() const;
  /// This model with the robot's lower legs (model::lowerLeg) not checked against the
  /// steppable obstacles: stage 1's, whose soles slide where the walk's feet will step over.
  /// Null when no obstacle is steppable.
  std::unique_ptr<CollisionModel> steppingOver() const;
  /// True when robot geometry g is not checked against obstacle k (steppingOver's models).
  bool skips(int g, int k) const {
    return !skip_.empty() && skip_[static_cast<size_t>(g) * obstacles_.size() + k];
  }

 private:
  model::RobotModelPtr robot_;
  std::vector<RobotGeometry> geometries_;
  std::vector<Obstacle> obstacles_;
  std::vector<std::shared_ptr<fcl::CollisionObject<double>>> obstacle_objects_;
  std::vector<Eigen::AlignedBox3d> obstacle_boxes_;
  std::vector<std::vector<ConvexPiece>> obstacle_pieces_;
  std::vector<bool> obstacle_convex_;
  std::vector<std::pair<int, int>> self_pairs_;
  std::vector<std::vector<std::pair<int, double>>> self_levers_;
  std::unique_ptr<fcl::BroadPhaseCollisionManager<double>> broadphase_;
  std::vector<bool> skip_;  ///< per (geometry, obstacle), row-major; empty: none skipped
  CollisionModel() = default;
};

/// A geometry's FCL shape (BVH with OBBRSS for meshes, scale applied) in an object at the
/// identity. Shared per mesh+scale.
FclObjectPtr fclPrototype(const model::Geometry& g);
/// A copy of a prototype, to place: copying reads the shape and writes nothing in it.
std::unique_ptr<fcl::CollisionObject<double>> copyObject(
    const fcl::CollisionObject<double>& prototype);

}  // namespace glissade::collision
