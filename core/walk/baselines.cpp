#include "core/walk/baselines.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <map>
#include <queue>
#include <tuple>

#include "core/collision/queries.h"
#include "core/io/format.h"
#include "core/model/configuration.h"
#include "core/model/kinematics.h"
#include "core/model/step_over.h"
#include "core/walk/footsteps.h"

namespace glissade::walk {

namespace {

using planning::Status;

double seconds(std::chrono::steady_clock::time_point since) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
}

// Neither baseline moves the arms, so neither can reach a hand target.
bool refuseHandGoal(const scene::Scene& s, const char* method, ScenePlan& out) {
  if (s.goal.kind != scene::Goal::Kind::kHand) return false;
  out.sliding.status = Status::kInvalidGoal;
  out.sliding.message = std::string(method) +
                        ": a hand target needs the arm, and this strategy holds the upper body "
                        "in half-sitting";
  return true;
}

void walkThePath(const scene::Scene& s, const collision::CollisionModel& whole_body, bool walk_too,
                 const planning::Termination& stop, ScenePlan& p) {
  p.stage1_seconds = p.sliding.seconds;
  if (p.sliding.status != Status::kSolved || !walk_too) return;
  p.walk = planWalk(whole_body, p.sliding.path, p.sliding.start, s.walk, {}, stop);
  p.stage2_seconds = p.walk->seconds;
}

// The planar pose of the base (x, y, yaw) that puts a sole, in half-sitting, on a footprint.
struct Stance {
  std::array<Eigen::Isometry3d, 2> sole_in_base;  // each sole frame in the base frame
};

Stance halfSittingStance(const model::RobotModel& m) {
  model::RobotData d(m);
  const Eigen::VectorXd q = m.halfSittingAt(0, 0, 0);
  model::forwardKinematics(m, d, q);
  Stance st;
  for (int side : {0, 1}) st.sole_in_base[side] = d.oMl[0].inverse() * d.oMf[m.feet[side].frame];
  return st;
}

scene::BasePose basePoseOn(const Stance& st, const Footprint& f) {
  const Eigen::Isometry3d b = f.pose() * st.sole_in_base[f.side];
  return {b.translation().x(), b.translation().y(),
          std::atan2(b.rotation()(1, 0), b.rotation()(0, 0))};
}

double angleDiff(double a, double b) {
  return std::remainder(a - b, 2 * M_PI);
}

}  // namespace

const char* methodName(Method m) {
  switch (m) {
    case Method::kBoundingBox:
      return "bounding-box";
    case Method::kFootsteps:
      return "footsteps";
    case Method::kGlissade:
      break;
  }
  return "glissade";
}

bool methodFromName(const std::string& name, Method& out) {
  for (Method m : {Method::kGlissade, Method::kBoundingBox, Method::kFootsteps})
    if (name == methodName(m)) {
      out = m;
      return true;
    }
  return false;
}

model::RobotModelPtr boundingBoxRobot(const model::RobotModel& m) {
  auto box = std::make_shared<model::RobotModel>(m);
  model::RobotData d(m);
  model::forwardKinematics(m, d, m.halfSittingAt(0, 0, 0));
  const Eigen::Isometry3d to_base = d.oMl[0].inverse();
  Eigen::AlignedBox3d bounds;
  for (size_t l = 0; l < m.links.size(); ++l)
    for (const auto& g : m.links[l].collisions)
      for (const auto& p : g.points()) bounds.extend(to_base * (d.oMl[l] * p));
  for (auto& l : box->links) l.collisions.clear();
  model::Geometry g;
  g.shape = model::Geometry::Shape::Box;
  g.size = bounds.sizes();
  g.origin.translation() = bounds.center();
  box->links[0].collisions = {g};
  box->disabled_collisions.clear();
  box->locked_joints.clear();
  for (size_t l = 0; l < m.links.size(); ++l)
    if (m.links[l].idx_q >= 0 && m.links[l].joint_type != model::JointType::FreeFlyer)
      box->locked_joints.push_back(static_cast<int>(l));
  return box;
}

