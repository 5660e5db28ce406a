// Merging the scene's objects for drawing, and culling to the view: plain C++, checked exactly.
#include "render/mesh_batch.h"

#include <gtest/gtest.h>

#include "render/camera.h"

namespace glissade::render {
namespace {

DrawMesh boxAt(const Eigen::Vector3f& at, const Eigen::Vector4f& color,
               std::shared_ptr<const Image> texture = nullptr) {
  DrawMesh d;
  d.mesh = unitBox();
  d.model.topRightCorner<3, 1>() = at;
  d.model.topLeftCorner<3, 3>() = Eigen::AngleAxisf(0.5f, Eigen::Vector3f::UnitZ()).matrix();
  d.color = color;
  d.texture = std::move(texture);
  d.pick = 0;
  return d;
}

TEST(MeshBatch, MergesByTextureAndFloorCellInWorldCoordinates) {
  const auto wood = std::make_shared<const Image>(Image{1, 1, {1, 2, 3, 4}});
  const Eigen::Vector4f red(1, 0, 0, 1), blue(0, 0, 1, 1);
  std::vector<DrawMesh> meshes = {boxAt({0.5f, 0.5f, 0}, red), boxAt({1.5f, 0.5f, 0}, blue),
                                  boxAt({1, 1, 1}, red, wood), boxAt({9, 0.5f, 0}, red)};
  std::vector<const DrawMesh*> ptrs;
  for (const auto& m : meshes) ptrs.push_back(&m);
  const std::vector<MeshBatch> batches = batchMeshes(ptrs, 4.f);
  ASSERT_EQ(batches.size(), 3u);  // two untextured cells, one textured
  size_t triangles = 0;
  for (const MeshBatch& b : batches) {
    triangles += b.mesh->triangles.size();
    EXPECT_EQ(b.mesh->colors.size(), b.mesh->positions.size());
    // Every vertex where its box's placement puts it.
    for (const Eigen::Vector3f& p : b.mesh->positions) EXPECT_TRUE(b.bounds.contains(p));
  }
  EXPECT_EQ(triangles, 4 * unitBox()->triangles.size());
  const MeshBatch* near = nullptr;
  for (const MeshBatch& b : batches)
    if (!b.texture && b.bounds.max().x() < 4) near = &b;
  ASSERT_TRUE(near);
  // The first two boxes, each vertex coloured as its object and moved by its placement.
  ASSERT_EQ(near->mesh->positions.size(), 2 * unitBox()->positions.size());
  const size_t n = unitBox()->positions.size();
  EXPECT_EQ(near->mesh->colors[0], red);
  EXPECT_EQ(near->mesh->colors[n], blue);
  EXPECT_TRUE(near->mesh->positions[n].isApprox(
      (meshes[1].model * unitBox()->positions[0].homogeneous()).head<3>()));
  EXPECT_TRUE(near->mesh->uvs.empty());
  // The signature follows any change of placement, colour or texture.
  const std::uint64_t s0 = batchSignature(ptrs);
  meshes[1].color = red;
  EXPECT_NE(batchSignature(ptrs), s0);
  meshes[1].color = blue;
  EXPECT_EQ(batchSignature(ptrs), s0);
  meshes[2].model(0, 3) += 0.01f;
  EXPECT_NE(batchSignature(ptrs), s0);
}

TEST(MeshBatch, BoxesOutsideTheViewAreCulledAndInsideKept) {
  Camera c;
  c.eye = {0, 0, 1};
  c.target = {5, 0, 1};
  const Eigen::Matrix4f vp = (c.projection(1.6) * c.view()).cast<float>();
  auto box = [](const Eigen::Vector3f& at) {
    return Eigen::AlignedBox3f(at - Eigen::Vector3f::Constant(0.2f),
                               at + Eigen::Vector3f::Constant(0.2f));
  };
  EXPECT_FALSE(outsideView(vp, box({5, 0, 1})));     // ahead
  EXPECT_TRUE(outsideView(vp, box({-5, 0, 1})));     // behind
  EXPECT_TRUE(outsideView(vp, box({5, 40, 1})));     // far to the side
  EXPECT_FALSE(outsideView(vp, box({0.1f, 0, 1})));  // around the eye, straddling the near plane
  // A transformed box's world bounds hold every transformed corner.
  Eigen::Matrix4f m = Eigen::Matrix4f::Identity();
  m.topLeftCorner<3, 3>() = Eigen::AngleAxisf(0.7f, Eigen::Vector3f(1, 2, 3).normalized()).matrix();
  m.topRightCorner<3, 1>() = Eigen::Vector3f(1, -2, 0.5f);
  const Eigen::Vector3f lo(-1, -0.5f, 0), hi(2, 0.5f, 1);
  const Eigen::AlignedBox3f w = worldBounds(m, lo, hi);
  for (int k = 0; k < 8; ++k) {
    const Eigen::Vector3f p((k & 1) ? hi.x() : lo.x(), (k & 2) ? hi.y() : lo.y(),
                            (k & 4) ? hi.z() : lo.z());
    EXPECT_TRUE(w.contains((m * p.homogeneous()).head<3>()));
  }
}

}  // namespace
}  // namespace glissade::render

