// The draw list (plain C++) and the OpenGL renderer in a real OSMesa context, checked by pixel.
#include <gtest/gtest.h>

#include "core/model/kinematics.h"
#include "core/model/mesh.h"
#include "core/scene/scene.h"
#include "render/gl_renderer.h"
#include "render/osmesa_context.h"
#include "render/picking.h"
#include "render/scene_draw.h"
#include "test_util.h"

namespace glissade::render {
namespace {

TEST(Camera, ProjectsTheTargetToTheCentreAndKeepsRightAndUp) {
  Camera c;
  c.eye = {3, 0, 1};
  c.target = {0, 0, 1};
  const Eigen::Vector3d mid = c.project(c.target, 640, 480);
  EXPECT_NEAR(mid.x(), 320, 1e-9);
  EXPECT_NEAR(mid.y(), 240, 1e-9);
  EXPECT_NEAR(mid.z(), 3, 1e-9);
  // Looking along -x with z up, +y is to the right and +z up (smaller row).
  EXPECT_GT(c.project({0, 0.5, 1}, 640, 480).x(), 320);
  EXPECT_LT(c.project({0, 0, 1.5}, 640, 480).y(), 240);
}

TEST(Camera, NamedViewsFrameTheBoxFromTheirSide) {
  const Eigen::AlignedBox3d box(Eigen::Vector3d(-2, -1, 0), Eigen::Vector3d(2, 1, 1));
  const Camera top = namedView("top", box, 1.6);
  // From above with x to the right and y up the image; every corner inside the frame.
  EXPECT_GT(top.project({1, 0, 0.5}, 640, 400).x(), 320);
  EXPECT_LT(top.project({0, 0.5, 0.5}, 640, 400).y(), 200);
  for (int k = 0; k < 8; ++k) {
    const Eigen::Vector3d p =
        top.project(box.corner(static_cast<Eigen::AlignedBox3d::CornerType>(k)), 640, 400);
    EXPECT_TRUE(p.x() >= 0 && p.x() <= 640 && p.y() >= 0 && p.y() <= 400) << k;
  }
  EXPECT_LT(namedView("front", box, 1.6).eye.y(), -1);
  EXPECT_GT(namedView("side", box, 1.6).eye.x(), 2);
  EXPECT_THROW(namedView("back", box, 1.6), std::invalid_argument);
}

TEST(DrawList, HoldsTheRobotAndTheScene) {
  const scene::Scene s = scene::loadScene(test::sourcePath("scenes/chairs.yaml"));
  DrawList list;
  addEnvironment(list, s);
  const size_t env = list.meshes.size();
  EXPECT_EQ(env, s.visuals.size());
  model::RobotData d(*s.robot);
  model::forwardKinematics(*s.robot, d, s.start_configuration);
  addRobot(list, *s.robot, d);
  size_t visuals = 0;
  for (const auto& l : s.robot->links) visuals += l.visuals.size();
  EXPECT_EQ(list.meshes.size() - env, visuals);
  // The bounds hold the robot's head (1.5 m tall) and both chairs.
  EXPECT_GT(list.bounds.max().z(), 1.4);
  EXPECT_LT(list.bounds.min().x(), -1.2);
  EXPECT_GT(list.bounds.max().y(), 0.5);
}

struct Rendered {
  std::vector<std::uint8_t> rgba;
  int w = 320, h = 240;
  Eigen::Vector3i at(const Eigen::Vector3d& px) const {
    const int x = static_cast<int>(px.x()), y = static_cast<int>(px.y());
    const size_t i = (static_cast<size_t>(y) * w + x) * 4;
    return {rgba[i], rgba[i + 1], rgba[i + 2]};
  }
};

// The planner's bounds come as dashes on the floor along the rectangle's four sides.
TEST(DrawList, DrawsThePlannersBoundsOnTheFloor) {
  scene::Scene s = scene::loadScene(test::sourcePath("scenes/chairs.yaml"));
  s.planner.bounds_lo = {-2, -0.5};
  s.planner.bounds_hi = {2, 0.5};
  DrawList list;
  addPlannerBounds(list, s);
  ASSERT_EQ(list.lines.size(), 1u);
  const auto& pts = list.lines[0].points;
  ASSERT_GT(pts.size(), 40u);
  double drawn = 0;
  for (size_t i = 0; i + 1 < pts.size(); i += 2) {
    for (const auto& p : {pts[i], pts[i + 1]}) {
      const bool on_x = std::abs(std::abs(p.x()) - 2) < 1e-5 && std::abs(p.y()) <= 0.5 + 1e-5;
      const bool on_y = std::abs(std::abs(p.y()) - 0.5) < 1e-5 && std::abs(p.x()) <= 2 + 1e-5;
      EXPECT_TRUE(on_x || on_y) << p.transpose();
      EXPECT_NEAR(p.z(), 0, 0.01);
    }
    drawn += (pts[i + 1] - pts[i]).norm();
  }
  EXPECT_NEAR(drawn, 0.5 * 2 * (4 + 1), 0.2);  // half of the perimeter: dashes and gaps
}

TEST(GlRenderer, DrawsTheRobotWhereTheCameraProjectsIt) {
  const scene::Scene s = scene::loadScene(test::sourcePath("scenes/chairs.yaml"));
  model::RobotData d(*s.robot);
  model::forwardKinematics(*s.robot, d, s.start_configuration);
  DrawList list;
  addRobot(list, *s.robot, d);
  Camera c;
  c.eye = {1.5, -3, 1.2};
  c.target = {-1.2, 0, 0.75};
  OsmesaContext context;
  GlRenderer renderer(context.procAddress());
  Rendered r;
  r.rgba = renderer.image(list, c, r.w, r.h);
  ASSERT_EQ(r.rgba.size(), static_cast<size_t>(r.w * r.h * 4));
  const Eigen::Vector3i bg = (list.background.head<3>() * 255).array().round().cast<int>();
  EXPECT_LE((r.at({2, 2, 0}) - bg).cwiseAbs().maxCoeff(), 1);  // nothing there
  // The head and a foot: lit grey (the robot's colours), not the background.
  for (const char* link : {"HEAD_LINK1", "LLEG_LINK5"}) {
    const Eigen::Vector3d p = d.oMl[s.robot->linkIndex(link)].translation();
    const Eigen::Vector3i px = r.at(c.project(p, r.w, r.h));
    EXPECT_GT((px - bg).cwiseAbs().maxCoeff(), 20) << link << " " << px.transpose();
  }
  // The same frame twice gives the same image.
  EXPECT_EQ(renderer.image(list, c, r.w, r.h), r.rgba);
}

TEST(GlRenderer, DrawsAnOverlayLineInItsColour) {
  DrawList list;
  DrawLines zmp;
  zmp.color = colors::kZmp;
  for (int k = -10; k < 10; ++k) {  // a dense strip of segments on the floor
    zmp.points.emplace_back(-1, 0.002f * k, 0.003f);
    zmp.points.emplace_back(1, 0.002f * k, 0.003f);
  }
  list.lines.push_back(zmp);
  Camera c;
  c.eye = {0, -2, 2};
  c.target = {0, 0, 0};
  OsmesaContext context;
  GlRenderer renderer(context.procAddress());
  Rendered r;
  r.rgba = renderer.image(list, c, r.w, r.h);
  const Eigen::Vector3i px = r.at(c.project({0.3, 0, 0.003}, r.w, r.h));
  const Eigen::Vector3i want = (colors::kZmp.head<3>() * 255).array().round().cast<int>();
  EXPECT_LE((px - want).cwiseAbs().maxCoeff(), 40) << px.transpose();
  EXPECT_LT(px.z(), 100);  // orange, not the pale background
}

// The triad in the bottom-left corner: each axis drawn in its colour toward where the camera
// sees that axis point; nothing there without it.
TEST(GlRenderer, DrawsTheAxesTriadTowardTheWorldsAxes) {
  Camera c;  // from (4, -4, 3): x to the lower right, y to the upper right, z up
  OsmesaContext context;
  GlRenderer renderer(context.procAddress());
  DrawList list;
  Rendered plain;
  plain.rgba = renderer.image(list, c, plain.w, plain.h, 1);
  list.axes_triad = true;
  Rendered r;
  r.rgba = renderer.image(list, c, r.w, r.h, 1);
  const int side = std::max(48, std::min(r.w, r.h) / 7);
  const Eigen::Vector2d centre(side / 2.0, r.h - side / 2.0);  // pixels, y down
  for (int a = 0; a < 3; ++a) {
    const Eigen::Vector3d o = c.project(c.target, r.w, r.h);
    const Eigen::Vector3d tip = c.project(c.target + 0.3 * Eigen::Vector3d::Unit(a), r.w, r.h);
    const Eigen::Vector2d dir = (tip - o).head<2>().normalized();
    Eigen::Vector2d sum = Eigen::Vector2d::Zero();
    int n = 0, n_plain = 0;
    for (int y = r.h - side; y < r.h; ++y)
      for (int x = 0; x < side; ++x) {
        auto strong = [&](const Rendered& im) {
          const Eigen::Vector3i p = im.at(Eigen::Vector3d(x, y, 0));
          return p[a] > 150 && p[(a + 1) % 3] < 100 && p[(a + 2) % 3] < 100;
        };
        if (strong(r)) sum += Eigen::Vector2d(x, y) - centre, ++n;
        n_plain += strong(plain);
      }
    EXPECT_EQ(n_plain, 0) << "axis " << a;
    ASSERT_GT(n, 10) << "axis " << a;
    EXPECT_GT((sum / n).normalized().dot(dir), 0.9) << "axis " << a;
  }
}

// An object made see-through is blended over what is behind it, a hidden one is not drawn, and
// a click passes through both.
TEST(GlRenderer, DrawsAnObjectSeeThroughOrNotAtAll) {
  const scene::Scene s = scene::loadScene(test::sourcePath("scenes/chairs.yaml"));
  Eigen::AlignedBox3d box;
  sceneDrawList(s, s.start_configuration, {}, {}, &box);
  const Camera c = frameBox(box, 320.0 / 240);
  auto list = [&](float alpha) {
    SceneContent content;
    content.object_alpha = {alpha};
    return sceneDrawList(s, s.start_configuration, content, {});
  };
  Rendered r;
  std::optional<Eigen::Vector3d> px;  // a pixel where a click picks the chairs
  for (int y = 20; y < r.h && !px; y += 8)
    for (int x = 20; x < r.w && !px; x += 8)
      if (auto hit = pickMesh(list(1), rayThrough(c, x, y, r.w, r.h)); hit && hit->pick == 0)
        px = Eigen::Vector3d(x, y, 0);
  ASSERT_TRUE(px);
  OsmesaContext context;
  GlRenderer renderer(context.procAddress());
  Eigen::Vector3i seen[3];
  const float alphas[3] = {1, 0.3f, 0};
  for (int k = 0; k < 3; ++k) {
    r.rgba = renderer.image(list(alphas[k]), c, r.w, r.h, 1);
    seen[k] = r.at(*px);
    const auto hit = pickMesh(list(alphas[k]), rayThrough(c, px->x(), px->y(), r.w, r.h));
    EXPECT_EQ(hit && hit->pick == 0, k == 0) << "alpha " << alphas[k];
  }
  EXPECT_GT((seen[0] - seen[2]).cwiseAbs().maxCoeff(), 30);  // the chair, then the floor
  // See-through: most of the way from the chair's colour to the floor's.
  EXPECT_LT((seen[1] - seen[2]).cwiseAbs().maxCoeff(), (seen[0] - seen[2]).cwiseAbs().maxCoeff());
  EXPECT_GT((seen[1] - seen[0]).cwiseAbs().maxCoeff(), 15);
}

TEST(Camera, ZoomTowardAPointKeepsItOnItsPixel) {
  Camera c;
  const Eigen::Vector3d p(0.7, 0.4, 0.2);
  const Eigen::Vector3d before = c.project(p, 640, 480);
  const double dist = (c.eye - c.target).norm();
  zoomToward(c, 0.8, p);
  EXPECT_NEAR((c.eye - c.target).norm(), 0.8 * dist, 1e-9);
  EXPECT_LT((c.project(p, 640, 480) - before).head<2>().norm(), 1e-6);
  zoomToward(c, 1e-6, p);  // clamped: the eye stays 0.2 m from its target
  EXPECT_NEAR((c.eye - c.target).norm(), 0.2, 1e-9);
}

// A plan made before an edit (live mode, replanning) is drawn faded: the robot's head and the
// sliding path's line come out nearer the background than in the same frame of a current plan.
TEST(GlRenderer, DrawsAStalePlanFadedTowardTheBackground) {
  const scene::Scene s = scene::loadScene(test::sourcePath("scenes/chairs.yaml"));
  planning::SlidingPath path;
  for (double x : {-1.2, 0.0, 1.2}) path.configurations.push_back(s.robot->halfSittingAt(x, 0, 0));
  planning::computeParameter(*s.robot, path);
  SceneContent content;
  content.path = &path;
  Camera c;
  c.eye = {1.5, -3, 1.2};
  c.target = {-1.2, 0, 0.75};
  OsmesaContext context;
  GlRenderer renderer(context.procAddress());
  Rendered fresh, stale;
  fresh.rgba =
      renderer.image(sceneDrawList(s, s.start_configuration, content, {}), c, fresh.w, fresh.h);
  content.stale = true;
  const DrawList faded = sceneDrawList(s, s.start_configuration, content, {});
  stale.rgba = renderer.image(faded, c, stale.w, stale.h);
  const Eigen::Vector3i bg = (faded.background.head<3>() * 255).array().round().cast<int>();
  model::RobotData d(*s.robot);
  model::forwardKinematics(*s.robot, d, s.start_configuration);
  const Eigen::Vector3d head = d.oMl[s.robot->linkIndex("HEAD_LINK1")].translation();
  const Eigen::Vector3d px = c.project(head, fresh.w, fresh.h);
  const int was = (fresh.at(px) - bg).cwiseAbs().maxCoeff();
  EXPECT_GT(was, 20);
  EXPECT_LT((stale.at(px) - bg).cwiseAbs().maxCoeff(), 0.6 * was);
  // The path's line: its colour in the current plan's frame, none of it in the stale one's.
  const Eigen::Vector3i line = (colors::kPath.head<3>() * 255).array().round().cast<int>();
  auto count = [&](const Rendered& r) {
    int n = 0;
    for (int y = 0; y < r.h; ++y)
      for (int x = 0; x < r.w; ++x)
        n += (r.at(Eigen::Vector3d(x, y, 0)) - line).cwiseAbs().maxCoeff() < 30;
    return n;
  };
  EXPECT_GT(count(fresh), 20);
  EXPECT_EQ(count(stale), 0);
}

// A replay drawn over the plan: where it stands apart it shows in its own orange, blended with
// what is behind it (translucent); where the planned robot stands, the plan shows through.
TEST(GlRenderer, DrawsAReplayTranslucentBesideThePlannedRobot) {
  const scene::Scene s = scene::loadScene(test::sourcePath("scenes/chairs.yaml"));
  const Eigen::VectorXd planned = s.robot->halfSittingAt(-1.2, 0, 0);
  Replay replay;
  replay.t = {0, 1};
  replay.q = {planned, s.robot->halfSittingAt(-1.2, -0.8, 0)};
  replay.cop = {Eigen::Vector2d(-1.2, 0), Eigen::Vector2d(-1.2, -0.8)};
  model::RobotData d(*s.robot);
  model::forwardKinematics(*s.robot, d, planned);
  DrawList list;
  addRobot(list, *s.robot, d);
  addReplay(list, *s.robot, replay, 1.0, Overlays{});
  Camera c;
  c.eye = {1.5, -0.4, 1.0};
  c.target = {-1.2, -0.4, 0.6};
  OsmesaContext context;
  GlRenderer renderer(context.procAddress());
  Rendered r;
  r.rgba = renderer.image(list, c, r.w, r.h);
  const Eigen::Vector3f bg = list.background.head<3>() * 255;
  const Eigen::Vector3f orange = colors::kReplay.head<3>() * 255;
  const Eigen::Vector3d chest(-1.2, -0.8, 1.0);
  const Eigen::Vector3f px = r.at(c.project(chest, r.w, r.h)).cast<float>();
  // Between the background and the replay's colour, by the blend: red above blue.
  EXPECT_GT(px.x() - px.z(), 40) << px.transpose();
  EXPECT_LT((px - orange).norm(), (bg - orange).norm()) << px.transpose();
  EXPECT_GT((px - orange).norm(), 10) << px.transpose();  // not opaque
  // The planned robot, at the replay's first sample, is grey: no orange over it at t = 1.
  const Eigen::Vector3f head =
      r.at(c.project(d.oMl[s.robot->linkIndex("HEAD_LINK1")].translation(), r.w, r.h))
          .cast<float>();
  EXPECT_LT(std::abs(head.x() - head.z()), 30) << head.transpose();
  EXPECT_EQ(replay.at(0.5), 0u);
  EXPECT_EQ(replay.at(7), 1u);
}

}  // namespace
}  // namespace glissade::render