ScenePlan planBoundingBox(const scene::Scene& s, const collision::CollisionModel& whole_body,
                          bool walk_too, const planning::Termination& stop) {
  ScenePlan p;
  p.method = methodName(Method::kBoundingBox);
  p.clearance = s.planner.clearance;
  if (refuseHandGoal(s, p.method.c_str(), p)) return p;
  scene::Scene boxed = s;
  boxed.robot = boundingBoxRobot(*s.robot);
  const collision::CollisionModel cm(boxed.robot, s.obstacles);
  p.sliding = planning::planSliding(boxed, cm, {}, stop);
  if (p.sliding.status != Status::kSolved) {
    const Eigen::Vector3d size = boxed.robot->links[0].collisions[0].size;
    p.sliding.message = "bounding box (" + io::fmt(size.x(), 2) + " x " + io::fmt(size.y(), 2) +
                        " x " + io::fmt(size.z(), 3) + " m): " + p.sliding.message;
  }
  walkThePath(s, whole_body, walk_too, stop, p);
  return p;
}

ScenePlan planFootsteps(const scene::Scene& s, const collision::CollisionModel& whole_body,
                        bool walk_too, const planning::Termination& stop) {
  ScenePlan p;
  p.method = methodName(Method::kFootsteps);
  p.clearance = s.planner.clearance;
  if (refuseHandGoal(s, p.method.c_str(), p)) return p;
  const auto t0 = std::chrono::steady_clock::now();
  const model::RobotModel& m = *s.robot;
  const Stance stance = halfSittingStance(m);
  const FootstepLimits limits = footstepLimits(m, s.walk);
  const std::array<std::vector<bool>, 2> leg = {model::lowerLeg(m, model::kLeft),
                                                model::lowerLeg(m, model::kRight)};
  model::RobotData rd(m);
  collision::CollisionData cd(whole_body);
  const double margin = std::max(s.planner.margin, s.planner.clearance);
  // A foot and its lower leg, as in half-sitting on the footprint, clear of the environment.
  auto free = [&](const Footprint& f) {
    const scene::BasePose b = basePoseOn(stance, f);
    model::forwardKinematics(m, rd, m.halfSittingAt(b.x, b.y, b.yaw));
    collision::updatePlacements(whole_body, rd, cd);
    const auto& geometries = whole_body.geometries();
    for (size_t g = 0; g < geometries.size(); ++g) {
      if (!leg[f.side][geometries[g].link]) continue;
      for (size_t k = 0; k < whole_body.obstacles().size(); ++k) {
        const int gi = static_cast<int>(g), ki = static_cast<int>(k);
        if (collision::obstacleDistanceLowerBound(whole_body, cd, gi, ki) > margin) continue;
        if (collision::obstacleDistance(whole_body, cd, gi, ki) <= margin) return false;
      }
    }
    return true;
  };
  // Start on the start's soles; the goal is the goal's base pose.
  model::forwardKinematics(m, rd, s.start_configuration);
  std::array<Footprint, 2> start;
  for (int side : {0, 1})
    start[side] = Footprint::fromSole(rd.oMf[m.feet[side].frame], static_cast<model::Side>(side));
  scene::BasePose goal = s.goal.base;
  if (s.goal.kind == scene::Goal::Kind::kConfiguration)
    goal = {s.goal.configuration[0], s.goal.configuration[1], model::baseYaw(s.goal.configuration)};
  auto midline = [&](const Footprint& a, const Footprint& b) {
    const scene::BasePose pa = basePoseOn(stance, a), pb = basePoseOn(stance, b);
    return scene::BasePose{0.5 * (pa.x + pb.x), 0.5 * (pa.y + pb.y),
                           pa.yaw + 0.5 * angleDiff(pb.yaw, pa.yaw)};
  };
  const double turn = std::max(std::abs(limits.yaw_min), std::abs(limits.yaw_max));
  auto heuristic = [&](const scene::BasePose& b) {
    return std::hypot(b.x - goal.x, b.y - goal.y) / limits.x_max +
           std::abs(angleDiff(b.yaw, goal.yaw)) / std::max(turn, 1e-3);
  };
  struct Node {
    Footprint placed, other;  // the foot just placed and the one it stepped from
    int parent = -1;
    int steps = 0;
  };
  std::vector<Node> nodes;
  using Entry = std::pair<double, int>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
  std::map<std::tuple<int, long, long, long>, bool> closed;
  auto key = [](const Footprint& f) {
    return std::make_tuple(static_cast<int>(f.side), std::lround(f.x / 0.02),
                           std::lround(f.y / 0.02), std::lround(f.yaw / 0.05));
  };
  for (int side : {0, 1}) {
    nodes.push_back({start[side], start[1 - side], -1, 0});
    open.push({2 * heuristic(midline(start[0], start[1])), static_cast<int>(nodes.size()) - 1});
  }
  const std::array<double, 4> forward = {limits.x_min, 0, 0.5 * limits.x_max, limits.x_max};
  const std::array<double, 2> sideways = {limits.y_max, 0.5 * (limits.y_min + limits.y_max)};
  const std::array<double, 3> turns = {limits.yaw_min, 0, limits.yaw_max};
  constexpr int kExpansions = 20000;
  int found = -1, expanded = 0;
  while (!open.empty() && found < 0 && expanded < kExpansions && !stop()) {
    const int i = open.top().second;
    open.pop();
    const Node cur = nodes[i];
    if (closed[key(cur.placed)]) continue;
    closed[key(cur.placed)] = true;
    ++expanded;
    const scene::BasePose mid = midline(cur.placed, cur.other);
    if (std::hypot(mid.x - goal.x, mid.y - goal.y) < 0.08 &&
        std::abs(angleDiff(mid.yaw, goal.yaw)) < 0.15) {
      found = i;
      break;
    }
    // The next foot is the other side, placed from the one just placed (limits given for a
    // right foot from a left one; mirrored otherwise).
    const model::Side next_side = model::otherSide(cur.placed.side);
    const double mirror = next_side == model::kRight ? 1.0 : -1.0;
    for (double dx : forward)
      for (double dy : sideways)
        for (double dyaw : turns) {
          const Eigen::Isometry3d at = cur.placed.pose() *
                                       Eigen::Translation3d(dx, mirror * dy, 0) *
                                       Eigen::AngleAxisd(mirror * dyaw, Eigen::Vector3d::UnitZ());
          const Footprint next = Footprint::fromSole(at, next_side);
          if (closed.count(key(next)) || !limits.allows(cur.placed, next) || !free(next)) continue;
          nodes.push_back({next, cur.placed, i, cur.steps + 1});
          open.push({cur.steps + 1 + 2 * heuristic(midline(next, cur.placed)),
                     static_cast<int>(nodes.size()) - 1});
        }
  }
  if (found < 0) {
    p.sliding.status =
        stop() ? (stop.cancelled() ? Status::kCancelled : Status::kTimeout) : Status::kFailed;
    p.sliding.message = "footsteps: no footstep plan to the goal (" + std::to_string(expanded) +
                        " placements expanded, feet and lower legs checked)";
    p.sliding.seconds = seconds(t0);
    return p;
  }
  // The feet's midline, the robot in half-sitting on it, from the start to the goal.
  std::vector<scene::BasePose> poses;
  for (int i = found; i >= 0; i = nodes[i].parent)
    poses.push_back(midline(nodes[i].placed, nodes[i].other));
  std::reverse(poses.begin(), poses.end());
  planning::SlidingPath& path = p.sliding.path;
  path.configurations.push_back(s.start_configuration);
  for (size_t i = 1; i < poses.size(); ++i)
    path.configurations.push_back(m.halfSittingAt(poses[i].x, poses[i].y, poses[i].yaw));
  path.configurations.push_back(m.halfSittingAt(goal.x, goal.y, goal.yaw));
  // Consecutive midlines can coincide (a foot brought alongside): one configuration each.
  auto same = [&](const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
    return model::distance(m, a, b) < 1e-6;
  };
  path.configurations.erase(
      std::unique(path.configurations.begin(), path.configurations.end(), same),
      path.configurations.end());
  path.residuals.assign(path.configurations.size(), 0.0);
  planning::computeParameter(m, path);
  p.sliding.status = Status::kSolved;
  p.sliding.message = "footstep plan of " + std::to_string(nodes[found].steps) + " steps (" +
                      std::to_string(expanded) + " placements expanded)";
  p.sliding.start = s.start_configuration;
  p.sliding.seconds = seconds(t0);
  // Only the feet and lower legs were checked: the path has no clearance of its own to report.
  p.sliding.min_clearance.first = "feet and lower legs only";
  p.sliding.min_clearance.distance = std::numeric_limits<double>::quiet_NaN();
  walkThePath(s, whole_body, walk_too, stop, p);
  return p;
}

ScenePlan planWithMethod(Method method, const scene::Scene& s,
                         const collision::CollisionModel& whole_body, bool walk_too,
                         const planning::Termination& stop,
                         const planning::SlidingOptions& options) {
  switch (method) {
    case Method::kBoundingBox:
      return planBoundingBox(s, whole_body, walk_too, stop);
    case Method::kFootsteps:
      return planFootsteps(s, whole_body, walk_too, stop);
    case Method::kGlissade:
      break;
  }
  return planScene(s, whole_body, walk_too, stop, options);
}

}  // namespace glissade::walk
