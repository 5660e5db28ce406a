#pragma once
#include <Eigen/Core>
#include <vector>

namespace glissade::model {

/// Convex polygons on the floor (x, y), counter-clockwise.
using Polygon = std::vector<Eigen::Vector2d>;

/// Convex hull of points, counter-clockwise (Andrew's monotone chain).
Polygon convexHull2d(std::vector<Eigen::Vector2d> points);

/// Signed distance from p to the polygon's boundary: positive inside.
double polygonMargin(const Polygon& hull, const Eigen::Vector2d& p);

/// Distance between two convex polygons: 0 when they touch or overlap.
double polygonDistance(const Polygon& a, const Polygon& b);

/// The polygon's smallest width: over its edges, the farthest vertex from the edge's line
/// (rotating calipers: the narrowest strip holding it). With `normal`, also the unit normal of
/// the edge that strip stands on, pointing into the polygon.
double minimumWidth(const Polygon& hull, Eigen::Vector2d* normal = nullptr);

}  // namespace glissade::model
