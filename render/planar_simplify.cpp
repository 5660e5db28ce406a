#include "render/planar_simplify.h"

#include <Eigen/Dense>
#include <cmath>
#include <functional>
#include <map>
#include <mutex>
#include <numeric>

namespace glissade::render {

namespace {

using Edge = std::pair<int, int>;
Edge edge(int a, int b) {
  return a < b ? Edge{a, b} : Edge{b, a};
}

struct Plane {
  Eigen::Vector3f n;
  float d;
};

Plane planeOf(const model::Mesh& m, const Eigen::Vector3i& t) {
  const Eigen::Vector3f a = m.positions[t[0]], b = m.positions[t[1]], c = m.positions[t[2]];
  const Eigen::Vector3f n = (b - a).cross(c - a);
  const float len = n.norm();
  if (!(len > 1e-12f)) return {Eigen::Vector3f::Zero(), 0};
  return {n / len, (n / len).dot(a)};
}

bool samePlane(const Plane& p, const Plane& q) {
  return p.n.squaredNorm() > 0 && (p.n - q.n).norm() < 1e-5f && std::abs(p.d - q.d) < 1e-5f;
}

// Ear clipping of a simple polygon (2D, counter-clockwise): indices into `loop`.
bool earClip(const std::vector<Eigen::Vector2f>& p, std::vector<Eigen::Vector3i>& out) {
  std::vector<int> v(p.size());
  std::iota(v.begin(), v.end(), 0);
  auto cross = [&](int a, int b, int c) {
    const Eigen::Vector2f u = p[b] - p[a], w = p[c] - p[a];
    return u.x() * w.y() - u.y() * w.x();
  };
  // On the ear's edge counts as inside: a reflex corner touching the diagonal blocks the ear.
  auto inside = [&](int a, int b, int c, int q) {
    return cross(a, b, q) >= 0 && cross(b, c, q) >= 0 && cross(c, a, q) >= 0;
  };
  size_t guard = 0;
  while (v.size() > 3 && guard++ < 4 * p.size() * p.size()) {
    bool clipped = false;
    for (size_t i = 0; i < v.size(); ++i) {
      const int a = v[(i + v.size() - 1) % v.size()], b = v[i], c = v[(i + 1) % v.size()];
      if (cross(a, b, c) <= 0) continue;  // reflex or flat
      bool ear = true;
      for (int q : v)
        if (q != a && q != b && q != c && inside(a, b, c, q)) ear = false;
      if (!ear) continue;
      out.emplace_back(a, b, c);
      v.erase(v.begin() + static_cast<long>(i));
      clipped = true;
      break;
    }
    if (!clipped) return false;
  }
  if (v.size() == 3) out.emplace_back(v[0], v[1], v[2]);
  return true;
}

}  // namespace

size_t simplifyPlanarPatches(model::Mesh& m) {
  const size_t nt = m.triangles.size();
  if (nt < 3) return 0;
  const bool colors = m.colors.size() == m.positions.size();
  const bool uvs = m.uvs.size() == m.positions.size();
  std::vector<Plane> planes(nt);
  for (size_t t = 0; t < nt; ++t) planes[t] = planeOf(m, m.triangles[t]);
  // Triangles joined through shared edges, within one plane: a patch (union-find).
  std::vector<int> parent(nt);
  std::iota(parent.begin(), parent.end(), 0);
  std::function<int(int)> root = [&](int i) {
    return parent[i] == i ? i : parent[i] = root(parent[i]);
  };
  std::map<Edge, int> first;
  for (size_t t = 0; t < nt; ++t)
    for (int k = 0; k < 3; ++k) {
      const Edge e = edge(m.triangles[t][k], m.triangles[t][(k + 1) % 3]);
      auto [it, fresh] = first.emplace(e, static_cast<int>(t));
      if (!fresh && samePlane(planes[t], planes[it->second]))
        parent[root(static_cast<int>(t))] = root(it->second);
    }
  std::map<int, std::vector<int>> patches;
  for (size_t t = 0; t < nt; ++t) patches[root(static_cast<int>(t))].push_back(static_cast<int>(t));
  std::vector<int> uses(m.positions.size(), 0);
  for (const auto& t : m.triangles)
    for (int k = 0; k < 3; ++k) ++uses[t[k]];

  std::vector<bool> drop(nt, false);
  std::vector<Eigen::Vector3i> added;
  for (const auto& [id, tris] : patches) {
    if (tris.size() < 3 || planes[tris[0]].n.squaredNorm() == 0) continue;
    // Boundary edges, kept oriented as the triangles run; and the patch's own vertex uses.
    std::map<Edge, int> count;
    std::map<int, int> own;
    for (int t : tris)
      for (int k = 0; k < 3; ++k) {
        ++count[edge(m.triangles[t][k], m.triangles[t][(k + 1) % 3])];
        ++own[m.triangles[t][k]];
      }
    std::map<int, int> next;
    bool simple = true;
    for (int t : tris)
      for (int k = 0; k < 3; ++k) {
        const int a = m.triangles[t][k], b = m.triangles[t][(k + 1) % 3];
        if (count[edge(a, b)] == 1) simple = next.emplace(a, b).second && simple;
      }
    if (!simple || next.size() < 3) continue;
    std::vector<int> loop{next.begin()->first};
    while (loop.size() <= next.size()) {
      auto it = next.find(loop.back());
      if (it == next.end()) break;
      if (it->second == loop.front()) break;
      loop.push_back(it->second);
    }
    if (loop.size() != next.size()) continue;  // holes or several loops
    // Interior vertices go: they must belong to this patch alone, and everything must agree
    // with one colour and one affine texture map.
    bool ok = true;
    for (const auto& [v, n] : own) {
      if (!next.count(v) && n != uses[v]) ok = false;
      if (colors && m.colors[v] != m.colors[loop[0]]) ok = false;
      if (m.normals.size() == m.positions.size() &&
          (m.normals[v] - m.normals[loop[0]]).norm() > 1e-3f)
        ok = false;  // shaded as a curve: its normals would interpolate otherwise
    }
    if (!ok) continue;
    const Eigen::Vector3f n = planes[tris[0]].n;
    const Eigen::Vector3f u = n.unitOrthogonal(), w = n.cross(u);
    auto flat = [&](int v) {
      return Eigen::Vector2f(u.dot(m.positions[v]), w.dot(m.positions[v]));
    };
    if (uvs) {
      Eigen::MatrixXf A(own.size(), 3);
      Eigen::MatrixXf B(own.size(), 2);
      int r = 0;
      for (const auto& [v, c] : own) {
        A.row(r) << flat(v).transpose(), 1;
        B.row(r++) = m.uvs[v].transpose();
      }
      const Eigen::MatrixXf X = A.colPivHouseholderQr().solve(B);
      if (((A * X - B).cwiseAbs().maxCoeff()) > 1e-4f) continue;
    }
    // Outline points between collinear neighbours go when no other patch uses them.
    std::vector<int> kept;
    for (size_t i = 0; i < loop.size(); ++i) {
      const int a = loop[(i + loop.size() - 1) % loop.size()], b = loop[i],
                c = loop[(i + 1) % loop.size()];
      const Eigen::Vector2f p = flat(a), q = flat(b), s = flat(c);
      const float area = (q - p).x() * (s - p).y() - (q - p).y() * (s - p).x();
      const bool collinear = std::abs(area) < 1e-7f * (s - p).squaredNorm() + 1e-12f;
      if (!(collinear && own[b] == uses[b])) kept.push_back(b);
    }
    if (kept.size() < 3) continue;
    std::vector<Eigen::Vector2f> poly;
    for (int v : kept) poly.push_back(flat(v));
    std::vector<Eigen::Vector3i> ears;
    if (!earClip(poly, ears) || ears.size() >= tris.size()) continue;
    for (int t : tris) drop[t] = true;
    for (const auto& e : ears) added.emplace_back(kept[e[0]], kept[e[1]], kept[e[2]]);
  }
  std::vector<Eigen::Vector3i> out;
  for (size_t t = 0; t < nt; ++t)
    if (!drop[t]) out.push_back(m.triangles[t]);
  out.insert(out.end(), added.begin(), added.end());
  const size_t removed = nt - out.size();
  m.triangles = std::move(out);
  if (removed == 0) return 0;
  // Vertices no triangle uses any more are dropped, the rest renumbered.
  std::vector<int> index(m.positions.size(), -1);
  int kept = 0;
  for (auto& t : m.triangles)
    for (int k = 0; k < 3; ++k) {
      if (index[t[k]] < 0) index[t[k]] = kept++;
      t[k] = index[t[k]];
    }
  auto compact = [&](auto& values) {
    if (values.size() != index.size()) return;
    std::remove_reference_t<decltype(values)> out_values(kept);
    for (size_t v = 0; v < index.size(); ++v)
      if (index[v] >= 0) out_values[index[v]] = values[v];
    values = std::move(out_values);
  };
  compact(m.positions);
  compact(m.normals);
  compact(m.colors);
  compact(m.uvs);
  return removed;
}

std::shared_ptr<const model::Mesh> simplifiedMesh(const std::shared_ptr<const model::Mesh>& mesh) {
  static std::mutex mutex;
  // Keyed by the source; its weak pointer tells a live entry from an address used again.
  static std::map<const model::Mesh*,
                  std::pair<std::weak_ptr<const model::Mesh>, std::shared_ptr<const model::Mesh>>>
      cache;
  {
    std::lock_guard<std::mutex> lock(mutex);
    auto it = cache.find(mesh.get());
    if (it != cache.end() && it->second.first.lock() == mesh)
      return it->second.second ? it->second.second : mesh;
  }
  auto simple = std::make_shared<model::Mesh>(*mesh);
  if (simplifyPlanarPatches(*simple) == 0) simple.reset();
  std::shared_ptr<const model::Mesh> out = simple ? simple : mesh;
  std::lock_guard<std::mutex> lock(mutex);
  for (auto it = cache.begin(); it != cache.end();)  // forget meshes no longer loaded
    it = it->second.first.expired() ? cache.erase(it) : std::next(it);
  cache[mesh.get()] = {mesh, simple ? out : nullptr};
  return out;
}

}  // namespace glissade::render
