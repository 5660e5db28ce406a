#include "core/model/mesh.h"

#include <assimp/config.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <assimp/Importer.hpp>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <map>
#include <mutex>

#include "core/model/errors.h"
#include "core/model/ply_header.h"

namespace glissade::model {

Eigen::Vector3f Mesh::lower() const {
  Eigen::Vector3f l = Eigen::Vector3f::Constant(std::numeric_limits<float>::max());
  for (const auto& p : positions) l = l.cwiseMin(p);
  return l;
}

Eigen::Vector3f Mesh::upper() const {
  Eigen::Vector3f u = Eigen::Vector3f::Constant(std::numeric_limits<float>::lowest());
  for (const auto& p : positions) u = u.cwiseMax(p);
  return u;
}

namespace {

constexpr float kMaxCoordinate = 1e6f;  ///< m

std::shared_ptr<const EmbeddedTexture> embeddedTexture(const aiTexture& t) {
  auto out = std::make_shared<EmbeddedTexture>();
  if (t.mHeight == 0) {  // a compressed file of mWidth bytes
    const auto* bytes = reinterpret_cast<const std::uint8_t*>(t.pcData);
    out->data.assign(bytes, bytes + t.mWidth);
    return out;
  }
  out->width = static_cast<int>(t.mWidth);
  out->height = static_cast<int>(t.mHeight);
  out->data.reserve(static_cast<size_t>(t.mWidth) * t.mHeight * 4);
  for (unsigned i = 0; i < t.mWidth * t.mHeight; ++i)
    out->data.insert(out->data.end(), {t.pcData[i].r, t.pcData[i].g, t.pcData[i].b, t.pcData[i].a});
  return out;
}

void appendNode(const aiScene* scene, const aiNode* node, const aiMatrix4x4& parent,
                const std::filesystem::path& dir, Mesh& out) {
  const aiMatrix4x4 world = parent * node->mTransformation;
  aiMatrix3x3 normal_matrix(world);
  normal_matrix.Inverse().Transpose();
  for (unsigned m = 0; m < node->mNumMeshes; ++m) {
    const aiMesh* mesh = scene->mMeshes[node->mMeshes[m]];
    if (!(mesh->mPrimitiveTypes & aiPrimitiveType_TRIANGLE)) continue;
    Eigen::Vector4f color(0.7f, 0.7f, 0.7f, 1.0f);
    bool has_material_color = false, textured = false;
    if (mesh->mMaterialIndex < scene->mNumMaterials) {
      const aiMaterial* material = scene->mMaterials[mesh->mMaterialIndex];
      aiColor4D c;
      // assimp invents a grey "DefaultMaterial" for files without one: that is no colour.
      const bool is_default = material->GetName() == aiString(AI_DEFAULT_MATERIAL_NAME);
      if (!is_default && material->Get(AI_MATKEY_COLOR_DIFFUSE, c) == AI_SUCCESS) {
        color = Eigen::Vector4f(c.r, c.g, c.b, c.a);
        has_material_color = true;
      }
      aiString file;
      if (material->GetTexture(aiTextureType_DIFFUSE, 0, &file) == AI_SUCCESS &&
          mesh->HasTextureCoords(0)) {
        const aiTexture* embedded = scene->GetEmbeddedTexture(file.C_Str());
        const std::string t = embedded ? out.path + "#" + file.C_Str()
                                       : (dir / file.C_Str()).lexically_normal().string();
        if (out.texture.empty()) {
          out.texture = t;
          if (embedded) out.embedded_texture = embeddedTexture(*embedded);
        }
        textured = t == out.texture;
      }
    }
    const int base = static_cast<int>(out.positions.size());
    for (unsigned v = 0; v < mesh->mNumVertices; ++v) {
      const aiVector3D p = world * mesh->mVertices[v];
      out.positions.emplace_back(p.x, p.y, p.z);
      // Collision bounds and GJK square coordinates: keep them far from float overflow.
      if (!(out.positions.back().cwiseAbs().maxCoeff() <= kMaxCoordinate))
        throw LoadError(out.path + ": vertex " + std::to_string(out.positions.size() - 1) + " (" +
                        std::to_string(p.x) + ", " + std::to_string(p.y) + ", " +
                        std::to_string(p.z) + "): expected finite coordinates within 1e6 m");
      Eigen::Vector3f n(0, 0, 1);
      if (mesh->HasNormals()) {
        aiVector3D nn = normal_matrix * mesh->mNormals[v];
        nn.Normalize();
        // Degenerate faces get no normal from assimp: any unit vector will do for them.
        if (std::isfinite(nn.x) && std::isfinite(nn.y) && std::isfinite(nn.z))
          n = Eigen::Vector3f(nn.x, nn.y, nn.z);
      }
      out.normals.push_back(n);
      if (textured)
        out.uvs.emplace_back(mesh->mTextureCoords[0][v].x, mesh->mTextureCoords[0][v].y);
      else
        out.uvs.emplace_back(-1, -1);
      if (mesh->HasVertexColors(0)) {
        const aiColor4D& c = mesh->mColors[0][v];
        out.colors.emplace_back(c.r, c.g, c.b, c.a);
      } else {
        out.colors.push_back(has_material_color ? color : Eigen::Vector4f(-1, -1, -1, -1));
      }
    }
    for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
      const aiFace& face = mesh->mFaces[f];
      if (face.mNumIndices != 3) continue;
      for (unsigned k = 0; k < 3; ++k)
        if (face.mIndices[k] >= mesh->mNumVertices)
          throw LoadError(out.path + ": face " + std::to_string(f) + " names vertex " +
                          std::to_string(face.mIndices[k]) + ", expected one of " +
                          std::to_string(mesh->mNumVertices));
      out.triangles.emplace_back(base + face.mIndices[0], base + face.mIndices[1],
                                 base + face.mIndices[2]);
    }
  }
  for (unsigned c = 0; c < node->mNumChildren; ++c)
    appendNode(scene, node->mChildren[c], world, dir, out);
}

}  // namespace

