#include "render/mesh_batch.h"

#include "render/planar_simplify.h"

#include <cstring>
#include <map>
#include <tuple>

namespace glissade::render {

namespace {

void mix(std::uint64_t& h, const void* data, size_t bytes) {
  const auto* p = static_cast<const unsigned char*>(data);
  for (size_t i = 0; i < bytes; ++i) h = (h ^ p[i]) * 1099511628211ull;  // FNV-1a
}

void append(model::Mesh& out, const DrawMesh& d) {
  const std::shared_ptr<const model::Mesh> simple = simplifiedMesh(d.mesh);
  const model::Mesh& m = *simple;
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

}  // namespace

std::vector<MeshBatch> batchMeshes(const std::vector<const DrawMesh*>& meshes, float cell) {
  using Key = std::tuple<const Image*, int, int>;
  std::map<Key, std::pair<std::shared_ptr<model::Mesh>, std::shared_ptr<const Image>>> groups;
  for (const DrawMesh* d : meshes) {
    if (!d->mesh || d->mesh->positions.empty()) continue;
    const Eigen::Vector3f c = worldBounds(d->model, d->mesh->lower(), d->mesh->upper()).center();
    const Key key{d->texture.get(), static_cast<int>(std::floor(c.x() / cell)),
                  static_cast<int>(std::floor(c.y() / cell))};
    auto& g = groups[key];
    if (!g.first) g = {std::make_shared<model::Mesh>(), d->texture};
    append(*g.first, *d);
  }
  std::vector<MeshBatch> out;
  for (auto& [key, g] : groups) {
    if (!g.second) g.first->uvs.clear();
    MeshBatch b;
    b.bounds = Eigen::AlignedBox3f(g.first->lower(), g.first->upper());
    b.mesh = std::move(g.first);
    b.texture = g.second;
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
