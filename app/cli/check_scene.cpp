// glissade-cli check-scene: loads a scene and checks its start and goal.
#include <iostream>

#include "app/cli/cli_util.h"
#include "app/cli/commands.h"
#include "core/collision/queries.h"
#include "core/model/configuration.h"
#include "core/model/kinematics.h"
#include "core/scene/scene.h"

namespace glissade::cli {

namespace {

struct Check {
  bool valid = true;
  std::vector<collision::Contact> contacts;
  collision::Contact closest;
  std::string message;
};

Check checkConfiguration(const collision::CollisionModel& cm, const Eigen::VectorXd& q) {
  const model::RobotModel& robot = cm.robot();
  model::RobotData data(robot);
  collision::CollisionData cdata(cm);
  model::forwardKinematics(robot, data, q);
  collision::updatePlacements(cm, data, cdata);
  Check c;
  collision::inCollision(cm, cdata, &c.contacts);
  c.closest = collision::minimumDistance(cm, cdata);
  if (!c.contacts.empty()) {
    c.valid = false;
    c.message = "in collision: " + c.contacts[0].first + " vs " + c.contacts[0].second;
  } else if (!model::withinLimits(robot, q, 1e-6)) {
    c.valid = false;
    c.message = "outside joint limits";
  }
  return c;
}

nlohmann::json contactsJson(const std::vector<collision::Contact>& contacts) {
  auto j = nlohmann::json::array();
  for (const auto& c : contacts) j.push_back({c.first, c.second});
  return j;
}

int run(const std::string& path, bool json, const std::string& out) {
  const double t0 = now();
  const scene::Scene s = scene::loadScene(path);
  const collision::CollisionModel cm(s.robot, s.obstacles);
  const double load_seconds = now() - t0;
  const Check start = checkConfiguration(cm, s.start_configuration);
  Check goal;
  std::string goal_kind;
  switch (s.goal.kind) {
    case scene::Goal::Kind::kBase:
      goal_kind = "base";
      goal = checkConfiguration(
          cm, s.robot->halfSittingAt(s.goal.base.x, s.goal.base.y, s.goal.base.yaw));
      break;
    case scene::Goal::Kind::kConfiguration:
      goal_kind = "configuration";
      goal = checkConfiguration(cm, s.goal.configuration);
      break;
    case scene::Goal::Kind::kHand: {
      // The hand goal's configurations come from stage 1; here the target must be in free space.
      goal_kind = "hand";
      const double clearance = collision::pointClearance(cm, s.goal.position);
      goal.valid = clearance > 0;
      goal.message = "hand target touches an obstacle";
      break;
    }
  }
  nlohmann::json j;
  j["scene"] = s.name;
  j["robot"] = s.robot->name;
  j["objects"] = s.obstacles.size();
  j["triangles"] = cm.obstacleTriangles();
  j["start_valid"] = start.valid;
  j["start_collisions"] = contactsJson(start.contacts);
  j["start_clearance"] = start.closest.distance;
  j["start_closest"] = {start.closest.first, start.closest.second};
  j["goal_kind"] = goal_kind;
  j["goal_valid"] = goal.valid;
  j["goal_collisions"] = contactsJson(goal.contacts);
  j["load_seconds"] = load_seconds;
  j["steppable"] = nlohmann::json::array();
  for (const auto& o : s.obstacles)
    if (o.steppable) j["steppable"].push_back(o.name);
  if (!out.empty()) writeFileAtomic(out, j.dump(2) + "\n");
  if (json) {
    printJson(j);
  } else {
    std::cout << "scene " << s.name << " (robot " << s.robot->name << "): " << s.obstacles.size()
              << " objects, " << cm.obstacleTriangles() << " triangles, loaded in " << load_seconds
              << " s\n"
              << "start: " << (start.valid ? "valid" : start.message) << ", clearance "
              << start.closest.distance << " m (" << start.closest.first << " to "
              << start.closest.second << ")\n"
              << "goal (" << goal_kind << "): " << (goal.valid ? "valid" : goal.message) << "\n";
    if (!j["steppable"].empty())
      std::cout << "stepped over (up to " << s.step_over.height
                << " m high): " << j["steppable"].size() << " objects, "
                << j["steppable"].front().get<std::string>()
                << (j["steppable"].size() > 1 ? ", ..." : "") << "\n";
  }
  if (!start.valid) {
    std::cerr << "glissade-cli: " << path << ": start " << start.message << "\n";
    return 1;
  }
  if (!goal.valid) {
    std::cerr << "glissade-cli: " << path << ": goal " << goal.message << "\n";
    return 1;
  }
  return 0;
}

}  // namespace

Command addCheckScene(CLI::App& app) {
  auto* sub = app.add_subcommand("check-scene", "Load a scene and check its start and goal");
  auto path = std::make_shared<std::string>();
  auto json = std::make_shared<bool>(false);
  auto out = std::make_shared<std::string>();
  sub->add_option("scene", *path, "Scene file (YAML)")->required()->check(CLI::ExistingFile);
  sub->add_flag("--json", *json, "Print JSON");
  sub->add_option("--out", *out, "Also write the JSON report to this file (atomically)")
      ->check(outputFile());
  return {sub, [=] { return run(*path, *json, *out); }};
}

}  // namespace glissade::cli
