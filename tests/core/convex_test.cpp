#include "core/collision/convex.h"

#include <gtest/gtest.h>

#include <random>

#include "collision_fixtures.h"
#include "core/collision/queries.h"
#include "core/model/configuration.h"
#include "core/model/kinematics.h"
#include "core/model/robot_loader.h"

namespace glissade::collision {
namespace {

Eigen::Isometry3d randomPose(std::mt19937_64& rng, double spread) {
  std::uniform_real_distribution<double> u(-1, 1);
  Eigen::Isometry3d m = Eigen::Isometry3d::Identity();
  m.linear() = Eigen::Quaterniond(u(rng), u(rng), u(rng), u(rng)).normalized().toRotationMatrix();
  m.translation() = spread * Eigen::Vector3d(u(rng), u(rng), u(rng));
  return m;
}

model::Geometry box(const Eigen::Vector3d& size) {
  model::Geometry g;
  g.size = size;
  return g;
}

// A tessellated ellipsoid (many vertices, some not on its hull): a convex mesh.
model::Geometry ellipsoid(int rings, int segments) {
  auto mesh = std::make_shared<model::Mesh>();
  for (int i = 0; i <= rings; ++i)
    for (int j = 0; j < segments; ++j) {
      const double u = M_PI * i / rings, v = 2 * M_PI * j / segments;
      mesh->positions.emplace_back(0.2 * std::sin(u) * std::cos(v), 0.1 * std::sin(u) * std::sin(v),
                                   0.3 * std::cos(u));
    }
  for (int i = 0; i < rings; ++i)
    for (int j = 0; j < segments; ++j) {
      const int a = i * segments + j, b = i * segments + (j + 1) % segments;
      mesh->triangles.emplace_back(a, b, b + segments);
      mesh->triangles.emplace_back(a, b + segments, a + segments);
    }
  model::Geometry g;
  g.shape = model::Geometry::Shape::Mesh;
  g.mesh = mesh;
  return g;
}

// The hill-climbing support search on a large hull gives the distances a scan of every vertex
// gives (within GJK's tolerance), at random poses near and far.
TEST(Convex, HillClimbingSupportMatchesTheScan) {
  const auto climbing = convexPieces(ellipsoid(16, 24));
  ASSERT_EQ(climbing.size(), 1u);
  ASSERT_FALSE(climbing[0].neighbours.empty());
  ConvexPiece scanning = climbing[0];
  scanning.neighbours.clear();
  const auto probe = convexPieces(box({0.05, 0.3, 0.02}));
  std::mt19937_64 rng(11);
  int near = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const Eigen::Isometry3d pa = randomPose(rng, 0.1), pb = randomPose(rng, 0.5);
    const double d = convexDistance(climbing[0], pa, probe[0], pb);
    EXPECT_NEAR(d, convexDistance(scanning, pa, probe[0], pb), 2e-5);
    near += d < 0.05;
  }
  EXPECT_GT(near, 10);
}

// Sphere against box: distance from the centre to the box, minus the radius.
TEST(Convex, SphereBoxMatchesTheClosedForm) {
  std::mt19937_64 rng(3);
  model::Geometry s;
  s.shape = model::Geometry::Shape::Sphere;
  s.size = {0.1, 0, 0};
  const auto sp = convexPieces(s);
  const auto bp = convexPieces(box({0.4, 0.2, 0.6}));
  const Eigen::AlignedBox3d local(Eigen::Vector3d(-0.2, -0.1, -0.3),
                                  Eigen::Vector3d(0.2, 0.1, 0.3));
  for (int i = 0; i < 200; ++i) {
    const Eigen::Isometry3d pb = randomPose(rng, 0.2);
    const Eigen::Isometry3d ps = randomPose(rng, 1.0);
    const double exact =
        std::max(0.0, local.exteriorDistance(pb.inverse() * ps.translation()) - 0.1);
    const double d = convexDistance(sp[0], ps, bp[0], pb);
    EXPECT_LE(d, exact + 1e-12);
    EXPECT_GE(d, exact - 2e-5);
  }
}

// The robot's own (tessellated, round) links: GJK lower bounds against FCL's exact BVH distance.
TEST(Convex, LowerBoundsFclOnTheRobotsMeshes) {
  const auto robot = model::loadRobot(test::robotProfile());
  const CollisionModel cm(robot, {});
  model::RobotData rd(*robot);
  CollisionData cd(cm);
  std::mt19937_64 rng(5);
  int compared = 0;
  for (int trial = 0; trial < 5; ++trial) {
    model::forwardKinematics(
        *robot, rd,
        model::randomConfiguration(*robot, rng, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()));
    updatePlacements(cm, rd, cd);
    for (const auto& [a, b] : cm.selfPairs()) {
      ASSERT_TRUE(cm.geometries()[a].convex);
      const double gjk = selfDistance(cm, cd, a, b);
      // FCL on the same meshes: the hull can only be closer.
      const double fcl = fclSelfDistance(cd, a, b);
      if (fcl <= 0) {
        EXPECT_LE(gjk, 1e-9);
        continue;
      }
      ++compared;
      EXPECT_LE(gjk, fcl + 1e-9);
      EXPECT_GE(gjk, fcl - 0.01) << robot->links[cm.geometries()[a].link].name << " "
                                 << robot->links[cm.geometries()[b].link].name;
    }
  }
  EXPECT_GT(compared, 100);
}

double piecesDistance(const std::vector<ConvexPiece>& pieces, const ConvexPiece& probe,
                      const Eigen::Vector3d& at) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translation() = at;
  double best = std::numeric_limits<double>::infinity();
  for (const auto& p : pieces)
    best = std::min(best, convexDistance(probe, pose, p, Eigen::Isometry3d::Identity()));
  return best;
}

