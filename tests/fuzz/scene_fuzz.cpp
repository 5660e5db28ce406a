// Scene YAML through loadScene (robot profile, environment URDFs and meshes it names) and the
// collision model built from it.
#include "core/collision/collision_model.h"
#include "core/scene/scene.h"
#include "fuzz_checks.h"

using namespace glissade;

// Held for the process, as an app holds what it loaded: meshes are read once, not per input.
// Loaded before fuzzing starts, so that the time is not charged to the first input.
extern "C" int LLVMFuzzerInitialize(int*, char***) {
  static std::vector<scene::Scene> shipped;
  for (const char* n : {"chairs", "cluttered", "apartment"})
    shipped.push_back(scene::loadScene((fuzz::sourceDir() / "scenes" / n).string() + ".yaml"));
  fuzz::scratch();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path = fuzz::writeInput(data, size, "scenes/fuzz_input.yaml");
  fuzz::expectLoadOrLoadError([&] {
    const scene::Scene s = scene::loadScene(path);
    fuzz::checkModel(*s.robot);
    for (const auto& o : s.obstacles) {
      fuzz::requireFinite(o.pose.matrix(), "obstacle " + o.name + " pose");
      fuzz::checkGeometry(o.geometry, "obstacle " + o.name);
    }
    fuzz::requireFinite(s.start_configuration, "start configuration");
    if (s.goal.kind == scene::Goal::Kind::kConfiguration)
      fuzz::requireFinite(s.goal.configuration, "goal configuration");
    fuzz::requireFinite(s.goal.position, "goal position");
    const auto& p = s.planner;
    if (!(p.timeout > 0) || !(p.margin > 0) || !(p.clearance >= 0) ||
        !(p.bounds_lo.array() < p.bounds_hi.array()).all() || !(p.yaw_lo <= p.yaw_hi))
      fuzz::finding("impossible planner parameters accepted", path);
    const auto& w = s.walk;
    if (!(w.single_support > 0) || !(w.double_support > 0) || !(w.step_height > 0) || !(w.dt > 0) ||
        !(w.preview > 0) ||
        !std::isfinite(w.single_support + w.double_support + w.step_height + w.dt + w.preview))
      fuzz::finding("impossible walk parameters accepted", path);
    const collision::CollisionModel cm(s.robot, s.obstacles);
  });
  return 0;
}
