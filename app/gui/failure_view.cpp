#include "app/gui/failure_view.h"

#include <algorithm>
#include <regex>

#include "core/model/configuration.h"

namespace glissade::gui {

std::vector<std::string> obstaclesNamedIn(const std::string& message, const scene::Scene& scene) {
  std::vector<std::string> found;
  static const std::regex pair(R"(([\w./-]+) - ([\w./-]+))");
  for (std::sregex_iterator it(message.begin(), message.end(), pair), end; it != end; ++it) {
    const std::string name = (*it)[2];
    const bool known = std::any_of(scene.obstacles.begin(), scene.obstacles.end(),
                                   [&](const auto& o) { return o.name == name; });
    if (known && std::find(found.begin(), found.end(), name) == found.end()) found.push_back(name);
  }
  return found;
}

FailureView failureView(const PlanOutcome& out) {
  FailureView v;
  if (out.ok() || out.cancelled()) return v;
  const scene::Scene& s = out.scene;
  const bool stage2 = out.walk.has_value();
  const std::string& message = stage2 ? out.walk->message : out.sliding.message;
  v.obstacles = obstaclesNamedIn(message, s);
  if (!stage2 && out.sliding.status == planning::Status::kInvalidStart)
    v.q = s.start_configuration;
  else if (!stage2 && out.sliding.status == planning::Status::kInvalidGoal &&
           s.goal.kind == scene::Goal::Kind::kBase)
    v.q = model::withBasePose(s.start_configuration, s.goal.base.x, s.goal.base.y, s.goal.base.yaw);
  v.banner = "Plan failed: " + out.summary();
  if (v.q || !v.obstacles.empty())
    v.banner += v.q ? "\n(in red: the robot where it collides, and what it hits)"
                    : "\n(in red: what it collides with)";
  return v;
}

}  // namespace glissade::gui
