#pragma once
#include <limits>
#include <string>
#include <vector>

#include "core/collision/collision_data.h"
#include "core/model/robot_data.h"

namespace glissade::collision {

/// A pair of bodies: a robot link against an obstacle or against another link.
struct Contact {
  std::string first;   ///< robot link
  std::string second;  ///< obstacle name or robot link
  bool self = false;
  double distance = 0;  ///< <= 0 in collision
};

/// Moves the robot's shapes to data.oMl (call after forwardKinematics).
void updatePlacements(const CollisionModel& model, const model::RobotData& rdata,
                      CollisionData& cdata);

/// True when any robot shape touches an obstacle or a non-disabled robot shape.
/// With contacts, every colliding pair is listed (else the search stops at the first).
bool inCollision(const CollisionModel& model, CollisionData& cdata,
                 std::vector<Contact>* contacts = nullptr, bool check_self = true);

/// Smallest distance between the robot and the obstacles and between checked robot pairs,
/// with the pair reached. Negative or zero in collision. With `up_to`, min(up_to, that distance),
/// sooner (pairs known farther are skipped); no pair is named when none is nearer.
Contact minimumDistance(const CollisionModel& model, CollisionData& cdata, bool check_self = true,
                        double up_to = std::numeric_limits<double>::infinity());

/// Distance between robot geometry g and obstacle k: a certified lower bound within 1e-5 m by
/// GJK where both are made of convex pieces, else exact by FCL's BVH. 0 or less on contact.
double obstacleDistance(const CollisionModel& model, CollisionData& cdata, int g, int k);
/// Distance between robot geometries a and b, as obstacleDistance.
double selfDistance(const CollisionModel& model, CollisionData& cdata, int a, int b);
/// Exact distances by FCL's BVH whatever the shapes (reference for tests and reports).
double fclObstacleDistance(const CollisionModel& model, CollisionData& cdata, int g, int k);
double fclSelfDistance(CollisionData& cdata, int a, int b);
/// Cheap lower bound of obstacleDistance from the bounding sphere and the obstacle's box.
double obstacleDistanceLowerBound(const CollisionModel& model, const CollisionData& cdata, int g,
                                  int k);

/// Distance from a world point to the nearest obstacle (infinity without obstacles).
double pointClearance(const CollisionModel& model, const Eigen::Vector3d& point);

}  // namespace glissade::collision