TEST(Convex, NonConvexComponentsSplitIntoTriangles) {
  const std::string dir = test::tempDir("convex");
  // Two boxes in one mesh are two convex pieces; an L made of one connected surface is not
  // convex and becomes its triangles, so a box in the L's notch keeps its true distance.
  const std::string two = test::writeFile(dir + "/two.obj", test::boxObj({0.1, 0.1, 0.1}) + "\n");
  model::Geometry g;
  g.shape = model::Geometry::Shape::Mesh;
  g.mesh = model::loadMesh(two);
  const auto pieces = convexPieces(g);
  ASSERT_EQ(pieces.size(), 1u);
  EXPECT_TRUE(pieces[0].exact);
  const std::string l =
      test::writeFile(dir + "/l.obj",
                      "v 0 0 0\nv 2 0 0\nv 2 1 0\nv 1 1 0\nv 1 2 0\nv 0 2 0\n"
                      "v 0 0 1\nv 2 0 1\nv 2 1 1\nv 1 1 1\nv 1 2 1\nv 0 2 1\n"
                      "f 1 3 2\nf 1 4 3\nf 1 6 4\nf 4 6 5\n"
                      "f 7 8 9\nf 7 9 10\nf 7 10 12\nf 10 11 12\n"
                      "f 1 2 8\nf 1 8 7\nf 2 3 9\nf 2 9 8\nf 3 4 10\nf 3 10 9\n"
                      "f 4 5 11\nf 4 11 10\nf 5 6 12\nf 5 12 11\nf 6 1 7\nf 6 7 12\n");
  g.mesh = model::loadMesh(l);
  const auto lp = convexPieces(g);
  ASSERT_EQ(lp.size(), 20u);
  for (const auto& p : lp) EXPECT_TRUE(p.exact);
  const auto probe = convexPieces(box({0.2, 0.2, 0.2}));
  EXPECT_NEAR(piecesDistance(lp, probe[0], {1.5, 1.5, 0.5}), 0.4, 1e-5);
}

// A wall's face around a doorway is flat but not convex: its hull would close the doorway.
// As STL files come: every triangle with its own three vertices, and the copies of a corner a
// few 1e-8 m apart (float rounding in the exporter). They are welded: one exact convex piece.
TEST(Convex, NearDuplicateVerticesOfASoupAreWelded) {
  auto m = std::make_shared<model::Mesh>();
  const int f[12][3] = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                        {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<float> jitter(-2e-8f, 2e-8f);
  for (const auto& t : f) {
    for (int k = 0; k < 3; ++k) {
      const int c = t[k];
      m->positions.emplace_back((c & 1 ? 0.1f : -0.1f) + jitter(rng),
                                (c & 2 ? 0.1f : -0.1f) + jitter(rng),
                                (c & 4 ? 0.1f : -0.1f) + jitter(rng));
    }
    const int base = static_cast<int>(m->positions.size()) - 3;
    m->triangles.emplace_back(base, base + 1, base + 2);
  }
  model::Geometry g;
  g.shape = model::Geometry::Shape::Mesh;
  g.mesh = m;
  const auto pieces = convexPieces(g);
  ASSERT_EQ(pieces.size(), 1u);
  EXPECT_TRUE(pieces[0].exact);
  EXPECT_EQ(pieces[0].vertices.size(), 8u);
}

TEST(Convex, FlatFaceAroundADoorwayIsNotConvex) {
  model::Geometry g;
  g.shape = model::Geometry::Shape::Mesh;
  g.mesh = model::loadMesh(test::sourcePath("scenes/apartment/inner_wall.obj"));
  const auto pieces = convexPieces(g);
  const auto probe = convexPieces(box({0.2, 0.2, 0.2}));
  // The doorway is 0.9 m wide (|y| < 0.45) and 2 m high; the wall is 0.1 m thick along x.
  EXPECT_NEAR(piecesDistance(pieces, probe[0], {0, 0, 1}), 0.35, 1e-5);
  EXPECT_NEAR(piecesDistance(pieces, probe[0], {0.3, 0, 1}), std::hypot(0.15, 0.35), 1e-5);
}

}  // namespace
}  // namespace glissade::collision
