#pragma once
#include <optional>

#include "render/camera.h"
#include "render/draw_list.h"

namespace glissade::render {

struct Hit {
  size_t mesh = 0;  ///< index in DrawList::meshes
  int pick = kPickNone;
  double distance = 0;  ///< along the ray (m)
  Eigen::Vector3d point, normal;
};

/// The nearest triangle of a pickable mesh (pick != kPickNone) the ray meets (Moller-Trumbore,
/// after a bounding-box test per mesh).
std::optional<Hit> pickMesh(const DrawList& list, const Ray& ray);

/// World bounds of the meshes with this pick tag (empty if none).
Eigen::AlignedBox3d pickBounds(const DrawList& list, int pick);

}  // namespace glissade::render