namespace glissade::render {
namespace {

// A finely tessellated sphere (80 x 160 quads), its own object.
DrawMesh denseSphere() {
  auto m = std::make_shared<model::Mesh>();
  const int nu = 80, nv = 160;
  for (int i = 0; i <= nu; ++i)
    for (int j = 0; j < nv; ++j) {
      const float u = static_cast<float>(M_PI) * i / nu, v = 2 * static_cast<float>(M_PI) * j / nv;
      const Eigen::Vector3f n(std::sin(u) * std::cos(v), std::sin(u) * std::sin(v), std::cos(u));
      m->positions.push_back(0.5f * n);
      m->normals.push_back(n);
    }
  for (int i = 0; i < nu; ++i)
    for (int j = 0; j < nv; ++j) {
      const int a = i * nv + j, b = i * nv + (j + 1) % nv;
      m->triangles.emplace_back(a, b, b + nv);
      m->triangles.emplace_back(a, b + nv, a + nv);
    }
  DrawMesh d;
  d.mesh = m;
  d.pick = 0;
  return d;
}

TEST(MeshBatch, LevelsGetCoarserAndAreChosenByTheirErrorOnScreen) {
  const DrawMesh sphere = denseSphere();
  const std::vector<MeshBatch> plain = batchMeshes({&sphere}, 4.f);
  ASSERT_EQ(plain.size(), 1u);
  EXPECT_TRUE(plain[0].coarser.empty());
  const std::vector<MeshBatch> batches = batchMeshes({&sphere}, 4.f, true);
  ASSERT_EQ(batches.size(), 1u);
  const MeshBatch& b = batches[0];
  ASSERT_GE(b.coarser.size(), 3u);
  size_t triangles = b.mesh->triangles.size();
  float error = 0;
  for (const auto& level : b.coarser) {
    EXPECT_LE(level.mesh->triangles.size(), 0.8 * triangles);
    EXPECT_GE(level.error, error);
    triangles = level.mesh->triangles.size();
    error = level.error;
    // Simplification moves no vertex: each one is on the sphere, normals kept.
    for (const auto& p : level.mesh->positions) EXPECT_NEAR(p.norm(), 0.5f, 1e-5f);
    EXPECT_EQ(level.mesh->normals.size(), level.mesh->positions.size());
  }
  const float ppr = 800;                                // pixels per radian
  EXPECT_EQ(b.meshFor(0, ppr, 1).get(), b.mesh.get());  // the eye inside the bounds
  EXPECT_EQ(b.meshFor(5, ppr, 0).get(), b.mesh.get());  // levels off
  EXPECT_EQ(b.meshFor(1e6f, ppr, 1).get(), b.coarser.back().mesh.get());
  // Where the first level's error covers 0.9 px and the second's more than one, the first.
  const float d = b.coarser[0].error * ppr / 0.9f;
  ASSERT_GT(b.coarser[1].error * ppr / d, 1.f);
  EXPECT_EQ(b.meshFor(d, ppr, 1).get(), b.coarser[0].mesh.get());
}

}  // namespace
}  // namespace glissade::render
