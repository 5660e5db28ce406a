// URDF text through our model building (urdfdom, then links, joints, limits, inertias and the
// meshes it names, resolved beside the shipped robot), forward kinematics and the robot's
// collision model (convex pieces, BVHs).
#include "core/collision/collision_model.h"
#include "core/model/configuration.h"
#include "core/model/kinematics.h"
#include "core/model/robot_loader.h"
#include "core/model/urdf_loader.h"
#include "fuzz_checks.h"

using namespace glissade;

FUZZ_KEEP_SHIPPED_ROBOT_LOADED

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string xml(reinterpret_cast<const char*>(data), size);
  const std::string dir = (fuzz::scratch() / "robot/urdf").string();
  const model::ResourceLocator locator(dir, {{"hrp2c", (fuzz::scratch() / "robot").string()}});
  fuzz::expectLoadOrLoadError([&] {
    auto m = std::make_shared<model::RobotModel>(
        model::parseUrdf(xml, dir + "/fuzz_input.urdf", locator, /*free_flyer=*/true));
    fuzz::checkModel(*m);
    model::RobotData d(*m);
    model::forwardKinematics(*m, d, model::neutral(*m));
    fuzz::requireFinite(model::centerOfMass(*m, d), "centre of mass");
    const collision::CollisionModel cm(m, {});
  });
  return 0;
}
