// Convex proxies of robot collision meshes (core/model/collision_proxy.h): hulls and
// decompositions contain their mesh, tight meshes are kept, and non-convex ones get tighter.
#include <gtest/gtest.h>

#include "core/model/collision_proxy.h"
#include "core/model/convex_hull.h"
#include "core/model/errors.h"
#include "core/model/mesh_parts.h"
#include "core/model/robot_loader.h"
#include "test_util.h"

namespace glissade::model {
namespace {

using Eigen::Vector3d;

// Outward facet planes of a hull piece (its triangles), in the piece's mesh coordinates.
bool insidePiece(const Mesh& piece, const Vector3d& x, double tol) {
  for (const auto& t : piece.triangles) {
    const Vector3d a = piece.positions[t[0]].cast<double>();
    const Vector3d n =
        (piece.positions[t[1]].cast<double>() - a).cross(piece.positions[t[2]].cast<double>() - a);
    if (n.norm() < 1e-14) continue;
    if (n.normalized().dot(x - a) > tol) return false;
  }
  return true;
}

// Every vertex, edge midpoint and centroid of the mesh's triangles lies in some piece.
void expectContained(const Geometry& g, const Geometry& proxy) {
  const double tol = 1e-5;  // the pieces are stored as floats
  int checked = 0;
  for (const auto& t : g.mesh->triangles) {
    Vector3d p[3];
    for (int k = 0; k < 3; ++k) p[k] = g.mesh->positions[t[k]].cast<double>().cwiseProduct(g.scale);
    for (const Vector3d& x : {p[0], p[1], p[2], Vector3d(0.5 * (p[0] + p[1])),
                              Vector3d(0.5 * (p[1] + p[2])), Vector3d((p[0] + p[1] + p[2]) / 3)}) {
      bool in = false;
      for (const auto& piece : proxy.pieces) in = in || insidePiece(*piece, x, tol);
      ASSERT_TRUE(in) << g.uri << ": point (" << x.transpose() << ") outside every piece";
      ++checked;
    }
  }
  EXPECT_GT(checked, 0);
}

std::vector<Geometry> meshCollisions(const RobotModel& m, const std::string& link) {
  return m.links[m.linkIndex(link)].urdf_collisions;
}

TEST(ConvexHull, OfACubeHasItsVolumeAndOfAFlatSetContainsIt) {
  std::vector<Vector3d> cube;
  for (int i = 0; i < 8; ++i) cube.emplace_back(i & 1, (i >> 1) & 1, (i >> 2) & 1);
  cube.emplace_back(0.5, 0.5, 0.5);  // inside: not a hull vertex
  const ConvexHull h = convexHull(cube);
  EXPECT_NEAR(h.volume, 1.0, 1e-9);
  EXPECT_EQ(h.vertices.size(), 8u);
  EXPECT_EQ(h.triangles.size(), 12u);
  // Outward winding: the centre is behind every face.
  for (const auto& t : h.triangles) {
    const Vector3d n =
        (h.vertices[t[1]] - h.vertices[t[0]]).cross(h.vertices[t[2]] - h.vertices[t[0]]);
    EXPECT_LT(n.dot(Vector3d(0.5, 0.5, 0.5) - h.vertices[t[0]]), 0);
  }
  const std::vector<Vector3d> square = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}};
  const ConvexHull flat = convexHull(square);
  EXPECT_GT(flat.volume, 0);
  EXPECT_LT(flat.volume, 1e-3);
  EXPECT_EQ(flat.vertices.size(), 8u);  // thickened each side of the plane
}

class OspreyProxies : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    robot_ = loadRobot(test::sourcePath("resources/robots/osprey/osprey.yaml"));
  }
  static void TearDownTestSuite() { robot_.reset(); }
  static RobotModelPtr robot_;
};
RobotModelPtr OspreyProxies::robot_;

TEST_F(OspreyProxies, DecompositionsAndHullsContainTheirMeshes) {
  for (const char* link : {"pelvis", "torso", "head", "l_hand", "l_shin", "l_thigh", "l_foot"})
    for (const auto& g : meshCollisions(*robot_, link))
      for (auto mode : {CollisionGeometry::Hull, CollisionGeometry::Decomposition}) {
        SCOPED_TRACE(std::string(link) + " " + collisionGeometryName(mode));
        const Geometry proxy = collisionProxy(g, mode);
        if (proxy.mesh == g.mesh) continue;  // convex: kept
        ASSERT_FALSE(proxy.pieces.empty());
        expectContained(g, proxy);
      }
}

