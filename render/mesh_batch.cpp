#include "render/mesh_batch.h"

#include "render/planar_simplify.h"

#include <meshoptimizer.h>

#include <array>
#include <cmath>
#include <cstring>
#include <iterator>
#include <map>
#include <mutex>
#include <tuple>

namespace glissade::render {

namespace {

void mix(std::uint64_t& h, const void* data, size_t bytes) {
  const auto* p = static_cast<const unsigned char*>(data);
  for (size_t i = 0; i < bytes; ++i) h = (h ^ p[i]) * 1099511628211ull;  // FNV-1a
}

void append(model::Mesh& out, const DrawMesh& d, const model::Mesh& m) {
  const Eigen::Matrix3f r = d.model.topLeftCorner<3, 3>();
  const Eigen::Matrix3f normal = r.inverse().transpose();
  const int base = static_cast<int>(out.positions.size());
  const bool colors = m.colors.size() == m.positions.size();
  const bool uvs = d.texture && m.uvs.size() == m.positions.size();
  for (size_t i = 0; i < m.positions.size(); ++i) {
    out.positions.push_back(r * m.positions[i] + d.model.topRightCorner<3, 1>());
    out.normals.push_back(i < m.normals.size()
                              ? Eigen::Vector3f((normal * m.normals[i]).normalized())
                              : Eigen::Vector3f::UnitZ());
    // What the shader does per mesh: a file's vertex colour, else the object's.
    out.colors.push_back(colors && m.colors[i][0] >= 0 ? m.colors[i] : d.color);
    out.uvs.push_back(uvs ? m.uvs[i] : Eigen::Vector2f(-1, -1));
  }
  for (const Eigen::Vector3i& t : m.triangles) out.triangles.push_back(t.array() + base);
}

constexpr size_t kLevels = std::size(kLevelErrors);

// A mesh's levels in its own frame (after simplifiedMesh), one per kLevelErrors, each with the
// error it reached; a level that simplifies no further is the one before. Made once per mesh.
struct MeshLevels {
  std::array<std::shared_ptr<const model::Mesh>, kLevels> mesh;
  std::array<float, kLevels> error{};
};

MeshLevels meshLevels(const std::shared_ptr<const model::Mesh>& source) {
  static std::mutex mutex;
  static std::map<const model::Mesh*, std::pair<std::weak_ptr<const model::Mesh>, MeshLevels>>
      cache;
  {
    std::lock_guard<std::mutex> lock(mutex);
    auto it = cache.find(source.get());
    if (it != cache.end() && it->second.first.lock() == source) return it->second.second;
  }
  MeshLevels out;
  std::shared_ptr<const model::Mesh> finer = simplifiedMesh(source);
  float finer_error = 0;
  for (size_t k = 0; k < kLevels; ++k) {
    float achieved = 0;
    auto level =
        finer->triangles.empty() ? finer : simplifiedLevel(*finer, kLevelErrors[k], &achieved);
    if (level->triangles.size() < finer->triangles.size()) {
      finer = level;
      finer_error = std::max(finer_error, achieved);
    }
    out.mesh[k] = finer;
    out.error[k] = finer_error;
  }
  std::lock_guard<std::mutex> lock(mutex);
  for (auto it = cache.begin(); it != cache.end();)  // forget meshes no longer loaded
    it = it->second.first.expired() ? cache.erase(it) : std::next(it);
  cache[source.get()] = {source, out};
  return out;
}

// Largest length a placement stretches a unit vector to: how a mesh's error grows in the world.
float stretch(const Eigen::Matrix4f& model) {
  return model.topLeftCorner<3, 3>().colwise().norm().maxCoeff();
}

}  // namespace

std::shared_ptr<const model::Mesh> simplifiedLevel(const model::Mesh& m, float error,
                                                   float* achieved) {
  std::vector<unsigned> indices;
  for (const auto& t : m.triangles)
    for (int c = 0; c < 3; ++c) indices.push_back(static_cast<unsigned>(t[c]));
  const float* positions = m.positions.front().data();
  const size_t stride = sizeof(Eigen::Vector3f);
  const float scale = meshopt_simplifyScale(positions, m.positions.size(), stride);
  std::vector<unsigned> kept(indices.size());
  float relative = 0;
  kept.resize(meshopt_simplify(kept.data(), indices.data(), indices.size(), positions,
                               m.positions.size(), stride, 0, error / scale, 0, &relative));
  if (achieved) *achieved = relative * scale;
  auto out = std::make_shared<model::Mesh>();
  std::vector<int> remap(m.positions.size(), -1);
  for (size_t k = 0; k < kept.size(); k += 3) {
    Eigen::Vector3i t;
    for (int c = 0; c < 3; ++c) {
      int& r = remap[kept[k + c]];
      if (r < 0) {
        r = static_cast<int>(out->positions.size());
        const unsigned v = kept[k + c];
        out->positions.push_back(m.positions[v]);
        if (v < m.normals.size()) out->normals.push_back(m.normals[v]);
        if (v < m.colors.size()) out->colors.push_back(m.colors[v]);
        if (v < m.uvs.size()) out->uvs.push_back(m.uvs[v]);
      }
      t[c] = r;
    }
    out->triangles.push_back(t);
  }
  out->path = m.path;
  return out;
}

const std::shared_ptr<const model::Mesh>& MeshBatch::meshFor(float distance,
                                                             float pixels_per_radian,
                                                             float max_pixels) const {
  for (auto it = coarser.rbegin(); max_pixels > 0 && distance > 0 && it != coarser.rend(); ++it)
    if (it->error * pixels_per_radian / distance <= max_pixels) return it->mesh;
  return mesh;
}

std::vector<MeshBatch> batchMeshes(const std::vector<const DrawMesh*>& meshes, float cell,
                                   bool levels) {
  using Key = std::tuple<const Image*, int, int>;
  std::map<Key, std::vector<const DrawMesh*>> groups;
  for (const DrawMesh* d : meshes) {
    if (!d->mesh || d->mesh->positions.empty()) continue;
    const Eigen::Vector3f c = worldBounds(d->model, d->mesh->lower(), d->mesh->upper()).center();
    groups[{d->texture.get(), static_cast<int>(std::floor(c.x() / cell)),
            static_cast<int>(std::floor(c.y() / cell))}]
        .push_back(d);
  }
  std::vector<MeshBatch> out;
  for (const auto& [key, members] : groups) {
    const std::shared_ptr<const Image>& texture = members.front()->texture;
    // The members merged, member i drawn as meshOf(i).
    auto merge = [&](auto&& meshOf) {
      auto m = std::make_shared<model::Mesh>();
      for (size_t i = 0; i < members.size(); ++i) append(*m, *members[i], meshOf(i));
      if (!texture) m->uvs.clear();
      return m;
    };
    MeshBatch b;
    b.mesh =
        merge([&](size_t i) -> const model::Mesh& { return *simplifiedMesh(members[i]->mesh); });
    b.bounds = Eigen::AlignedBox3f(b.mesh->lower(), b.mesh->upper());
    b.texture = texture;
    std::vector<MeshLevels> of;
    for (const DrawMesh* d : members) of.push_back(levels ? meshLevels(d->mesh) : MeshLevels{});
    size_t triangles = b.mesh->triangles.size();
    for (size_t k = 0; levels && k < kLevels; ++k) {
      float error = 0;  // a level's error in the world: the largest of its members'
      for (size_t i = 0; i < members.size(); ++i)
        error = std::max(error, of[i].error[k] * stretch(members[i]->model));
      auto level = merge([&](size_t i) -> const model::Mesh& { return *of[i].mesh[k]; });
      if (level->triangles.size() > 0.8 * static_cast<double>(triangles)) continue;
      triangles = level->triangles.size();
      b.coarser.push_back({std::move(level), std::max(error, 1e-6f)});
    }
    out.push_back(std::move(b));
  }
  return out;
}

std::uint64_t batchSignature(const std::vector<const DrawMesh*>& meshes) {
  std::uint64_t h = 1469598103934665603ull;
  for (const DrawMesh* d : meshes) {
    const void* ptrs[2] = {d->mesh.get(), d->texture.get()};
    mix(h, ptrs, sizeof ptrs);
    mix(h, d->model.data(), sizeof(float) * 16);
    mix(h, d->color.data(), sizeof(float) * 4);
  }
  return h;
}

Eigen::AlignedBox3f worldBounds(const Eigen::Matrix4f& model, const Eigen::Vector3f& lo,
                                const Eigen::Vector3f& hi) {
  // Arvo's method: the box of a transformed box from the matrix's absolute values.
  const Eigen::Matrix3f a = model.topLeftCorner<3, 3>().cwiseAbs();
  const Eigen::Vector3f c =
      model.topLeftCorner<3, 3>() * (0.5f * (lo + hi)) + model.topRightCorner<3, 1>();
  const Eigen::Vector3f e = a * (0.5f * (hi - lo));
  return {c - e, c + e};
}

bool outsideView(const Eigen::Matrix4f& m, const Eigen::AlignedBox3f& box) {
  for (int k = 0; k < 6; ++k) {
    const Eigen::Vector4f p = m.row(3) + (k % 2 ? -1.f : 1.f) * m.row(k / 2);
    // The box corner farthest along the plane normal: outside if even it is behind.
    const Eigen::Vector3f n = p.head<3>();
    const Eigen::Vector3f far = (n.array() >= 0).select(box.max(), box.min());
    if (n.dot(far) + p.w() < 0) return true;
  }
  return false;
}

}  // namespace glissade::render
