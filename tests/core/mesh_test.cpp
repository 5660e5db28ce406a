#include "core/model/mesh.h"

#include <gtest/gtest.h>

#include "core/model/errors.h"
#include "test_util.h"

namespace glissade::model {
namespace {

// A 2 x 1 x 4 box (units of the file) as COLLADA, with the given unit and up axis.
std::string colladaBox(double meter, const std::string& up) {
  return R"(<?xml version="1.0" encoding="utf-8"?>
<COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1">
  <asset><unit name="u" meter=")" +
         std::to_string(meter) + R"("/><up_axis>)" + up + R"(</up_axis></asset>
  <library_geometries><geometry id="box"><mesh>
    <source id="p"><float_array id="pa" count="24">-1 -0.5 0 1 -0.5 0 1 0.5 0 -1 0.5 0 -1 -0.5 4 1 -0.5 4 1 0.5 4 -1 0.5 4</float_array>
      <technique_common><accessor source="#pa" count="8" stride="3"><param name="X" type="float"/><param name="Y" type="float"/><param name="Z" type="float"/></accessor></technique_common></source>
    <vertices id="v"><input semantic="POSITION" source="#p"/></vertices>
    <triangles count="12"><input semantic="VERTEX" source="#v" offset="0"/>
      <p>0 2 1 0 3 2 4 5 6 4 6 7 0 1 5 0 5 4 1 2 6 1 6 5 2 3 7 2 7 6 3 0 4 3 4 7</p></triangles>
  </mesh></geometry></library_geometries>
  <library_visual_scenes><visual_scene id="s"><node id="n"><instance_geometry url="#box"/></node></visual_scene></library_visual_scenes>
  <scene><instance_visual_scene url="#s"/></scene>
</COLLADA>)";
}

TEST(Mesh, ColladaZUpKeepsZUpAndHonoursUnits) {
  const std::string dir = test::tempDir("mesh");
  const auto m = loadMesh(test::writeFile(dir + "/box.dae", colladaBox(0.01, "Z_UP")));
  // 4 cm tall along z (centimetre units, Z_UP kept as in ROS tools).
  EXPECT_NEAR(m->upper().z() - m->lower().z(), 0.04, 1e-6);
  EXPECT_NEAR(m->upper().x() - m->lower().x(), 0.02, 1e-6);
  EXPECT_EQ(m->triangles.size(), 12u);
}

TEST(Mesh, ObjAndStlLoadWithNormals) {
  const std::string dir = test::tempDir("mesh_obj");
  const auto obj =
      loadMesh(test::writeFile(dir + "/t.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"));
  ASSERT_EQ(obj->triangles.size(), 1u);
  EXPECT_NEAR(std::abs(obj->normals[0].z()), 1.0, 1e-6);
  const auto stl = loadMesh(test::writeFile(
      dir + "/t.stl",
      "solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 2 0 0\nvertex 0 2 0\nendloop\n"
      "endfacet\nendsolid t\n"));
  EXPECT_NEAR(stl->upper().x(), 2.0, 1e-6);
}

TEST(Mesh, GarbageAndMissingFilesGiveClearErrors) {
  const std::string dir = test::tempDir("mesh_bad");
  try {
    loadMesh(test::writeFile(dir + "/junk.obj", "this is not\x01 a mesh\n"));
    FAIL() << "expected a LoadError";
  } catch (const LoadError& e) {
    EXPECT_NE(std::string(e.what()).find("junk.obj"), std::string::npos);
  }
  EXPECT_THROW(loadMesh(dir + "/absent.stl"), LoadError);
}

std::string meshError(const std::string& path) {
  try {
    loadMesh(path);
  } catch (const LoadError& e) {
    return e.what();
  }
  return "no error";
}

// A vertex that is not a point (NaN, or beyond any room) is named with its file and index.
TEST(Mesh, NonFiniteVerticesAreRefused) {
  const std::string dir = test::tempDir("mesh_nan");
  const std::string e =
      meshError(test::writeFile(dir + "/nan.obj", "v 0 0 0\nv nan 0 0\nv 0 1 0\nf 1 2 3\n"));
  EXPECT_NE(e.find("nan.obj: vertex 1"), std::string::npos) << e;
  EXPECT_NE(e.find("expected finite coordinates"), std::string::npos) << e;
  EXPECT_NE(meshError(test::writeFile(dir + "/far.obj", "v 0 0 0\nv 1e30 0 0\nv 0 1 0\nf 1 2 3\n"))
                .find("within 1e6 m"),
            std::string::npos);
}

// assimp's PLY reader loops forever on some broken headers: they are refused before it runs.
TEST(Mesh, MalformedPlyHeaderIsRefusedNotHung) {
  const std::string dir = test::tempDir("mesh_ply");
  const std::string body = "3 0 1 2\n";
  const std::string good =
      "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
      "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n"
      "0 0 0\n1 0 0\n0 1 0\n" +
      body;
  EXPECT_EQ(meshError(test::writeFile(dir + "/good.ply", good)), "no error");
  std::string bad = good;
  bad.replace(bad.find("property float z"), 16, "property flato z");
  const std::string e = meshError(test::writeFile(dir + "/bad.ply", bad));
  EXPECT_NE(e.find("bad.ply:6:"), std::string::npos) << e;
  EXPECT_NE(e.find("not a valid PLY header"), std::string::npos) << e;
}

TEST(Mesh, CacheSharesOneInstance) {
  const std::string dir = test::tempDir("mesh_cache");
  const std::string p = test::writeFile(dir + "/t.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  EXPECT_EQ(loadMeshCached(p).get(), loadMeshCached(p).get());
}

}  // namespace
}  // namespace glissade::model
