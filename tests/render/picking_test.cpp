// Camera navigation, picking and the gizmo: plain geometry, no GL.
#include <gtest/gtest.h>

#include "render/gizmo.h"
#include "render/picking.h"

namespace glissade::render {
namespace {

constexpr int kW = 800, kH = 600;

Camera testCamera() {
  Camera c;
  c.eye = Eigen::Vector3d(3, -4, 2.5);
  c.target = Eigen::Vector3d(0.2, 0.1, 0.5);
  return c;
}

double distanceToRay(const Ray& r, const Eigen::Vector3d& p) {
  return (p - r.origin).cross(r.direction).norm();
}

TEST(Camera, RayThroughAProjectedPointPassesThroughIt) {
  const Camera c = testCamera();
  for (const Eigen::Vector3d& p :
       {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1, 0.5, 1.2), Eigen::Vector3d(-0.7, 1, 0.1)}) {
    const Eigen::Vector3d px = c.project(p, kW, kH);
    EXPECT_LT(distanceToRay(rayThrough(c, px.x(), px.y(), kW, kH), p), 1e-9);
  }
  Eigen::Vector3d floor;
  const Eigen::Vector3d px = c.project(Eigen::Vector3d(0.4, -0.3, 0), kW, kH);
  ASSERT_TRUE(hitPlane(rayThrough(c, px.x(), px.y(), kW, kH), 0, floor));
  EXPECT_LT((floor - Eigen::Vector3d(0.4, -0.3, 0)).norm(), 1e-9);
}

TEST(Camera, OrbitKeepsTheDistancePanFollowsTheCursorZoomApproaches) {
  Camera c = testCamera();
  const double d0 = (c.eye - c.target).norm();
  orbit(c, 0.8, 0.3);
  EXPECT_NEAR((c.eye - c.target).norm(), d0, 1e-12);
  orbit(c, 0, 10);  // stops short of the pole
  EXPECT_GT(c.eye.z() - c.target.z(), 0.99 * d0);
  EXPECT_LT(c.eye.z() - c.target.z(), d0);

  c = testCamera();
  const Eigen::Vector3d target = c.target;
  pan(c, 40, -25, kH);
  const Eigen::Vector3d px = c.project(target, kW, kH);
  EXPECT_NEAR(px.x(), kW / 2.0 + 40, 1e-6);
  EXPECT_NEAR(px.y(), kH / 2.0 - 25, 1e-6);

  c = testCamera();
  zoom(c, 0.5);
  EXPECT_NEAR((c.eye - c.target).norm(), 0.5 * d0, 1e-12);
}

TEST(Picking, TheNearestPickableMeshUnderTheCursorIsHit) {
  DrawList list;
  model::Geometry box;
  box.shape = model::Geometry::Shape::Box;
  box.size = Eigen::Vector3d(0.4, 0.4, 0.4);
  Eigen::Isometry3d near = Eigen::Isometry3d::Identity(), far = near;
  near.translation() = Eigen::Vector3d(0, 0, 0.2);
  far.translation() = Eigen::Vector3d(0, 0, -1);  // behind the first from above
  addGeometry(list, box, far);
  list.meshes.back().pick = 7;
  addGeometry(list, box, near);
  list.meshes.back().pick = 3;
  addGeometry(list, box, Eigen::Isometry3d(Eigen::Translation3d(0, 0, 1)));  // not pickable

  Camera top;
  top.eye = Eigen::Vector3d(0.05, 0.03, 5);
  top.target = Eigen::Vector3d(0.05, 0.03, 0);
  top.up = Eigen::Vector3d::UnitY();
  const auto hit = pickMesh(list, rayThrough(top, kW / 2.0, kH / 2.0, kW, kH));
  ASSERT_TRUE(hit);
  EXPECT_EQ(hit->pick, 3);
  EXPECT_NEAR(hit->point.z(), 0.4, 1e-6);  // the near box's top face
  EXPECT_NEAR(hit->normal.z(), 1, 1e-9);
  EXPECT_FALSE(pickMesh(list, rayThrough(top, 5, 5, kW, kH)));  // beside the boxes

  // The selection's bounds and outline: the near box only.
  const Eigen::AlignedBox3d b = pickBounds(list, 3);
  EXPECT_LT((b.min() - Eigen::Vector3d(-0.2, -0.2, 0)).norm(), 1e-6);
  EXPECT_LT((b.max() - Eigen::Vector3d(0.2, 0.2, 0.4)).norm(), 1e-6);
  EXPECT_TRUE(pickBounds(list, 5).isEmpty());
  DrawList outline;
  addBoxOutline(outline, b, Eigen::Vector4f::Ones());
  ASSERT_EQ(outline.lines.size(), 1u);
  ASSERT_EQ(outline.lines[0].points.size(), 24u);  // twelve edges
  for (size_t k = 0; k < 24; k += 2)               // each along one axis, as long as the box
    EXPECT_NEAR((outline.lines[0].points[k + 1] - outline.lines[0].points[k]).norm(), 0.4, 1e-6);
}

TEST(Gizmo, DraggingAnArrowMovesAlongItsAxisTheRingTurns) {
  const Camera c = testCamera();
  const Gizmo g{Eigen::Vector3d(0.3, -0.2, 0.4), 0.5};
  auto pixel = [&](const Eigen::Vector3d& p) -> Eigen::Vector2d {
    return c.project(p, kW, kH).head<2>();
  };
  const Eigen::Vector2d on_x = pixel(g.centre + 0.7 * g.size * Eigen::Vector3d::UnitX());
  EXPECT_EQ(gizmoHandleAt(g, c, on_x.x(), on_x.y(), kW, kH), GizmoHandle::kX);
  const Eigen::Vector2d on_z = pixel(g.centre + 0.6 * g.size * Eigen::Vector3d::UnitZ());
  EXPECT_EQ(gizmoHandleAt(g, c, on_z.x(), on_z.y(), kW, kH), GizmoHandle::kZ);
  const Eigen::Vector2d on_ring = pixel(g.centre + g.size * Eigen::Vector3d(-1, 1, 0).normalized());
  EXPECT_EQ(gizmoHandleAt(g, c, on_ring.x(), on_ring.y(), kW, kH), GizmoHandle::kYaw);
  EXPECT_EQ(gizmoHandleAt(g, c, 2, 2, kW, kH), GizmoHandle::kNone);

  Eigen::Isometry3d start = Eigen::Isometry3d::Identity();
  start.translation() = g.centre;
  const Eigen::Vector2d to_x = pixel(g.centre + (0.7 * g.size + 0.3) * Eigen::Vector3d::UnitX());
  const Eigen::Isometry3d moved = dragGizmo(GizmoHandle::kX, g, start, c, on_x, to_x, kW, kH);
  EXPECT_LT((moved.translation() - (g.centre + Eigen::Vector3d(0.3, 0, 0))).norm(), 1e-6);

  const Eigen::Vector2d from = pixel(g.centre + g.size * Eigen::Vector3d::UnitX());
  const Eigen::Vector2d to = pixel(g.centre + g.size * Eigen::Vector3d::UnitY());
  const Eigen::Isometry3d turned = dragGizmo(GizmoHandle::kYaw, g, start, c, from, to, kW, kH);
  EXPECT_LT((turned.linear() * Eigen::Vector3d::UnitX() - Eigen::Vector3d::UnitY()).norm(), 1e-6);
  EXPECT_LT((turned.translation() - g.centre).norm(), 1e-9);  // turned about its centre
}

}  // namespace
}  // namespace glissade::render
