#include "core/model/convex_hull.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cstdio>
#include <map>

extern "C" {
#include <libqhull_r/qhull_ra.h>
}

namespace glissade::model {

namespace {

constexpr double kThickness = 2.5e-4;  // half the thickness given to a flat set (m)

// Adds copies of the points shifted along the normal of their best-fit plane when the set is
// flatter than kThickness: qhull rejects a flat initial simplex.
std::vector<Eigen::Vector3d> thickened(const std::vector<Eigen::Vector3d>& points) {
  Eigen::Vector3d mean;
  const Eigen::Matrix3d axes = principalAxes(points, mean);
  std::vector<Eigen::Vector3d> out = points;
  // Thin along the smallest axis, or along the two smallest for a line or a point.
  for (int axis = 0; axis < 2; ++axis) {
    const Eigen::Vector3d n = axes.col(axis);
    double lo = 0, hi = 0;
    for (const auto& p : points) {
      lo = std::min(lo, n.dot(p - mean));
      hi = std::max(hi, n.dot(p - mean));
    }
    if (hi - lo > 2 * kThickness) break;
    const size_t count = out.size();
    for (size_t i = 0; i < count; ++i) {
      out.push_back(out[i] + kThickness * n);
      out[i] -= kThickness * n;
    }
  }
  return out;
}

}  // namespace

Eigen::Matrix3d principalAxes(const std::vector<Eigen::Vector3d>& points, Eigen::Vector3d& mean) {
  mean = Eigen::Vector3d::Zero();
  for (const auto& p : points) mean += p;
  mean /= static_cast<double>(points.size());
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (const auto& p : points) cov += (p - mean) * (p - mean).transpose();
  return Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(cov).eigenvectors();
}

ConvexHull convexHull(const std::vector<Eigen::Vector3d>& input) {
  ConvexHull hull;
  if (input.empty()) return hull;
  const std::vector<Eigen::Vector3d> points = thickened(input);
  std::vector<coordT> coords;
  coords.reserve(3 * points.size());
  for (const auto& p : points) coords.insert(coords.end(), {p.x(), p.y(), p.z()});
  qhT qh_storage;
  qhT* qh = &qh_storage;
  FILE* quiet = std::fopen("/dev/null", "w");  // qhull reports failures there; we return empty
  FILE* err = quiet ? quiet : stderr;
  qh_zero(qh, err);
  char options[] = "qhull Qt";
  const int status = qh_new_qhull(qh, 3, static_cast<int>(points.size()), coords.data(), False,
                                  options, nullptr, err);
  if (status == 0) {
    qh_getarea(qh, qh->facet_list);
    hull.volume = qh->totvol;
    std::map<int, int> index;  // input point id -> hull vertex
    auto vertexIndex = [&](vertexT* v) {
      const int id = qh_pointid(qh, v->point);
      auto [it, added] = index.emplace(id, static_cast<int>(hull.vertices.size()));
      if (added) hull.vertices.push_back(points[id]);
      return it->second;
    };
    facetT* facet;
    FORALLfacets {
      vertexT *vertex, **vertexp;
      std::vector<int> ids;
      FOREACHvertex_(facet->vertices) ids.push_back(vertexIndex(vertex));
      if (ids.size() != 3) continue;
      Eigen::Vector3i t(ids[0], ids[1], ids[2]);
      const Eigen::Vector3d& a = hull.vertices[t[0]];
      const Eigen::Vector3d n = (hull.vertices[t[1]] - a).cross(hull.vertices[t[2]] - a);
      if (n.dot(Eigen::Vector3d(facet->normal[0], facet->normal[1], facet->normal[2])) < 0)
        std::swap(t[1], t[2]);
      hull.triangles.push_back(t);
    }
  }
  qh_freeqhull(qh, !qh_ALL);
  int curlong = 0, totlong = 0;
  qh_memfreeshort(qh, &curlong, &totlong);
  if (quiet) std::fclose(quiet);
  return hull;
}

}  // namespace glissade::model
