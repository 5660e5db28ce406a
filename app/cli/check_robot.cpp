// glissade-cli check-robot: loads a robot profile and reports what a user must know about it.
#include <algorithm>
#include <iostream>
#include <limits>

#include "app/cli/cli_util.h"
#include "app/cli/commands.h"
#include "core/collision/queries.h"
#include "core/constraints/stance.h"
#include "core/io/format.h"
#include "core/model/collision_proxy.h"
#include "core/model/kinematics.h"
#include "core/model/step_over.h"

namespace glissade::cli {

namespace {

// Lowest world z of a link's collision shapes.
double lowestPoint(const model::RobotModel& robot, const model::RobotData& data, int link) {
  double z = std::numeric_limits<double>::infinity();
  for (const auto& g : robot.links[link].collisions)
    for (const Eigen::Vector3d& p : g.points()) z = std::min(z, (data.oMl[link] * p).z());
  return z;
}

// The links of each hand's arm: the subtree below where its chain leaves the other hand's.
std::vector<bool> armLinks(const model::RobotModel& robot) {
  std::vector<bool> arm(robot.links.size(), false);
  if (robot.hands.size() < 2) return arm;
  for (size_t h = 0; h < 2; ++h) {
    const int other = robot.hands[1 - h].link;
    auto holds = [&](int l) {
      const auto& sub = robot.subtree[l];
      return std::find(sub.begin(), sub.end(), other) != sub.end();
    };
    int top = robot.hands[h].link;
    while (robot.links[top].parent >= 0 && !holds(robot.links[top].parent))
      top = robot.links[top].parent;
    for (int l : robot.subtree[top]) arm[l] = true;
  }
  return arm;
}

// The half-sitting robot's box (collision shapes, base at the origin), and its width without the
// arms: what a scene generator needs to know of the room the robot takes.
nlohmann::json extent(const model::RobotModel& robot, const model::RobotData& data) {
  Eigen::AlignedBox3d all, body;
  const std::vector<bool> arm = armLinks(robot);
  const Eigen::Vector3d base = robot.half_sitting.head<3>();
  for (size_t l = 0; l < robot.links.size(); ++l)
    for (const auto& g : robot.links[l].collisions)
      for (const Eigen::Vector3d& p : g.points()) {
        Eigen::Vector3d w = data.oMl[l] * p;
        w.head<2>() -= base.head<2>();
        all.extend(w);
        if (!arm[l]) body.extend(w);
      }
  auto v = [](const Eigen::Vector3d& x) { return nlohmann::json{x.x(), x.y(), x.z()}; };
  return {{"min", v(all.min())},
          {"max", v(all.max())},
          {"height", all.max().z()},
          {"width", all.sizes().y()},
          {"body_width", body.isEmpty() ? all.sizes().y() : body.sizes().y()}};
}

double volumeRatio(const model::CollisionProxySummary& p) {
  return p.mesh_volume > 0 ? p.pieces_volume / p.mesh_volume : 0;
}

// One line per collision mesh: what the checks use in its place (profile collision_geometry).
void printCollisionMeshes(const model::RobotModel& robot) {
  std::cout << "collision geometry: " << model::collisionGeometryName(robot.collision_geometry);
  if (robot.collision_proxies.empty()) {
    std::cout << " (meshes as written)\n";
    return;
  }
  std::cout << " (link, mesh triangles, convex pieces, pieces' volume / mesh volume)\n";
  for (const auto& p : robot.collision_proxies)
    std::cout << "  " << robot.links[p.link].name << ": " << p.triangles << " triangles, "
              << (p.convex        ? "convex, kept"
                  : p.pieces == 0 ? "no hull found, kept as written"
                                  : std::to_string(p.pieces) + " pieces")
              << ", ratio " << io::fmt(volumeRatio(p), 2) << "\n";
}

int run(const std::string& profile, bool json) {
  const double t0 = now();
  constraints::StanceReport stance;
  const model::RobotModelPtr robot = constraints::loadRobotOnStance(profile, &stance);
  const double load_seconds = now() - t0;
  model::RobotData data(*robot);
  model::forwardKinematics(*robot, data, robot->half_sitting);
  const Eigen::Vector3d com = model::centerOfMass(*robot, data);
  const collision::CollisionModel cmodel(robot, {});
  collision::CollisionData cdata(cmodel);
  collision::updatePlacements(cmodel, data, cdata);
  std::vector<collision::Contact> contacts;
  collision::inCollision(cmodel, cdata, &contacts);

  nlohmann::json j;
  j["name"] = robot->name;
  j["nq"] = robot->nq;
  j["nv"] = robot->nv;
  j["actuated_joints"] = robot->actuatedJoints();
  j["links"] = robot->links.size();
  j["mass"] = robot->totalMass();
  j["com"] = {com.x(), com.y(), com.z()};
  j["com_height"] = com.z();
  j["base_height"] = robot->half_sitting[2];
  j["extent"] = extent(*robot, data);
  const char* sides[2] = {"left", "right"};
  for (int s = 0; s < 2; ++s) {
    const auto& foot = robot->feet[s];
    const Eigen::Vector3d sole = data.oMf[foot.frame].translation();
    j["feet"][sides[s]] = {{"link", robot->links[foot.link].name},
                           {"lowest_z", lowestPoint(*robot, data, foot.link)},
                           {"sole_center", {sole.x(), sole.y(), sole.z()}}};
  }
  j["self_collisions"] = nlohmann::json::array();
  for (const auto& c : contacts) j["self_collisions"].push_back({c.first, c.second});
  j["collision_pairs_checked"] = cmodel.selfPairs().size();
  j["load_seconds"] = load_seconds;
  j["stance"] = {{"before",
                  {{"sole_height", {stance.sole_height[0], stance.sole_height[1]}},
                   {"sole_tilt", {stance.sole_tilt[0], stance.sole_tilt[1]}},
                   {"com_offset", stance.com_offset},
                   {"waist_tilt", stance.waist_tilt}}},
                 {"projected", stance.projected},
                 {"failed", stance.failed},
                 {"sole_moved", stance.sole_moved},
                 {"com_moved", stance.com_moved},
                 {"point_moved", stance.point_moved},
                 {"joint_change", stance.joint_change},
                 {"joint", stance.joint}};
  if (stance.failed) j["stance"]["failure"] = stance.failure;
  const model::Gait& g = robot->gait;
  j["leg_length"] = model::legLength(*robot);
  j["gait"] = {{"single_support", g.single_support},
               {"double_support", g.double_support},
               {"step_height", g.step_height},
               {"step_x", {g.step_x[0], g.step_x[1]}},
               {"step_y", {g.step_y[0], g.step_y[1]}},
               {"step_yaw", {g.step_yaw[0], g.step_yaw[1]}},
               {"zmp_edge", g.zmp_edge},
               {"duck", g.duck}};
  const model::StepOver so = model::measureStepOver(*robot);
  j["step_over"] = {{"lift", so.lift},           {"height", so.height},
                    {"clearance", so.clearance}, {"margin", so.margin},
                    {"drop", so.drop},           {"crossing", nlohmann::json::array()}};
  for (size_t i = 0; i < so.lifts.size(); ++i)
    j["step_over"]["crossing"].push_back({{"lift", so.lifts[i]},
                                          {"reach", so.reaches[i]},
                                          {"depth", so.depth(so.lifts[i] - so.clearance)}});
  j["planner"] = {{"margin", robot->margin}, {"clearance", robot->clearance}};
  j["collision_geometry"] = model::collisionGeometryName(robot->collision_geometry);
  j["collision_meshes"] = nlohmann::json::array();
  for (const auto& p : robot->collision_proxies)
    j["collision_meshes"].push_back({{"link", robot->links[p.link].name},
                                     {"mesh", p.uri},
                                     {"triangles", p.triangles},
                                     {"convex", p.convex},
                                     {"pieces", p.pieces},
                                     {"mesh_volume", p.mesh_volume},
                                     {"pieces_volume", p.pieces_volume},
                                     {"volume_ratio", volumeRatio(p)}});
  if (json) {
    printJson(j);
    return 0;
  }
  std::cout << "robot " << robot->name << ": nq " << robot->nq << ", nv " << robot->nv << ", "
            << robot->actuatedJoints() << " actuated joints, " << robot->totalMass() << " kg\n"
            << "half-sitting: CoM height " << com.z() << " m, base height "
            << robot->half_sitting[2]
            << " m, lowest foot points z = " << j["feet"]["left"]["lowest_z"] << " (left), "
            << j["feet"]["right"]["lowest_z"] << " (right)\n"
            << "half-sitting extent: " << io::fmt(j["extent"]["height"].get<double>(), 3)
            << " m high, " << io::fmt(j["extent"]["width"].get<double>(), 3) << " m wide, "
            << io::fmt(j["extent"]["body_width"].get<double>(), 3) << " m without the arms\n"
            << "steps over: up to " << io::fmt(so.height, 3) << " m high (the sole lifts "
            << io::fmt(so.lift, 3) << " m); " << io::fmt(so.depth(0.05), 3)
            << " m deep at 5 cm high, " << io::fmt(so.depth(0.1), 3) << " m at 10 cm\n"
            << "self-collision pairs checked: " << cmodel.selfPairs().size() << "\n";
  const auto mm = [](double m) { return io::fmt(m * 1000, 3) + " mm"; };
  std::cout << "published half-sitting: soles at z = " << mm(stance.sole_height[0]) << ", "
            << mm(stance.sole_height[1]) << ", tilted " << io::fmt(stance.sole_tilt[0], 3) << ", "
            << io::fmt(stance.sole_tilt[1], 3) << " rad; CoM " << mm(stance.com_offset)
            << " from the support centre; waist tilted " << io::fmt(stance.waist_tilt, 3)
            << " rad\n";
  if (stance.failed)
    std::cout << "warning: no stable stance found near it (" << stance.failure
              << "): plans from half-sitting will be refused\n";
  else if (stance.projected)
    std::cout << "projected onto the stance (soles flat on z = 0, CoM over their centre, waist "
                 "vertical): soles moved "
              << mm(stance.sole_moved) << ", CoM " << mm(stance.com_moved) << ", points at most "
              << mm(stance.point_moved) << ", largest joint change "
              << io::fmt(stance.joint_change, 3) << " rad (" << stance.joint << ")\n";
  else
    std::cout << "on the stance already: nothing projected\n";
  if (contacts.empty()) {
    std::cout << "no self-collision in half-sitting\n";
  } else {
    std::cout << "links touching in half-sitting (disable them in the SRDF or the profile's "
                 "disable_collisions):\n";
    for (const auto& c : contacts) std::cout << "  [" << c.first << ", " << c.second << "]\n";
  }
  std::cout << "gait (profile walk: keys over values from the leg length "
            << io::fmt(model::legLength(*robot)) << " m): steps x [" << io::fmt(g.step_x[0]) << ", "
            << io::fmt(g.step_x[1]) << "] m, y [" << io::fmt(g.step_y[0]) << ", "
            << io::fmt(g.step_y[1]) << "] m, yaw [" << io::fmt(g.step_yaw[0]) << ", "
            << io::fmt(g.step_yaw[1]) << "] rad, height " << io::fmt(g.step_height) << " m, "
            << io::fmt(g.single_support) << " + " << io::fmt(g.double_support) << " s, ZMP "
            << io::fmt(g.zmp_edge) << " m from the inner sole edge, CoM down to " << io::fmt(g.duck)
            << " m lower to duck\n"
            << "planner margins (scenes' planner: keys go over them): segments keep "
            << io::fmt(robot->margin * 1000) << " mm, stage 1 keeps "
            << io::fmt(robot->clearance * 1000) << " mm from the environment\n";
  printCollisionMeshes(*robot);
  std::cout << "loaded in " << load_seconds << " s\n";
  return 0;
}

}  // namespace

Command addCheckRobot(CLI::App& app) {
  auto* sub = app.add_subcommand("check-robot", "Load a robot profile and report on it");
  auto profile = std::make_shared<std::string>();
  auto json = std::make_shared<bool>(false);
  sub->add_option("profile", *profile, "Robot profile (YAML)")
      ->required()
      ->check(CLI::ExistingFile);
  sub->add_flag("--json", *json, "Print JSON");
  return {sub, [=] { return run(*profile, *json); }};
}

}  // namespace glissade::cli
