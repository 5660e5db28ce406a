// Robot profile YAML through loadRobot, beside the shipped robot's URDF, SRDF and meshes.
#include "core/model/robot_loader.h"
#include "fuzz_checks.h"

using namespace glissade;

FUZZ_KEEP_SHIPPED_ROBOT_LOADED

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path = fuzz::writeInput(data, size, "robot/fuzz_input.yaml");
  fuzz::expectLoadOrLoadError([&] { fuzz::checkModel(*model::loadRobot(path)); });
  return 0;
}
