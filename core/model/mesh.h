#pragma once
#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace glissade::model {

/// A texture stored inside the mesh file (glTF, FBX...): the image file's bytes (JPEG, PNG...),
/// or raw RGBA texels, rows from the top, when width and height are set.
struct EmbeddedTexture {
  int width = 0, height = 0;
  std::vector<std::uint8_t> data;
};

/// A triangle mesh in its file's frame, in metres (assimp honours the file's unit).
struct Mesh {
  std::vector<Eigen::Vector3f> positions;  ///< vertex positions (nvertices)
  std::vector<Eigen::Vector3f> normals;    ///< per-vertex normals (nvertices)
  std::vector<Eigen::Vector4f>
      colors;  ///< per-vertex RGBA from the file's materials (nvertices or empty)
  std::vector<Eigen::Vector3i> triangles;  ///< vertex indices (ntriangles)
  /// Diffuse texture: the image file (resolved; empty if none; "MESH#*N" for an embedded one)
  /// and per-vertex coordinates (empty if no texture; (-1, -1) on vertices of parts without it).
  /// One texture per file: the first a material names.
  std::string texture;
  std::shared_ptr<const EmbeddedTexture> embedded_texture;  ///< when the file holds the image
  std::vector<Eigen::Vector2f> uvs;
  std::string path;               ///< resolved file it came from
  Eigen::Vector3f lower() const;  ///< bounding box corner
  Eigen::Vector3f upper() const;
};

/// Loads a mesh (STL, OBJ, DAE, ...) through assimp, flattening its node hierarchy.
/// COLLADA files keep their native up axis, as ROS tools draw them. Throws LoadError.
std::shared_ptr<const Mesh> loadMesh(const std::string& path);

/// Same as loadMesh, but returns one shared instance per path (thread safe).
std::shared_ptr<const Mesh> loadMeshCached(const std::string& path);

}  // namespace glissade::model
