#include "core/model/mesh_parts.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <numeric>

namespace glissade::model {

namespace {

using Eigen::Vector3d;

int findRoot(std::vector<int>& parent, int i) {
  while (parent[i] != i) i = parent[i] = parent[parent[i]];
  return i;
}

// Index of the first vertex each one is welded to (itself when it is the first).
std::vector<int> weldVertices(const Mesh& m) {
  const int nv = static_cast<int>(m.positions.size());
  Eigen::AlignedBox3f box;
  for (const auto& x : m.positions) box.extend(x);
  const double tol = std::max(1e-5 * static_cast<double>(box.diagonal().norm()), 1e-12);
  std::vector<int> weld(nv);
  std::map<std::array<long long, 3>, std::vector<int>> grid;
  for (int i = 0; i < nv; ++i) {
    const Vector3d x = m.positions[i].cast<double>();
    const std::array<long long, 3> c{std::llround(x.x() / tol), std::llround(x.y() / tol),
                                     std::llround(x.z() / tol)};
    weld[i] = i;
    for (long long dx = -1; dx <= 1 && weld[i] == i; ++dx)
      for (long long dy = -1; dy <= 1 && weld[i] == i; ++dy)
        for (long long dz = -1; dz <= 1 && weld[i] == i; ++dz) {
          auto it = grid.find({c[0] + dx, c[1] + dy, c[2] + dz});
          if (it == grid.end()) continue;
          for (int j : it->second)
            if ((m.positions[j].cast<double>() - x).norm() <= tol) {
              weld[i] = j;
              break;
            }
        }
    if (weld[i] == i) grid[c].push_back(i);
  }
  return weld;
}

}  // namespace

std::vector<MeshPart> meshParts(const Mesh& m, const Eigen::Vector3d& scale) {
  const int nv = static_cast<int>(m.positions.size());
  const std::vector<int> weld = weldVertices(m);
  std::vector<Eigen::Vector3i> welded;
  for (const auto& t : m.triangles) welded.emplace_back(weld[t[0]], weld[t[1]], weld[t[2]]);
  std::vector<int> parent(nv);
  std::iota(parent.begin(), parent.end(), 0);
  for (const auto& t : welded) {
    parent[findRoot(parent, t[1])] = findRoot(parent, t[0]);
    parent[findRoot(parent, t[2])] = findRoot(parent, t[0]);
  }
  std::vector<MeshPart> out;
  std::vector<int> part_of(nv, -1), local(nv, -1);
  for (int i = 0; i < nv; ++i) {
    if (weld[i] != i) continue;
    const int r = findRoot(parent, i);
    if (part_of[r] < 0) {
      part_of[r] = static_cast<int>(out.size());
      out.emplace_back();
    }
    MeshPart& p = out[part_of[r]];
    local[i] = static_cast<int>(p.vertices.size());
    p.vertices.push_back(m.positions[i].cast<double>().cwiseProduct(scale));
  }
  for (const auto& t : welded)
    out[part_of[findRoot(parent, t[0])]].triangles.emplace_back(local[t[0]], local[t[1]],
                                                                local[t[2]]);
  out.erase(std::remove_if(out.begin(), out.end(),
                           [](const MeshPart& p) { return p.vertices.size() < 3; }),
            out.end());
  return out;
}

bool isConvex(const MeshPart& part) {
  const auto& v = part.vertices;
  Eigen::AlignedBox3d box;
  for (const auto& p : v) box.extend(p);
  const double eps = 5e-3 * std::max(box.diagonal().norm(), 1e-9);
  std::map<std::pair<int, int>, int> uses;  // undirected edge -> triangles using it
  for (const auto& t : part.triangles)
    for (int k = 0; k < 3; ++k) ++uses[std::minmax(t[k], t[(k + 1) % 3])];
  auto allBehind = [&](const Vector3d& u, const Vector3d& origin) {
    for (const auto& p : v)
      if (u.dot(p - origin) > eps) return false;
    return true;
  };
  for (const auto& t : part.triangles) {
    const Vector3d n = (v[t[1]] - v[t[0]]).cross(v[t[2]] - v[t[0]]);
    if (n.norm() < 1e-14) continue;
    // Either side of the face: files do not always wind their faces consistently.
    if (!allBehind(n.normalized(), v[t[0]]) && !allBehind(-n.normalized(), v[t[0]])) return false;
    for (int k = 0; k < 3; ++k) {
      const int a = t[k], b = t[(k + 1) % 3], c = t[(k + 2) % 3];
      if (uses[std::minmax(a, b)] != 1) continue;
      // Outward in the face's plane: away from the triangle's third vertex.
      Vector3d out = (v[b] - v[a]).cross(n);
      if (out.dot(v[c] - v[a]) > 0) out = -out;
      if (out.norm() > 1e-14 && !allBehind(out.normalized(), v[a])) return false;
    }
  }
  return true;
}

double closedVolume(const MeshPart& part) {
  std::map<std::pair<int, int>, int> uses;
  for (const auto& t : part.triangles)
    for (int k = 0; k < 3; ++k) ++uses[std::minmax(t[k], t[(k + 1) % 3])];
  for (const auto& [edge, n] : uses)
    if (n != 2) return -1;
  double six_v = 0;  // sum of signed tetrahedra to the origin
  for (const auto& t : part.triangles)
    six_v += part.vertices[t[0]].dot(part.vertices[t[1]].cross(part.vertices[t[2]]));
  return std::abs(six_v) / 6;
}

}  // namespace glissade::model
