// SRDF text through loadSrdf and through loadRobot, which applies its group state and disabled
// pairs to the shipped robot.
#include <fstream>

#include "core/model/robot_loader.h"
#include "core/model/srdf.h"
#include "fuzz_checks.h"

using namespace glissade;

FUZZ_KEEP_SHIPPED_ROBOT_LOADED

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const std::string profile = [] {
    std::string text = fuzz::readSource("resources/robots/hrp2c/hrp2c.yaml");
    text.replace(text.find("srdf/hrp2c.srdf"), 15, "fuzz_input.srdf");
    const std::string p = (fuzz::scratch() / "robot/fuzz_srdf_profile.yaml").string();
    std::ofstream(p) << text;
    return p;
  }();
  const std::string path = fuzz::writeInput(data, size, "robot/fuzz_input.srdf");
  fuzz::expectLoadOrLoadError([&] { model::loadSrdf(path); });
  fuzz::expectLoadOrLoadError([&] { fuzz::checkModel(*model::loadRobot(profile)); });
  return 0;
}
