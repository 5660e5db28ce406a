#include "core/collision/convex.h"

#include <algorithm>
#include <array>
#include <map>
#include <numeric>

namespace glissade::collision {

void ConvexPiece::transform(const Eigen::Isometry3d& m) {
  for (auto& v : vertices) v = m * v;
  points = m * points;
  center = m * center;
}

namespace {

using Eigen::Vector3d;

int findRoot(std::vector<int>& parent, int i) {
  while (parent[i] != i) i = parent[i] = parent[parent[i]];
  return i;
}

void finishPiece(ConvexPiece& p) {
  Eigen::AlignedBox3d box;
  for (const auto& v : p.vertices) box.extend(v);
  p.center = box.center();
  double r = 0;
  for (const auto& v : p.vertices) r = std::max(r, (v - p.center).norm());
  p.radius = r + p.sweep;
  p.points.resize(3, static_cast<Eigen::Index>(p.vertices.size()));
  for (size_t i = 0; i < p.vertices.size(); ++i)
    p.points.col(static_cast<Eigen::Index>(i)) = p.vertices[i];
}

// A component counts as convex when no vertex lies more than 0.5% of its size in front of the
// plane of any face, nor outside any boundary edge within that face's plane (what makes a flat
// polygon with a notch, such as a wall's face around a doorway, non-convex): tessellated round
// shapes (non-planar quads) pass, an L-shape does not. Its hull then exceeds it by at most that
// much, on the safe side.
bool isConvex(const std::vector<Vector3d>& v, const std::vector<Eigen::Vector3i>& tris) {
  Eigen::AlignedBox3d box;
  for (const auto& p : v) box.extend(p);
  const double eps = 5e-3 * std::max(box.diagonal().norm(), 1e-9);
  std::map<std::pair<int, int>, int> uses;  // undirected edge -> triangles using it
  for (const auto& t : tris)
    for (int k = 0; k < 3; ++k) ++uses[std::minmax(t[k], t[(k + 1) % 3])];
  auto allBehind = [&](const Vector3d& u, const Vector3d& origin) {
    for (const auto& p : v)
      if (u.dot(p - origin) > eps) return false;
    return true;
  };
  for (const auto& t : tris) {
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

// A non-convex component up to this many triangles becomes one piece per triangle, exact for
// a surface (as FCL's meshes are); larger ones keep their hull and fall back to FCL.
constexpr size_t kMaxTrianglePieces = 256;

}  // namespace

std::vector<ConvexPiece> convexPieces(const model::Geometry& g) {
  std::vector<ConvexPiece> out;
  switch (g.shape) {
    case model::Geometry::Shape::Box: {
      ConvexPiece p;
      for (int i = 0; i < 8; ++i)
        p.vertices.emplace_back((i & 1 ? 0.5 : -0.5) * g.size[0], (i & 2 ? 0.5 : -0.5) * g.size[1],
                                (i & 4 ? 0.5 : -0.5) * g.size[2]);
      out.push_back(p);
      break;
    }
    case model::Geometry::Shape::Cylinder: {
      // Circumscribed 32-gon prism: it contains the cylinder.
      ConvexPiece p;
      const int n = 32;
      const double r = g.size[0] / std::cos(M_PI / n), h = g.size[1] / 2;
      for (int k = 0; k < n; ++k)
        for (double z : {-h, h})
          p.vertices.emplace_back(r * std::cos(2 * M_PI * k / n), r * std::sin(2 * M_PI * k / n),
                                  z);
      out.push_back(p);
      break;
    }
    case model::Geometry::Shape::Sphere: {
      ConvexPiece p;
      p.vertices.emplace_back(0, 0, 0);
      p.sweep = g.size[0];
      out.push_back(p);
      break;
    }
    case model::Geometry::Shape::Mesh: {
      const auto& m = *g.mesh;
      const int nv = static_cast<int>(m.positions.size());
      // Files repeat a position for each face that uses it (per-face normals, STL): weld them
      // so that faces connect and GJK's support scans each point once. Exporters leave
      // near-duplicates (a pole written as a ring of points 1e-7 m apart): points closer than
      // 1e-5 of the mesh's size are one, looked up in the neighbouring grid cells.
      Eigen::AlignedBox3f box;
      for (const auto& x : m.positions) box.extend(x);
      const double tol = std::max(1e-5 * static_cast<double>(box.diagonal().norm()), 1e-12);
      std::vector<int> weld(nv);
      std::map<std::array<long long, 3>, std::vector<int>> grid;
      for (int i = 0; i < nv; ++i) {
        const Eigen::Vector3d x = m.positions[i].cast<double>();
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
      std::vector<Eigen::Vector3i> welded;
      for (const auto& t : m.triangles) welded.emplace_back(weld[t[0]], weld[t[1]], weld[t[2]]);
      std::vector<int> parent(nv);
      std::iota(parent.begin(), parent.end(), 0);
      for (const auto& t : welded) {
        parent[findRoot(parent, t[1])] = findRoot(parent, t[0]);
        parent[findRoot(parent, t[2])] = findRoot(parent, t[0]);
      }
      std::vector<int> piece_of(nv, -1), local(nv, -1);
      std::vector<std::vector<Eigen::Vector3i>> tris;
      for (int i = 0; i < nv; ++i) {
        if (weld[i] != i) continue;
        const int r = findRoot(parent, i);
        if (piece_of[r] < 0) {
          piece_of[r] = static_cast<int>(out.size());
          out.emplace_back();
          tris.emplace_back();
        }
        ConvexPiece& p = out[piece_of[r]];
        local[i] = static_cast<int>(p.vertices.size());
        p.vertices.push_back(m.positions[i].cast<double>().cwiseProduct(g.scale));
      }
      for (const auto& t : welded)
        tris[piece_of[findRoot(parent, t[0])]].emplace_back(local[t[0]], local[t[1]], local[t[2]]);
      const size_t components = out.size();
      for (size_t k = 0; k < components; ++k) {
        out[k].exact = isConvex(out[k].vertices, tris[k]);
        if (out[k].exact || tris[k].size() > kMaxTrianglePieces) continue;
        for (const auto& t : tris[k]) {
          ConvexPiece tri;
          for (int i = 0; i < 3; ++i) tri.vertices.push_back(out[k].vertices[t[i]]);
          out.push_back(std::move(tri));
        }
        out[k].vertices.clear();  // replaced by its triangles, removed below
      }
      // Lone vertices without triangles are not part of the surface.
      out.erase(std::remove_if(out.begin(), out.end(),
                               [](const ConvexPiece& p) { return p.vertices.size() < 3; }),
                out.end());
      break;
    }
  }
  for (auto& p : out) finishPiece(p);
  return out;
}

namespace {

struct Simplex {
  Vector3d p[4] = {Vector3d::Zero(), Vector3d::Zero(), Vector3d::Zero(), Vector3d::Zero()};
  int n = 0;
  void set(std::initializer_list<Vector3d> points) {
    n = 0;
    for (const auto& q : points) p[n++] = q;
  }
};

// Closest point to the origin on a triangle, keeping the vertices of the feature reached
// (Ericson, Real-Time Collision Detection, 5.1.5).
Vector3d closestOnTriangle(const Vector3d& a, const Vector3d& b, const Vector3d& c, Simplex& s) {
  const Vector3d ab = b - a, ac = c - a;
  const double d1 = -ab.dot(a), d2 = -ac.dot(a);
  if (d1 <= 0 && d2 <= 0) {
    s.set({a});
    return a;
  }
  const double d3 = -ab.dot(b), d4 = -ac.dot(b);
  if (d3 >= 0 && d4 <= d3) {
    s.set({b});
    return b;
  }
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) {
    s.set({a, b});
    return Vector3d(a + d1 / (d1 - d3) * ab);
  }
  const double d5 = -ab.dot(c), d6 = -ac.dot(c);
  if (d6 >= 0 && d5 <= d6) {
    s.set({c});
    return c;
  }
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) {
    s.set({a, c});
    return Vector3d(a + d2 / (d2 - d6) * ac);
  }
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && d4 - d3 >= 0 && d5 - d6 >= 0) {
    s.set({b, c});
    return Vector3d(b + (d4 - d3) / ((d4 - d3) + (d5 - d6)) * (c - b));
  }
  const double denom = 1 / (va + vb + vc);
  s.set({a, b, c});
  return a + ab * (vb * denom) + ac * (vc * denom);
}

Vector3d closestOnSegment(const Vector3d& a, const Vector3d& b, Simplex& s) {
  const Vector3d ab = b - a;
  const double t = -a.dot(ab);
  if (t <= 0) {
    s.set({a});
    return a;
  }
  const double l2 = ab.squaredNorm();
  if (t >= l2) {
    s.set({b});
    return b;
  }
  s.set({a, b});
  return a + (t / l2) * ab;
}

// Returns false when the origin is inside the tetrahedron.
bool closestOnTetrahedron(const Simplex& in, Vector3d& v, Simplex& s) {
  const Vector3d& a = in.p[0];
  const Vector3d& b = in.p[1];
  const Vector3d& c = in.p[2];
  const Vector3d& d = in.p[3];
  const Vector3d faces[4][4] = {{a, b, c, d}, {a, c, d, b}, {a, d, b, c}, {b, d, c, a}};
  // A flat tetrahedron (flat pieces such as a wall's faces make them) has no inside: its closest
  // point is on one of its faces, and the side tests below would be noise.
  const double scale = std::max({(b - a).norm(), (c - a).norm(), (d - a).norm()});
  const bool flat = std::abs((b - a).cross(c - a).dot(d - a)) <= 1e-9 * scale * scale * scale;
  double best = std::numeric_limits<double>::infinity();
  bool outside_any = false;
  for (const auto& f : faces) {
    const Vector3d n = (f[1] - f[0]).cross(f[2] - f[0]);
    const double so = -n.dot(f[0]), sd = n.dot(f[3] - f[0]);
    if (!flat && so * sd >= 0) continue;  // origin on the inner side
    outside_any = true;
    Simplex fs;
    const Vector3d q = closestOnTriangle(f[0], f[1], f[2], fs);
    if (q.squaredNorm() < best) {
      best = q.squaredNorm();
      v = q;
      s = fs;
    }
  }
  return outside_any;
}

Vector3d support(const ConvexPiece& p, const Eigen::Isometry3d& pose, const Vector3d& dir) {
  const Vector3d local = pose.linear().transpose() * dir;
  Eigen::Index best = 0;
  (local.transpose() * p.points).maxCoeff(&best);
  return pose * p.vertices[best];
}

}  // namespace

double convexDistance(const ConvexPiece& a, const Eigen::Isometry3d& pose_a, const ConvexPiece& b,
                      const Eigen::Isometry3d& pose_b, double tolerance) {
  // GJK on the Minkowski difference C = A - B of the hulls; sweeps are subtracted at the end.
  Vector3d v = pose_a * a.vertices[0] - pose_b * b.vertices[0];
  Simplex s;
  double lower = 0;
  const double sweep = a.sweep + b.sweep;
  for (int iter = 0; iter < 64; ++iter) {
    const double vn = v.norm();
    if (vn < 1e-12) return 0;
    const Vector3d w = support(a, pose_a, -v) - support(b, pose_b, v);
    // Every point c of C has c.v/|v| >= w.v/|v|: a certified lower bound.
    lower = std::max(lower, w.dot(v) / vn);
    // Converged, or no progress (w already spans the simplex): the bound stands either way.
    if (vn - lower <= tolerance || vn * vn - v.dot(w) <= 1e-14 * vn * vn) break;
    s.p[s.n++] = w;
    Simplex next = s;
    switch (s.n) {
      case 1:
        v = w;
        break;
      case 2:
        v = closestOnSegment(s.p[0], s.p[1], next);
        break;
      case 3:
        v = closestOnTriangle(s.p[0], s.p[1], s.p[2], next);
        break;
      default:
        // Inside: the origin is in C, and the certified bound says so too (lower <= 0).
        if (!closestOnTetrahedron(s, v, next)) return std::max(0.0, lower - sweep);
    }
    s = next;
  }
  return std::max(0.0, lower - sweep);
}

}  // namespace glissade::collision