namespace glissade::render {
namespace {

constexpr double kMaxDifferingShare = 0.02;

// Levels of detail on a room of curved furniture (scenes/lounge.yaml, 540k triangles), at the
// app's setting: far fewer triangles, and at most 2 % of the frame's pixels changed.
TEST(GlRenderer, LevelsOfDetailDrawFewerTrianglesAndAlmostTheSameFrame) {
  const scene::Scene s = scene::loadScene(test::sourcePath("scenes/lounge.yaml"));
  Eigen::AlignedBox3d box;
  const DrawList list = sceneDrawList(s, s.start_configuration, {}, Overlays{}, &box);
  const int w = 1280, h = 720;  // the size of the app's view and of headless stills
  const Camera c = namedView("default", box, static_cast<double>(w) / h);
  OsmesaContext context;
  GlRenderer renderer(context.procAddress());
  const std::vector<std::uint8_t> full = renderer.image(list, c, w, h, 1);
  const long full_triangles = renderer.stats().triangles;
  renderer.setLevelOfDetail(kInteractiveLevelOfDetail);
  const std::vector<std::uint8_t> lod = renderer.image(list, c, w, h, 1);
  const long lod_triangles = renderer.stats().triangles;
  EXPECT_GT(full_triangles, 500000);
  EXPECT_LT(lod_triangles, full_triangles / 3);
  int differ = 0, drawn = 0;
  const Eigen::Vector3i bg = (list.background.head<3>() * 255).array().round().cast<int>();
  for (int i = 0; i < w * h; ++i) {
    int d = 0, b = 0;
    for (int k = 0; k < 3; ++k) {
      d = std::max(d, std::abs(int(full[4 * i + k]) - int(lod[4 * i + k])));
      b = std::max(b, std::abs(int(full[4 * i + k]) - bg[k]));
    }
    differ += d > 24;
    drawn += b > 8;
  }
  EXPECT_GT(drawn, w * h / 20);  // the room is in the frame
  EXPECT_LT(differ, kMaxDifferingShare * w * h) << differ << " of " << w * h << " pixels differ";
  std::printf("levels of detail: %ld -> %ld triangles, %d of %d pixels differ by > 24/255\n",
              full_triangles, lod_triangles, differ, w * h);
}

}  // namespace
}  // namespace glissade::render
