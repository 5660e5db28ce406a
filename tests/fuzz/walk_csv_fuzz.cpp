// walk.csv through readWalkCsv for the shipped robot.
#include "core/walk/walk_csv.h"
#include "fuzz_checks.h"

using namespace glissade;

FUZZ_KEEP_SHIPPED_ROBOT_LOADED

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const model::RobotModelPtr& robot = fuzz::keptRobot();
  const std::string path = fuzz::writeInput(data, size, "walk.csv");
  fuzz::expectLoadOrLoadError([&] {
    const walk::WalkTrajectory w = walk::readWalkCsv(*robot, path);
    fuzz::requireFinite(w.dt, "dt");
    if (!(w.dt > 0) && w.samples.size() > 1) fuzz::finding("non-positive dt accepted", path);
    for (const auto& s : w.samples) {
      fuzz::requireFinite(s.q, "configuration");
      fuzz::requireFinite(s.t, "time");
      fuzz::requireFinite(s.com, "com");
      fuzz::requireFinite(s.zmp, "zmp");
    }
  });
  return 0;
}
