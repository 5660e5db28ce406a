// sliding_path.csv through readSlidingPathCsv for the shipped robot.
#include "core/planning/sliding_path.h"
#include "fuzz_checks.h"

using namespace glissade;

FUZZ_KEEP_SHIPPED_ROBOT_LOADED

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const model::RobotModelPtr& robot = fuzz::keptRobot();
  const std::string path = fuzz::writeInput(data, size, "sliding_path.csv");
  fuzz::expectLoadOrLoadError([&] {
    const planning::SlidingPath p = planning::readSlidingPathCsv(*robot, path);
    for (const auto& q : p.configurations) fuzz::requireFinite(q, "configuration");
    for (double s : p.s) fuzz::requireFinite(s, "path parameter");
  });
  return 0;
}
