#pragma once
#include <Eigen/Geometry>
#include <cstdint>
#include <memory>
#include <vector>

#include "render/draw_list.h"

namespace glissade::render {

/// Static scene geometry merged for drawing: the meshes of one texture (or none) within one
/// cell of the floor, in world coordinates, their colours baked per vertex. A building of a
/// hundred links becomes a few dozen draw calls, each culled to the view by its box.
struct MeshBatch {
  std::shared_ptr<const model::Mesh> mesh;  ///< world coordinates, per-vertex colours
  std::shared_ptr<const Image> texture;
  Eigen::AlignedBox3f bounds;
};

/// Merges the meshes (environment objects: they move only when edited) by texture and by
/// `cell` x `cell` metre square of the floor that their centres fall in, each mesh with its
/// flat patches re-triangulated (simplifiedMesh).
std::vector<MeshBatch> batchMeshes(const std::vector<const DrawMesh*>& meshes, float cell = 4.f);

/// A value that changes when any of the meshes, their placements, colours or textures do.
std::uint64_t batchSignature(const std::vector<const DrawMesh*>& meshes);

/// World box of a mesh of local bounds [lo, hi] placed by `model`.
Eigen::AlignedBox3f worldBounds(const Eigen::Matrix4f& model, const Eigen::Vector3f& lo,
                                const Eigen::Vector3f& hi);

/// True when the box lies wholly outside one plane of the view volume of `view_projection`
/// (Gribb and Hartmann's planes from the matrix rows).
bool outsideView(const Eigen::Matrix4f& view_projection, const Eigen::AlignedBox3f& box);

}  // namespace glissade::render
