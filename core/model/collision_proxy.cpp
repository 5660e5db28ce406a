#include "core/model/collision_proxy.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <tuple>

#include "core/model/convex_hull.h"
#include "core/model/mesh_parts.h"

namespace glissade::model {

namespace {

using Eigen::Vector3d;
using Polygon = std::vector<Vector3d>;

constexpr int kGrid = 24;  // occupancy cells along a part's longest side

struct Plane {
  Vector3d n;
  double d;
  bool keeps(const Vector3d& x) const { return n.dot(x) <= d + 1e-12; }
};

// Centres of the grid cells a part's surface passes through or that lie inside it (ray parity
// along z), and the volume each stands for: the measure a piece's hull is compared against.
struct Occupancy {
  std::vector<Vector3d> cells;
  double cell_volume = 0;
};

Occupancy occupancy(const MeshPart& part, double closed_volume) {
  Eigen::AlignedBox3d box;
  for (const auto& v : part.vertices) box.extend(v);
  const double h = std::max(box.sizes().maxCoeff() / kGrid, 1e-6);
  const Eigen::Vector3i n = ((box.sizes() / h).array().ceil().cast<int>() + 1).matrix();
  std::vector<char> filled(static_cast<size_t>(n.prod()), 0);
  auto cell = [&](int i, int j, int k) -> char& {
    return filled[(static_cast<size_t>(k) * n.y() + j) * n.x() + i];
  };
  auto mark = [&](const Vector3d& p) {
    const Eigen::Vector3i c = ((p - box.min()) / h).array().floor().cast<int>().matrix();
    cell(std::clamp(c.x(), 0, n.x() - 1), std::clamp(c.y(), 0, n.y() - 1),
         std::clamp(c.z(), 0, n.z() - 1)) = 1;
  };
  const auto& v = part.vertices;
  for (const auto& t : part.triangles) {
    const Vector3d a = v[t[0]], ab = v[t[1]] - a, ac = v[t[2]] - a;
    const int steps =
        static_cast<int>(std::ceil(std::max({ab.norm(), ac.norm(), (ab - ac).norm()}) / (0.5 * h)));
    for (int i = 0; i <= steps; ++i)
      for (int j = 0; i + j <= steps; ++j) mark(a + ab * i / steps + ac * j / steps);
  }
  for (int i = 0; i < n.x(); ++i)
    for (int j = 0; j < n.y(); ++j) {
      const double x = box.min().x() + (i + 0.5) * h, y = box.min().y() + (j + 0.5) * h;
      std::vector<double> zs;
      for (const auto& t : part.triangles) {
        const Vector3d &a = v[t[0]], &b = v[t[1]], &c = v[t[2]];
        const double det = (b.x() - a.x()) * (c.y() - a.y()) - (c.x() - a.x()) * (b.y() - a.y());
        if (std::abs(det) < 1e-18) continue;
        const double s = ((x - a.x()) * (c.y() - a.y()) - (c.x() - a.x()) * (y - a.y())) / det;
        const double r = ((b.x() - a.x()) * (y - a.y()) - (x - a.x()) * (b.y() - a.y())) / det;
        if (s < 0 || r < 0 || s + r > 1) continue;
        zs.push_back(a.z() + s * (b.z() - a.z()) + r * (c.z() - a.z()));
      }
      std::sort(zs.begin(), zs.end());
      for (size_t e = 0; e + 1 < zs.size(); e += 2)
        for (int k = 0; k < n.z(); ++k) {
          const double z = box.min().z() + (k + 0.5) * h;
          if (z >= zs[e] && z <= zs[e + 1]) cell(i, j, k) = 1;
        }
    }
  Occupancy out;
  for (int k = 0; k < n.z(); ++k)
    for (int j = 0; j < n.y(); ++j)
      for (int i = 0; i < n.x(); ++i)
        if (cell(i, j, k)) out.cells.push_back(box.min() + h * Vector3d(i + 0.5, j + 0.5, k + 0.5));
  out.cell_volume = h * h * h;
  // The cells the surface touches overcount a closed part's volume: scale them to it.
  if (closed_volume > 0 && !out.cells.empty())
    out.cell_volume = closed_volume / static_cast<double>(out.cells.size());
  return out;
}

// A part of the mesh's surface inside a convex cell, with its hull.
struct Piece {
  std::vector<Polygon> polygons;
  std::vector<Plane> cell;
  ConvexHull hull;
  double occupied = 0;  ///< volume of the occupancy cells inside the cell
  bool final = false;   ///< no cut makes it tighter
  double excess() const { return hull.volume - kHullRatio * occupied; }
};

Piece makePiece(std::vector<Polygon> polygons, std::vector<Plane> cell, const Occupancy& occ) {
  Piece p{std::move(polygons), std::move(cell), {}, 0, false};
  std::vector<Vector3d> points;
  for (const auto& poly : p.polygons) points.insert(points.end(), poly.begin(), poly.end());
  p.hull = convexHull(points);
  size_t inside = 0;
  for (const auto& c : occ.cells)
    inside += std::all_of(p.cell.begin(), p.cell.end(), [&](const Plane& q) { return q.keeps(c); });
  p.occupied = static_cast<double>(inside) * occ.cell_volume;
  return p;
}

// Sutherland-Hodgman: the polygon's parts on either side of the plane (shared points on both).
void clip(const Polygon& poly, const Plane& q, Polygon& below, Polygon& above) {
  for (size_t i = 0; i < poly.size(); ++i) {
    const Vector3d &a = poly[i], &b = poly[(i + 1) % poly.size()];
    const double da = q.n.dot(a) - q.d, db = q.n.dot(b) - q.d;
    if (da <= 0) below.push_back(a);
    if (da >= 0) above.push_back(a);
    if ((da < 0 && db > 0) || (da > 0 && db < 0)) {
      const Vector3d x = a + (b - a) * (da / (da - db));
      below.push_back(x);
      above.push_back(x);
    }
  }
}

// The piece cut in two by the axis-aligned plane, among nine (three axes, at a quarter, half
// and three quarters of its extent), whose halves' hulls have the least volume. False when no
// cut shrinks the hulls by 5 %.
bool bestCut(const Piece& p, const Occupancy& occ, Piece& lower, Piece& upper) {
  Eigen::AlignedBox3d box;
  for (const auto& poly : p.polygons)
    for (const auto& x : poly) box.extend(x);
  double best = 0.95 * p.hull.volume;
  bool found = false;
  for (int axis = 0; axis < 3; ++axis)
    for (double f : {0.5, 0.25, 0.75}) {
      const Plane q{Vector3d::Unit(axis), box.min()[axis] + f * box.sizes()[axis]};
      std::vector<Polygon> below, above;
      for (const auto& poly : p.polygons) {
        Polygon b, a;
        clip(poly, q, b, a);
        if (b.size() >= 3) below.push_back(std::move(b));
        if (a.size() >= 3) above.push_back(std::move(a));
      }
      if (below.empty() || above.empty()) continue;
      std::vector<Plane> cell_below = p.cell, cell_above = p.cell;
      cell_below.push_back(q);
      cell_above.push_back({-q.n, -q.d});
      Piece lo = makePiece(std::move(below), std::move(cell_below), occ);
      Piece hi = makePiece(std::move(above), std::move(cell_above), occ);
      if (lo.hull.volume + hi.hull.volume < best) {
        best = lo.hull.volume + hi.hull.volume;
        lower = std::move(lo);
        upper = std::move(hi);
        found = true;
      }
    }
  return found;
}

// Hierarchical cuts (in the spirit of V-HACD, Mamou 2016, with clipping so that the pieces
// cover the whole surface): the piece whose hull exceeds its occupied volume the most is cut
// first, until every hull is within kHullRatio of what it holds or kMaxPieces are made.
std::vector<ConvexHull> decompose(const MeshPart& part, const Occupancy& occ) {
  std::vector<Polygon> polygons;
  for (const auto& t : part.triangles)
    polygons.push_back({part.vertices[t[0]], part.vertices[t[1]], part.vertices[t[2]]});
  std::vector<Piece> pieces;
  pieces.push_back(makePiece(std::move(polygons), {}, occ));
  while (static_cast<int>(pieces.size()) < kMaxPieces) {
    auto worst = std::max_element(pieces.begin(), pieces.end(), [](const Piece& a, const Piece& b) {
      return (a.final ? -1e300 : a.excess()) < (b.final ? -1e300 : b.excess());
    });
    if (worst->final || worst->excess() <= 0) break;
    Piece lower, upper;
    if (!bestCut(*worst, occ, lower, upper)) {
      worst->final = true;
      continue;
    }
    *worst = std::move(lower);
    pieces.push_back(std::move(upper));
  }
  std::vector<ConvexHull> out;
  for (auto& p : pieces) out.push_back(std::move(p.hull));
  return out;
}

std::shared_ptr<const Mesh> hullMesh(const ConvexHull& hull, const std::string& path) {
  auto m = std::make_shared<Mesh>();
  for (const auto& v : hull.vertices) m->positions.push_back(v.cast<float>());
  m->normals.assign(hull.vertices.size(), Eigen::Vector3f::Zero());
  for (const auto& t : hull.triangles) {
    const Vector3d n = (hull.vertices[t[1]] - hull.vertices[t[0]])
                           .cross(hull.vertices[t[2]] - hull.vertices[t[0]]);
    for (int k = 0; k < 3; ++k) m->normals[t[k]] += n.cast<float>();
    m->triangles.push_back(t);
  }
  for (auto& n : m->normals) n.normalize();
  m->path = path;
  return m;
}

// All pieces in one mesh (for drawing, FCL and bounding spheres), each keeping its vertices.
std::shared_ptr<const Mesh> unionMesh(const std::vector<std::shared_ptr<const Mesh>>& pieces,
                                      const std::string& path) {
  auto m = std::make_shared<Mesh>();
  for (const auto& p : pieces) {
    const int base = static_cast<int>(m->positions.size());
    m->positions.insert(m->positions.end(), p->positions.begin(), p->positions.end());
    m->normals.insert(m->normals.end(), p->normals.begin(), p->normals.end());
    for (const auto& t : p->triangles) m->triangles.push_back(t + Eigen::Vector3i::Constant(base));
  }
  m->path = path;
  return m;
}

struct Proxies {
  std::vector<std::shared_ptr<const Mesh>> meshes;  ///< empty: keep the mesh as it is
  std::shared_ptr<const Mesh> all;                  ///< the pieces in one mesh
  CollisionProxySummary summary;
};

Proxies buildProxies(const Mesh& mesh, const Vector3d& scale, CollisionGeometry mode) {
  Proxies out;
  out.summary.triangles = mesh.triangles.size();
  const std::vector<MeshPart> parts = meshParts(mesh, scale);
  std::vector<bool> convex;
  std::vector<ConvexHull> hulls;
  std::vector<Vector3d> all;
  for (const auto& part : parts) {
    convex.push_back(isConvex(part));
    const double closed = closedVolume(part);
    const ConvexHull hull = convexHull(part.vertices);
    std::optional<Occupancy> occ;
    if (closed <= 0) occ = occupancy(part, closed);
    const double volume =
        closed > 0 ? closed : occ->cell_volume * static_cast<double>(occ->cells.size());
    out.summary.mesh_volume += volume;
    all.insert(all.end(), part.vertices.begin(), part.vertices.end());
    if (mode == CollisionGeometry::Decomposition && !convex.back() &&
        hull.volume > kHullRatio * volume) {
      if (!occ) occ = occupancy(part, closed);
      for (auto& h : decompose(part, *occ)) hulls.push_back(std::move(h));
    } else {
      hulls.push_back(hull);
    }
  }
  out.summary.convex = std::all_of(convex.begin(), convex.end(), [](bool c) { return c; });
  if (out.summary.convex) {
    out.summary.pieces = static_cast<int>(parts.size());
    for (const auto& h : hulls) out.summary.pieces_volume += h.volume;
    return out;
  }
  if (mode == CollisionGeometry::Hull) hulls = {convexHull(all)};
  // Where qhull found no hull (a degenerate part), the mesh is checked as written.
  if (std::any_of(hulls.begin(), hulls.end(),
                  [](const ConvexHull& h) { return h.triangles.empty(); })) {
    out.summary.pieces = 0;
    return out;
  }
  for (size_t k = 0; k < hulls.size(); ++k) {
    out.summary.pieces_volume += hulls[k].volume;
    out.meshes.push_back(hullMesh(hulls[k], mesh.path + "#piece" + std::to_string(k)));
  }
  out.summary.pieces = static_cast<int>(out.meshes.size());
  out.all = unionMesh(out.meshes, mesh.path + "#pieces");
  return out;
}

// Built once per (mesh, scale, mode): both legs share their meshes.
Proxies cachedProxies(const std::shared_ptr<const Mesh>& mesh, const Vector3d& scale,
                      CollisionGeometry mode) {
  struct Entry {
    std::weak_ptr<const Mesh> mesh;
    Proxies proxies;
  };
  static std::mutex mutex;
  static std::map<std::tuple<const Mesh*, std::array<double, 3>, int>, Entry> cache;
  const auto key = std::make_tuple(mesh.get(), std::array<double, 3>{scale[0], scale[1], scale[2]},
                                   static_cast<int>(mode));
  {
    std::lock_guard<std::mutex> lock(mutex);
    auto it = cache.find(key);
    if (it != cache.end() && it->second.mesh.lock() == mesh) return it->second.proxies;
  }
  Proxies p = buildProxies(*mesh, scale, mode);
  std::lock_guard<std::mutex> lock(mutex);
  cache[key] = {mesh, p};
  return p;
}

}  // namespace

CollisionGeometry parseCollisionGeometry(const std::string& name) {
  if (name == "exact") return CollisionGeometry::Exact;
  if (name == "hull") return CollisionGeometry::Hull;
  if (name == "decomposition") return CollisionGeometry::Decomposition;
  throw std::invalid_argument("expected exact, hull or decomposition, got '" + name + "'");
}

const char* collisionGeometryName(CollisionGeometry mode) {
  switch (mode) {
    case CollisionGeometry::Exact:
      return "exact";
    case CollisionGeometry::Hull:
      return "hull";
    case CollisionGeometry::Decomposition:
      break;
  }
  return "decomposition";
}

Geometry collisionProxy(const Geometry& g, CollisionGeometry mode, CollisionProxySummary* summary) {
  if (g.shape != Geometry::Shape::Mesh || !g.mesh) return g;
  const Proxies p =
      mode == CollisionGeometry::Exact ? Proxies{} : cachedProxies(g.mesh, g.scale, mode);
  if (summary) {
    *summary = p.summary;
    summary->uri = g.uri;
  }
  if (p.meshes.empty()) return g;
  Geometry proxy = g;
  proxy.mesh = p.all;
  proxy.pieces = p.meshes;
  proxy.scale = Vector3d::Ones();
  return proxy;
}

void applyCollisionGeometry(RobotModel& m, CollisionGeometry mode) {
  m.collision_geometry = mode;
  m.collision_proxies.clear();
  for (size_t l = 0; l < m.links.size(); ++l) {
    Link& link = m.links[l];
    if (link.urdf_collisions.empty()) link.urdf_collisions = link.collisions;
    std::vector<Geometry> proxies;
    for (const auto& g : link.urdf_collisions) {
      CollisionProxySummary s;
      proxies.push_back(collisionProxy(g, mode, &s));
      if (g.shape != Geometry::Shape::Mesh || mode == CollisionGeometry::Exact) continue;
      s.link = static_cast<int>(l);
      m.collision_proxies.push_back(std::move(s));
    }
    link.collisions = std::move(proxies);
  }
}

}  // namespace glissade::model
