// Flat patches re-triangulated from their outline: same surface, fewer triangles.
#include "render/planar_simplify.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <functional>
#include <set>

namespace glissade::render {
namespace {

// An n x n grid of unit cells in z = 0 (cells where `keep` says), facing +z, uv = (x, y) / n.
model::Mesh grid(
    int n, const std::function<bool(int, int)>& keep = [](int, int) { return true; }) {
  model::Mesh m;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) {
      m.positions.emplace_back(static_cast<float>(i), static_cast<float>(j), 0.f);
      m.normals.emplace_back(0.f, 0.f, 1.f);
      m.uvs.emplace_back(static_cast<float>(i) / n, static_cast<float>(j) / n);
    }
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      if (!keep(i, j)) continue;
      const int k = j * (n + 1) + i;
      m.triangles.emplace_back(k, k + 1, k + n + 2);
      m.triangles.emplace_back(k, k + n + 2, k + n + 1);
    }
  return m;
}

// Signed area of the triangles about +z (all counter-clockwise: the sum of positive areas).
double area(const model::Mesh& m, bool* ccw = nullptr) {
  double a = 0;
  if (ccw) *ccw = true;
  for (const auto& t : m.triangles) {
    const Eigen::Vector3f u = m.positions[t[1]] - m.positions[t[0]];
    const Eigen::Vector3f v = m.positions[t[2]] - m.positions[t[0]];
    const double z = 0.5 * u.cross(v).z();
    if (ccw && z <= 0) *ccw = false;
    a += z;
  }
  return a;
}

TEST(PlanarSimplify, AGridBecomesItsOutline) {
  model::Mesh m = grid(12);
  EXPECT_EQ(simplifyPlanarPatches(m), 288u - 2u);
  bool ccw = false;
  EXPECT_NEAR(area(m, &ccw), 144, 1e-3);
  EXPECT_TRUE(ccw);
}

TEST(PlanarSimplify, ANonConvexOutlineKeepsItsArea) {
  // An L: the 6 x 6 grid without its top-right 3 x 3 quarter.
  model::Mesh m = grid(6, [](int i, int j) { return i < 3 || j < 3; });
  const size_t before = m.triangles.size();
  EXPECT_GT(simplifyPlanarPatches(m), 0u);
  EXPECT_LE(m.triangles.size(), 4u);
  EXPECT_LT(m.triangles.size(), before);
  bool ccw = false;
  EXPECT_NEAR(area(m, &ccw), 27, 1e-3);
  EXPECT_TRUE(ccw);
}

TEST(PlanarSimplify, PatchesItCannotRedrawExactlyStayAsTheyAre) {
  model::Mesh bent = grid(4);
  bent.uvs[7].x() += 0.05f;  // an interior texture coordinate off the affine map
  EXPECT_EQ(simplifyPlanarPatches(bent), 0u);
  model::Mesh holed = grid(4, [](int i, int j) { return !(i == 1 && j == 1); });
  EXPECT_EQ(simplifyPlanarPatches(holed), 0u);  // an outline and a hole
  model::Mesh shaded = grid(4);
  shaded.normals[6] = Eigen::Vector3f(0.f, 0.6f, 0.8f);  // shaded as a curve
  EXPECT_EQ(simplifyPlanarPatches(shaded), 0u);
}

TEST(PlanarSimplify, VerticesSharedWithAnotherPatchStay) {
  // A fold: the grid's right column of cells tilted up 90 degrees about x = 3, sharing the
  // vertices of that line with the flat part.
  model::Mesh m = grid(4);
  for (auto& p : m.positions)
    if (p.x() > 3.5f) p = Eigen::Vector3f(3.f, p.y(), 1.f);
  simplifyPlanarPatches(m);
  std::set<std::pair<float, float>> used;  // (y, z) of the triangles' corners on x = 3
  for (const auto& t : m.triangles)
    for (int k = 0; k < 3; ++k)
      if (m.positions[t[k]].x() == 3.f) used.insert({m.positions[t[k]].y(), m.positions[t[k]].z()});
  for (int j = 0; j <= 4; ++j)  // no T-junction along the fold
    EXPECT_TRUE(used.count({static_cast<float>(j), 0.f})) << j;
}

}  // namespace
}  // namespace glissade::render
