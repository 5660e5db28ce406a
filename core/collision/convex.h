#pragma once
#include <Eigen/Geometry>
#include <vector>

#include "core/model/mesh.h"
#include "core/model/robot_model.h"

namespace glissade::collision {

/// A sphere-swept convex hull of points: {x + r u : x in hull(vertices), |u| <= 1}.
struct ConvexPiece {
  std::vector<Eigen::Vector3d> vertices;             ///< in the owner's frame
  double sweep = 0;                                  ///< sphere-swept radius (spheres: the radius)
  Eigen::Vector3d center = Eigen::Vector3d::Zero();  ///< bounding sphere, owner's frame
  double radius = 0;                                 ///< bounding sphere radius (sweep included)
  bool exact = true;        ///< false when the hull is larger than the shape (a non-convex part)
  Eigen::Matrix3Xd points;  ///< the vertices as columns, for GJK's vectorised support search
  /// Per vertex, its neighbours along the hull's edges, for a hill-climbing support search
  /// (only for exact hulls, where a local maximum is the global one); empty: scan them all.
  std::vector<std::vector<int>> neighbours;

  /// Moves the piece by a rigid transform (vertices, points and bounding sphere).
  void transform(const Eigen::Isometry3d& m);
};

/// Splits a geometry into convex pieces in its own frame: one per connected component of a
/// mesh (scale applied); a non-convex component becomes one piece per triangle, or, past 256
/// triangles, is kept as its hull with exact = false (distances then go through FCL); a box
/// as its corners, a cylinder as a circumscribed prism, a sphere as a swept point.
/// Every piece contains its part of the shape, so distances to pieces never overestimate.
std::vector<ConvexPiece> convexPieces(const model::Geometry& g);

/// Certified lower bound on the distance between two posed pieces, within `tolerance` of the
/// true distance when GJK converges (Gilbert, Johnson and Keerthi 1988; the bound is the
/// support-plane gap v.w/|v|). Returns 0 when they touch or overlap.
double convexDistance(const ConvexPiece& a, const Eigen::Isometry3d& pose_a, const ConvexPiece& b,
                      const Eigen::Isometry3d& pose_b, double tolerance = 1e-5);

}  // namespace glissade::collision