std::shared_ptr<const Mesh> loadMesh(const std::string& path) {
  // The error_code overloads: a path the OS refuses (a name too long) is not found, not thrown.
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) throw LoadError(path + ": mesh file not found");
  std::string ext = std::filesystem::path(path).extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (ext == ".ply")
    if (const std::string e = plyHeaderError(path); !e.empty())
      throw LoadError(path + ":" + e + " (not a valid PLY header)");
  Assimp::Importer importer;
  // URDF meshes are authored in the link frame: keep COLLADA's Z_UP instead of turning it to Y_UP.
  importer.SetPropertyBool(AI_CONFIG_IMPORT_COLLADA_IGNORE_UP_DIRECTION, true);
  importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE,
                              aiPrimitiveType_POINT | aiPrimitiveType_LINE);
  const aiScene* scene =
      importer.ReadFile(path, aiProcess_Triangulate | aiProcess_JoinIdenticalVertices |
                                  aiProcess_GenSmoothNormals | aiProcess_SortByPType);
  if (!scene || !scene->mRootNode)
    throw LoadError(path + ": cannot read mesh: " + importer.GetErrorString());
  auto mesh = std::make_shared<Mesh>();
  mesh->path = path;
  appendNode(scene, scene->mRootNode, aiMatrix4x4(), std::filesystem::path(path).parent_path(),
             *mesh);
  if (mesh->texture.empty()) mesh->uvs.clear();
  if (mesh->triangles.empty()) throw LoadError(path + ": mesh has no triangles");
  // Vertices without any colour in the file are marked (-1): the caller's colour applies.
  bool any_color = false;
  for (const auto& c : mesh->colors) any_color = any_color || c[0] >= 0;
  if (!any_color) mesh->colors.clear();
  return mesh;
}

std::shared_ptr<const Mesh> loadMeshCached(const std::string& path) {
  static std::mutex mutex;
  static std::map<std::string, std::weak_ptr<const Mesh>> cache;
  std::error_code ec;
  std::string key = std::filesystem::weakly_canonical(path, ec).string();
  if (ec) key = path;
  {
    std::lock_guard<std::mutex> lock(mutex);
    if (auto hit = cache[key].lock()) return hit;
  }
  auto mesh = loadMesh(path);
  std::lock_guard<std::mutex> lock(mutex);
  cache[key] = mesh;
  return mesh;
}

}  // namespace glissade::model
