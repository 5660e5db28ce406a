// Mesh files through assimp (loadMesh: OBJ, STL, DAE or PLY, chosen by the input's first byte),
// then our convex-piece and BVH building (as an obstacle of the collision model) and a distance
// query against a small box robot, which runs GJK on those pieces.
#include "core/collision/collision_model.h"
#include "core/collision/queries.h"
#include "core/model/configuration.h"
#include "core/model/kinematics.h"
#include "core/model/mesh.h"
#include "core/model/urdf_loader.h"
#include "fuzz_checks.h"

using namespace glissade;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const model::RobotModelPtr robot = std::make_shared<model::RobotModel>(model::parseUrdf(
      "<robot name='box'><link name='a'><collision><origin xyz='0.3 0.2 0.1'/><geometry>"
      "<box size='0.1 0.2 0.3'/></geometry></collision></link></robot>",
      "box.urdf", model::ResourceLocator("."), /*free_flyer=*/true));
  if (size < 1) return 0;
  static const char* const kExtensions[] = {"obj", "stl", "dae", "ply"};
  const std::string path =
      fuzz::writeInput(data + 1, size - 1, std::string("fuzz_input.") + kExtensions[data[0] % 4]);
  fuzz::expectLoadOrLoadError([&] {
    model::Geometry g;
    g.shape = model::Geometry::Shape::Mesh;
    g.mesh = model::loadMesh(path);
    fuzz::checkMesh(*g.mesh, path);
    const collision::CollisionModel cm(robot, {{"mesh", g, Eigen::Isometry3d::Identity()}});
    model::RobotData d(*robot);
    model::forwardKinematics(*robot, d, model::neutral(*robot));
    collision::CollisionData cd(cm);
    collision::updatePlacements(cm, d, cd);
    const double dist = collision::minimumDistance(cm, cd, false).distance;
    if (std::isnan(dist)) fuzz::finding("NaN distance", path);
  });
  return 0;
}
