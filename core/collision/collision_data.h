#pragma once
#include <Eigen/Geometry>
#include <memory>
#include <vector>

#include "core/collision/collision_model.h"

namespace glissade::collision {

/// Per-thread state of the collision queries: the robot's FCL objects at their current poses.
struct CollisionData {
  explicit CollisionData(const CollisionModel& model);
  ~CollisionData();
  std::vector<std::unique_ptr<fcl::CollisionObject<double>>> objects;  ///< per robot geometry
  std::vector<Eigen::Vector3d> centers;  ///< bounding-sphere centres, world (ngeometries)
  std::vector<Eigen::Isometry3d> poses;  ///< geometry poses, world (ngeometries)
  long queries = 0;                      ///< narrow-phase calls made (statistics)
};

}  // namespace glissade::collision
