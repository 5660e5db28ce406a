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
  /// Simplified versions of mesh, finest first, for drawing far away.
  struct Level {
    std::shared_ptr<const model::Mesh> mesh;
    float error = 0;  ///< how far its surface may stray from mesh's (m)
  };
  std::vector<Level> coarser;
  /// The mesh to draw at `distance` (m) from the eye, where an error of e metres covers
  /// e * pixels_per_radian / distance pixels: the coarsest level within `max_pixels` (0, or
  /// the eye inside the bounds: the full mesh).
  const std::shared_ptr<const model::Mesh>& meshFor(float distance, float pixels_per_radian,
                                                    float max_pixels) const;
};

/// Errors of the simplified levels batchMeshes makes (metres): meshoptimizer's edge collapses
/// (Garland and Heckbert's quadrics) stopped at each, a level kept only where it drops a fifth
/// of the triangles of the one before.
constexpr float kLevelErrors[] = {0.002f, 0.004f, 0.008f, 0.016f, 0.032f, 0.064f};

/// Merges the meshes (environment objects: they move only when edited) by texture and by
/// `cell` x `cell` metre square of the floor that their centres fall in, each mesh with its
/// flat patches re-triangulated (simplifiedMesh); with `levels`, each batch also gets coarser
/// versions (MeshBatch::coarser).
std::vector<MeshBatch> batchMeshes(const std::vector<const DrawMesh*>& meshes, float cell = 4.f,
                                   bool levels = false);

/// The mesh simplified by meshoptimizer until its surface strays `error` metres, unused
/// vertices dropped; `achieved` is the error reached.
std::shared_ptr<const model::Mesh> simplifiedLevel(const model::Mesh& mesh, float error,
                                                   float* achieved = nullptr);

/// A value that changes when any of the meshes, their placements, colours or textures do.
std::uint64_t batchSignature(const std::vector<const DrawMesh*>& meshes);

/// World box of a mesh of local bounds [lo, hi] placed by `model`.
Eigen::AlignedBox3f worldBounds(const Eigen::Matrix4f& model, const Eigen::Vector3f& lo,
                                const Eigen::Vector3f& hi);

/// True when the box lies wholly outside one plane of the view volume of `view_projection`
/// (Gribb and Hartmann's planes from the matrix rows).
bool outsideView(const Eigen::Matrix4f& view_projection, const Eigen::AlignedBox3f& box);

}  // namespace glissade::render
