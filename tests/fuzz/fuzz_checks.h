// The fuzzers' oracle: what a loader returned holds only finite, possible numbers. Written
// independently of the loaders' own validation, so a value they let through is a finding.
#pragma once
#include <Eigen/Core>
#include <cmath>
#include <string>

#include "core/model/robot_loader.h"
#include "core/model/robot_model.h"
#include "fuzz_support.h"

namespace glissade::fuzz {

template <typename Derived>
void requireFinite(const Eigen::DenseBase<Derived>& v, const std::string& what) {
  if (!v.allFinite()) finding("non-finite value accepted", what);
}

inline void requireFinite(double v, const std::string& what) {
  if (!std::isfinite(v)) finding("non-finite value accepted", what);
}

inline void checkMesh(const model::Mesh& m, const std::string& what) {
  for (const auto& p : m.positions) requireFinite(p, what + " vertex");
  for (const auto& n : m.normals) requireFinite(n, what + " normal");
  const int nv = static_cast<int>(m.positions.size());
  for (const auto& t : m.triangles)
    if (t.minCoeff() < 0 || t.maxCoeff() >= nv) finding("triangle index out of range", what);
}

inline void checkGeometry(const model::Geometry& g, const std::string& what) {
  requireFinite(g.origin.matrix(), what + " origin");
  requireFinite(g.size, what + " size");
  requireFinite(g.scale, what + " scale");
  requireFinite(g.color, what + " color");
  if (g.shape == model::Geometry::Shape::Mesh) {
    if (!g.mesh) finding("mesh geometry without a mesh", what);
    checkMesh(*g.mesh, what);
    if (g.scale.minCoeff() <= 0) finding("non-positive mesh scale accepted", what);
  } else if (g.size.head(g.shape == model::Geometry::Shape::Box ? 3 : 1).minCoeff() <= 0) {
    finding("non-positive shape size accepted", what);
  }
}

inline void checkModel(const model::RobotModel& m) {
  for (const auto& l : m.links) {
    const std::string w = "link " + l.name;
    requireFinite(l.placement.matrix(), w + " placement");
    requireFinite(l.axis, w + " axis");
    requireFinite(l.mass, w + " mass");
    requireFinite(l.com, w + " com");
    requireFinite(l.inertia, w + " inertia");
    if (l.mass < 0) finding("negative mass accepted", w);
    for (const auto& g : l.collisions) checkGeometry(g, w + " collision");
    for (const auto& g : l.visuals) checkGeometry(g, w + " visual");
  }
  for (int i = 0; i < m.nq; ++i) {
    if (std::isnan(m.lower[i]) || std::isnan(m.upper[i]) || m.lower[i] > m.upper[i])
      finding("impossible joint limits accepted", m.q_names[i]);
  }
  if (m.half_sitting.size()) requireFinite(m.half_sitting, "half_sitting");
  for (const auto& f : m.feet) {
    requireFinite(f.sole_center, "sole_center");
    requireFinite(f.sole_size, "sole_size");
  }
  for (const auto& h : m.hands) requireFinite(h.point, "hand point");
}

/// The shipped robot, loaded once before fuzzing starts (FUZZ_KEEP_SHIPPED_ROBOT_LOADED):
/// holding it keeps its meshes in loadMeshCached's cache, so inputs that name them do not read
/// them again, and the load is not charged to the first input's time.
inline model::RobotModelPtr& keptRobot() {
  static model::RobotModelPtr robot;
  return robot;
}

#define FUZZ_KEEP_SHIPPED_ROBOT_LOADED                                                 \
  extern "C" int LLVMFuzzerInitialize(int*, char***) {                                 \
    glissade::fuzz::keptRobot() = glissade::model::loadRobot(                          \
        (glissade::fuzz::sourceDir() / "resources/robots/hrp2c/hrp2c.yaml").string()); \
    glissade::fuzz::scratch();                                                         \
    return 0;                                                                          \
  }

}  // namespace glissade::fuzz