TEST_F(OspreyProxies, NonConvexMeshesAreDecomposedAndConvexOnesKept) {
  int decomposed = 0, kept = 0;
  for (const auto& s : robot_->collision_proxies) {
    const std::string& link = robot_->links[s.link].name;
    if (s.convex) {
      ++kept;
      continue;
    }
    EXPECT_GE(s.pieces, 1) << link;
    EXPECT_LE(s.pieces, kMaxPieces) << link;
    // Pieces contain the mesh, so they hold at least its volume (the grid estimate of an open
    // shell's volume is rough: 10 % slack).
    EXPECT_GT(s.pieces_volume, 0.9 * s.mesh_volume) << link;
    if (s.pieces > 1) ++decomposed;
  }
  EXPECT_GT(kept, 10);
  EXPECT_GE(decomposed, 3);  // the U-shaped pelvis and both claws
  // The pelvis's U: a few pieces much tighter than its single hull.
  const Geometry pelvis = meshCollisions(*robot_, "pelvis").at(0);
  CollisionProxySummary hull, pieces;
  collisionProxy(pelvis, CollisionGeometry::Hull, &hull);
  collisionProxy(pelvis, CollisionGeometry::Decomposition, &pieces);
  EXPECT_GT(hull.pieces_volume / hull.mesh_volume, kHullRatio);
  EXPECT_GT(pieces.pieces, 1);
  EXPECT_LT(pieces.pieces_volume, 0.8 * hull.pieces_volume);
  // What the checks use: one geometry holding the pieces, each one convex mesh.
  const auto& used = robot_->links[robot_->linkIndex("pelvis")].collisions;
  ASSERT_EQ(used.size(), 1u);
  ASSERT_EQ(static_cast<int>(used[0].pieces.size()), pieces.pieces);
  for (const auto& piece : used[0].pieces) {
    const std::vector<MeshPart> parts = meshParts(*piece, Vector3d::Ones());
    ASSERT_EQ(parts.size(), 1u);
    EXPECT_TRUE(isConvex(parts[0]));
  }
}

TEST(CollisionProxies, ShippedRobotsConvexMeshesAreKeptAsWritten) {
  const RobotModelPtr m = loadRobot(test::robotProfile());
  ASSERT_FALSE(m->collision_proxies.empty());
  for (const auto& link : m->links) {
    ASSERT_EQ(link.collisions.size(), link.urdf_collisions.size()) << link.name;
    for (size_t g = 0; g < link.collisions.size(); ++g)
      EXPECT_EQ(link.collisions[g].mesh, link.urdf_collisions[g].mesh) << link.name;
  }
}

TEST(CollisionProxies, ExactKeepsTheMeshesAndABadValueNamesTheKey) {
  const std::string dir = test::tempDir("proxy_profile");
  const std::string src = test::sourcePath("resources/robots/osprey/osprey.yaml");
  std::ifstream in(src);
  std::stringstream text;
  text << in.rdbuf();
  auto write = [&](const std::string& value) {
    std::string t = text.str();
    const std::string urdf = "urdf: urdf/osprey.urdf";
    t.replace(t.find(urdf), urdf.size(),
              "urdf: " + test::sourcePath("resources/robots/osprey/urdf/osprey.urdf"));
    const std::string pkg = "osprey_description: .";
    t.replace(t.find(pkg), pkg.size(),
              "osprey_description: " + test::sourcePath("resources/robots/osprey"));
    return test::writeFile(dir + "/p.yaml", t + "collision_geometry: " + value + "\n");
  };
  const RobotModelPtr exact = loadRobot(write("exact"));
  EXPECT_EQ(exact->collision_geometry, CollisionGeometry::Exact);
  EXPECT_TRUE(exact->collision_proxies.empty());
  const int pelvis = exact->linkIndex("pelvis");
  ASSERT_EQ(exact->links[pelvis].collisions.size(), 1u);
  EXPECT_EQ(exact->links[pelvis].collisions[0].mesh->triangles.size(), 504u);
  try {
    loadRobot(write("convex"));
    FAIL() << "expected a LoadError";
  } catch (const LoadError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("p.yaml"), std::string::npos) << what;
    EXPECT_NE(what.find("collision_geometry"), std::string::npos) << what;
    EXPECT_NE(what.find("exact, hull or decomposition"), std::string::npos) << what;
  }
}

}  // namespace
}  // namespace glissade::model
