#pragma once
#include <Eigen/Core>
#include <vector>

namespace glissade::model {

/// A convex polytope as a closed triangle mesh, faces wound outward.
struct ConvexHull {
  std::vector<Eigen::Vector3d> vertices;   ///< hull vertices (a subset of the input points)
  std::vector<Eigen::Vector3i> triangles;  ///< indices into vertices, counter-clockwise outside
  double volume = 0;
};

/// The points' mean and the eigenvectors of their scatter as columns, least spread first (the
/// first is the normal of their best-fit plane).
Eigen::Matrix3d principalAxes(const std::vector<Eigen::Vector3d>& points, Eigen::Vector3d& mean);

/// Convex hull of points by qhull (Barber, Dobkin and Huhdanpaa 1996), reentrant and so thread
/// safe. A flat or collinear set gets 0.25 mm of thickness each side of its best-fit plane, so
/// that the hull still contains every point. Fewer than one point gives an empty hull.
ConvexHull convexHull(const std::vector<Eigen::Vector3d>& points);

}  // namespace glissade::model
