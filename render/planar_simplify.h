#pragma once
#include <memory>

#include "core/model/mesh.h"

namespace glissade::render {

/// Re-triangulates each flat patch of a mesh with as few triangles as its outline needs: the
/// triangles of one plane and one colour, joined by shared vertices, whose texture coordinates
/// are one affine map of the plane and whose outline is one simple loop, become the ear-clipped
/// outline without its collinear points. Modelled walls and furniture are often tessellated far
/// beyond their shape, and a software rasteriser pays per vertex. Vertices shared with other
/// patches stay where they are (no T-junctions by index). Returns the triangles removed.
size_t simplifyPlanarPatches(model::Mesh& mesh);

/// The mesh simplified (simplifyPlanarPatches, unused vertices dropped), once per mesh loaded;
/// the mesh itself where nothing simplifies. Thread safe.
std::shared_ptr<const model::Mesh> simplifiedMesh(const std::shared_ptr<const model::Mesh>& mesh);

}  // namespace glissade::render
