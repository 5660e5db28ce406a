#pragma once
#include <Eigen/Core>
#include <vector>

#include "core/model/mesh.h"

namespace glissade::model {

/// One connected part of a mesh: welded vertices (scale applied) and its triangles.
struct MeshPart {
  std::vector<Eigen::Vector3d> vertices;
  std::vector<Eigen::Vector3i> triangles;  ///< indices into vertices
};

/// Splits a mesh into its connected parts. Files repeat a position for each face that uses it
/// (per-face normals, STL), and exporters leave near-duplicates (a pole written as a ring of
/// points 1e-7 m apart): points closer than 1e-5 of the mesh's size are welded first, so that
/// faces connect. Lone vertices (parts of fewer than 3) are dropped.
std::vector<MeshPart> meshParts(const Mesh& mesh, const Eigen::Vector3d& scale);

/// True when no vertex lies more than 0.5% of the part's size in front of the plane of any
/// face, nor outside any boundary edge within that face's plane (what makes a flat polygon with
/// a notch, such as a wall's face around a doorway, non-convex): tessellated round shapes
/// (non-planar quads) pass, an L-shape does not. Its hull then exceeds it by at most that much.
bool isConvex(const MeshPart& part);

/// Volume enclosed by a closed part (every edge shared by two faces), by the divergence
/// theorem; a negative value when the part is open.
double closedVolume(const MeshPart& part);

}  // namespace glissade::model
