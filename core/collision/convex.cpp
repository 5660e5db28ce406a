#include "core/collision/convex.h"

#include <algorithm>
#include <array>

#include "core/model/convex_hull.h"
#include "core/model/mesh_parts.h"

namespace glissade::collision {

void ConvexPiece::transform(const Eigen::Isometry3d& m) {
  for (auto& v : vertices) v = m * v;
  points = m * points;
  center = m * center;
}

namespace {

using Eigen::Vector3d;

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

// Hulls of more vertices than this are searched by hill climbing rather than by a scan.
constexpr size_t kClimbFrom = 32;

std::vector<std::vector<int>> hullNeighbours(size_t vertices,
                                             const std::vector<Eigen::Vector3i>& triangles) {
  std::vector<std::vector<int>> out(vertices);
  auto link = [&](int a, int b) {
    if (std::find(out[a].begin(), out[a].end(), b) == out[a].end()) out[a].push_back(b);
  };
  for (const auto& t : triangles)
    for (int k = 0; k < 3; ++k) {
      link(t[k], t[(k + 1) % 3]);
      link(t[(k + 1) % 3], t[k]);
    }
  return out;
}

// Keeps only a convex piece's hull vertices (the support of a point set is on its hull) and
// their hull edges, for the hill-climbing search.
void climbHull(ConvexPiece& p) {
  const model::ConvexHull hull = model::convexHull(p.vertices);
  if (hull.triangles.empty()) return;
  p.vertices = hull.vertices;
  p.neighbours = hullNeighbours(hull.vertices.size(), hull.triangles);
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
      if (!g.pieces.empty()) {  // a collision proxy: its pieces are qhull's hulls
        for (const auto& piece : g.pieces) {
          ConvexPiece p;
          for (const auto& x : piece->positions) p.vertices.push_back(x.cast<double>());
          if (p.vertices.size() > kClimbFrom)
            p.neighbours = hullNeighbours(p.vertices.size(), piece->triangles);
          out.push_back(std::move(p));
        }
        break;
      }
      for (model::MeshPart& part : model::meshParts(*g.mesh, g.scale)) {
        const bool convex = model::isConvex(part);
        if (convex || part.triangles.size() > kMaxTrianglePieces) {
          ConvexPiece p;
          p.exact = convex;
          p.vertices = std::move(part.vertices);
          if (convex && p.vertices.size() > kClimbFrom) climbHull(p);
          out.push_back(std::move(p));
          continue;
        }
        for (const auto& t : part.triangles) {
          ConvexPiece tri;
          for (int i = 0; i < 3; ++i) tri.vertices.push_back(part.vertices[t[i]]);
          out.push_back(std::move(tri));
        }
      }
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
  if (!p.neighbours.empty()) {
    // Climb the hull's edges to a vertex no neighbour beats: on a convex polytope, the highest.
    int best = 0;
    double top = local.dot(p.vertices[0]);
    for (bool moved = true; moved;) {
      moved = false;
      for (int n : p.neighbours[best]) {
        const double d = local.dot(p.vertices[n]);
        if (d > top) {
          top = d;
          best = n;
          moved = true;
          break;
        }
      }
    }
    return pose * p.vertices[best];
  }
  thread_local Eigen::RowVectorXd dots;  // no allocation per call once it has grown
  dots.noalias() = local.transpose() * p.points;
  Eigen::Index best = 0;
  dots.maxCoeff(&best);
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
