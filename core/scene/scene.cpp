#include "core/scene/scene.h"

#include <cmath>
#include <filesystem>
#include <stdexcept>

#include "core/collision/floor_outline.h"
#include "core/constraints/stance.h"
#include "core/io/format.h"
#include "core/model/collision_proxy.h"
#include "core/model/configuration.h"
#include "core/model/kinematics.h"
#include "core/model/lie.h"
#include "core/model/robot_loader.h"
#include "core/model/urdf_loader.h"
#include "core/model/yaml_util.h"

namespace fs = std::filesystem;

namespace glissade::scene {

using model::Geometry;
using model::YamlReader;

namespace {

// Beyond these no scene is meant: bounds that keep every later sum and product finite.
constexpr double kFar = 1e3;  ///< m, from the origin
const std::string kPosition = "a position within 1000 m of the origin";

// A positive number no larger than `hi`.
double positive(const YamlReader& r, const YAML::Node& n, const std::string& key, double hi,
                const std::string& expected) {
  const double v = r.number(n, key);
  if (!(v > 0 && v <= hi)) r.fail(n[key], key, expected + ", got " + io::fmt(v, 6));
  return v;
}

// A whole number in [0, hi] (a seed, a count), under planner.
double whole(const YamlReader& r, const YAML::Node& n, const std::string& key, double hi,
             const std::string& expected) {
  const double v = r.number(n, key, 0, hi, expected);
  if (v != std::floor(v)) r.fail(n[key], "planner." + key, "a whole number");
  return v;
}

Eigen::Isometry3d readPose(const YamlReader& r, const YAML::Node& n, const std::string& key) {
  Eigen::Isometry3d m = Eigen::Isometry3d::Identity();
  const YAML::Node p = r.optional(n, key);
  if (!p.IsDefined()) return m;
  r.onlyKeys(p, key, {"xyz", "rpy"});
  if (r.optional(p, "xyz")) m.translation() = r.vector(p, "xyz", 3, -kFar, kFar, kPosition);
  if (r.optional(p, "rpy")) {
    const Eigen::Vector3d rpy = r.vector(p, "rpy", 3);
    m.linear() = model::fromRpy(rpy);
  }
  return m;
}

BasePose readBase(const YamlReader& r, const YAML::Node& n) {
  const Eigen::VectorXd b = r.vector(n, "base", 3);
  if (b.head<2>().cwiseAbs().maxCoeff() > kFar)
    r.fail(n["base"], "base", "[x, y, yaw] with x and y within 1000 m of the origin");
  return {b[0], b[1], b[2]};
}

std::map<std::string, double> readColumns(const YamlReader& r, const YAML::Node& n,
                                          const std::string& key) {
  const YAML::Node c = r.required(n, key);
  if (!c.IsMap()) r.fail(c, key, "a map from column name (root_x.., joint names) to value");
  std::map<std::string, double> out;
  for (const auto& kv : c) {
    const std::string name = r.scalar(kv.first, key + " key");
    out[name] = r.number(c, name);
  }
  return out;
}

// Objects from an environment URDF: every link's shapes at the link pose for the given joints.
void addUrdfObjects(const std::string& file, const ObjectSpec& spec, int index, Scene& s) {
  const model::ResourceLocator locator(fs::path(file).parent_path().string());
  const model::RobotModel env = model::loadUrdf(file, locator, /*free_flyer=*/false);
  Eigen::VectorXd q = model::neutral(env);
  for (const auto& [joint, value] : spec.joints) {
    const int li = env.jointLink(joint);
    if (li >= 0 && env.links[li].mimic >= 0)
      throw glissade::LoadError(s.path + ": object '" + spec.name + "': joint '" + joint +
                                "' mimics '" + env.links[env.links[li].mimic].joint_name + "' in " +
                                file + ": set '" + env.links[env.links[li].mimic].joint_name +
                                "' instead (its mimics follow)");
    if (li < 0 || env.links[li].idx_q < 0)
      throw glissade::LoadError(s.path + ": object '" + spec.name + "': joint '" + joint +
                                "' is not a movable joint of " + file);
    const int iq = env.links[li].idx_q;
    if (!(value >= env.lower[iq] && value <= env.upper[iq]))
      throw glissade::LoadError(
          s.path + ": object '" + spec.name + "': joint '" + joint + "' = " + io::fmt(value, 6) +
          ": expected a value within its limits [" + io::fmt(env.lower[iq], 6) + ", " +
          io::fmt(env.upper[iq], 6) + "] in " + file);
    q[iq] = value;
  }
  model::RobotData d(env);
  model::forwardKinematics(env, d, q);
  for (size_t l = 0; l < env.links.size(); ++l) {
    const Eigen::Isometry3d pose = spec.pose * d.oMl[l];
    const std::string name = spec.name + "/" + env.links[l].name;
    for (const auto& g : env.links[l].collisions)
      s.obstacles.push_back({name, model::collisionProxy(g, spec.collision), pose * g.origin});
    for (const auto& g : env.links[l].visuals)
      s.visuals.push_back({name, g, pose * g.origin, index});
  }
}

}  // namespace

WalkParameters walkParameters(const model::RobotModel& robot) {
  WalkParameters wp;
  static_cast<model::Gait&>(wp) = robot.gait;
  return wp;
}

Eigen::VectorXd configurationFromColumns(const model::RobotModel& robot,
                                         const std::map<std::string, double>& columns,
                                         const std::string& where) {
  Eigen::VectorXd q = robot.half_sitting;
  for (const auto& [name, value] : columns) {
    auto it = std::find(robot.q_names.begin(), robot.q_names.end(), name);
    if (it == robot.q_names.end())
      throw glissade::LoadError(where + ": '" + name +
                                "' is not a configuration column of robot '" + robot.name + "'");
    q[it - robot.q_names.begin()] = value;
  }
  if (robot.free_flyer) {
    if (!(q.segment<4>(3).norm() > 1e-6))
      throw glissade::LoadError(where +
                                ": root_qx, root_qy, root_qz, root_qw: expected a rotation "
                                "quaternion, got one of zero length");
    q.segment<4>(3).normalize();
  }
  return q;
}

std::string sceneRelative(const Scene& s, const std::string& p) {
  const fs::path dir = fs::path(s.path).parent_path();
  return fs::path(p).is_absolute() ? p : (dir / p).lexically_normal().string();
}

std::string relativePath(const std::string& file, const std::string& dir) {
  const fs::path abs = fs::absolute(file).lexically_normal();
  const fs::path rel = abs.lexically_relative(fs::absolute(dir).lexically_normal());
  return rel.empty() ? abs.string() : rel.generic_string();
}

namespace {

// The object's obstacles (from `first` on) as its steppable key says, else by their size.
void markSteppable(Scene& s, const ObjectSpec& spec, size_t first) {
  for (size_t k = first; k < s.obstacles.size(); ++k)
    s.obstacles[k].steppable = spec.steppable.value_or(
        collision::steppableBySize(collision::floorOutline(s.obstacles[k]), s.step_over));
}

}  // namespace

void rebuildEnvironment(Scene& s) {
  s.visuals.clear();
  s.obstacles.clear();
  const model::ResourceLocator locator(fs::path(s.path).parent_path().string());
  for (size_t i = 0; i < s.objects.size(); ++i) {
    ObjectSpec& spec = s.objects[i];
    const int index = static_cast<int>(i);
    const std::string what =
        s.path + ": environment[" + std::to_string(i) + "] '" + spec.name + "': ";
    if (!spec.urdf.empty()) {
      const size_t first = s.obstacles.size();
      try {
        addUrdfObjects(sceneRelative(s, spec.urdf), spec, index, s);
      } catch (const LoadError& e) {
        throw glissade::LoadError(what + e.what());
      }
      markSteppable(s, spec, first);
      continue;
    }
    Geometry& g = spec.geometry;
    if (g.shape == Geometry::Shape::Mesh && !g.mesh) {
      try {
        g.mesh = model::loadMeshCached(locator.resolve(g.uri));
      } catch (const LoadError& e) {
        throw glissade::LoadError(what + "mesh " + e.what());
      }
    }
    s.obstacles.push_back({spec.name, model::collisionProxy(g, spec.collision), spec.pose});
    markSteppable(s, spec, s.obstacles.size() - 1);
    s.visuals.push_back({spec.name, g, spec.pose, index});
  }
}

void updateStart(Scene& s) {
  if (s.start.kind == Goal::Kind::kConfiguration)
    s.start_configuration = s.start.configuration;
  else
    s.start_configuration =
        s.robot->halfSittingAt(s.start.base.x, s.start.base.y, s.start.base.yaw);
}

Scene loadScene(const std::string& path) {
  const YamlReader r(path);
  const YAML::Node& y = r.root();
  r.onlyKeys(y, "", {"name", "robot", "environment", "start", "goal", "planner", "walk"});
  Scene s;
  s.path = path;
  s.name = r.optional(y, "name") ? r.string(y, "name") : fs::path(path).stem().string();
  s.robot_profile = r.string(y, "robot");
  try {
    s.robot = constraints::loadRobotOnStance(sceneRelative(s, s.robot_profile));
  } catch (const LoadError& e) {
    throw glissade::LoadError(path + ": robot '" + s.robot_profile + "': " + e.what());
  }

  if (auto env = r.optional(y, "environment")) {
    if (!env.IsSequence()) r.fail(env, "environment", "a list of objects");
    for (size_t i = 0; i < env.size(); ++i) {
      const YAML::Node o = env[i];
      const std::string key = "environment[" + std::to_string(i) + "]";
      r.onlyKeys(o, key,
                 {"name", "urdf", "joints", "box", "cylinder", "sphere", "mesh", "scale", "pose",
                  "color", "collision", "steppable"});
      ObjectSpec spec;
      spec.name = r.optional(o, "name") ? r.string(o, "name") : "object" + std::to_string(i);
      spec.pose = readPose(r, o, "pose");
      Geometry& g = spec.geometry;
      if (r.optional(o, "urdf")) {
        spec.urdf = r.string(o, "urdf");
        if (r.optional(o, "joints")) spec.joints = readColumns(r, o, "joints");
      } else if (r.optional(o, "box")) {
        g.shape = Geometry::Shape::Box;
        g.size = r.vector(o, "box", 3, 0, kFar, "three positive side lengths in metres");
      } else if (auto c = r.optional(o, "cylinder")) {
        g.shape = Geometry::Shape::Cylinder;
        g.size = Eigen::Vector3d(positive(r, c, "radius", kFar, "a radius in metres"),
                                 positive(r, c, "length", kFar, "a length in metres"), 0);
      } else if (r.optional(o, "sphere")) {
        g.shape = Geometry::Shape::Sphere;
        g.size = Eigen::Vector3d(positive(r, o, "sphere", kFar, "a radius in metres"), 0, 0);
      } else if (r.optional(o, "mesh")) {
        g.shape = Geometry::Shape::Mesh;
        g.uri = r.string(o, "mesh");
        if (r.optional(o, "scale")) {
          g.scale = r.vector(o, "scale", 3, -kFar, kFar, "three scale factors");
          if (g.scale.cwiseAbs().minCoeff() == 0)
            r.fail(o["scale"], key + ".scale", "three non-zero scale factors");
        }
      } else {
        r.fail(o, key, "one of urdf, box, cylinder, sphere or mesh");
      }
      if (spec.urdf.empty() && g.shape != Geometry::Shape::Mesh &&
          g.size.head(g.shape == Geometry::Shape::Box ? 3 : 1).minCoeff() <= 0)
        r.fail(o, key, "positive dimensions");
      if (r.optional(o, "color"))
        g.color = r.vector(o, "color", 4, 0, 1, "RGBA components in [0, 1]").cast<float>();
      if (r.optional(o, "collision")) {
        try {
          spec.collision = model::parseCollisionGeometry(r.string(o, "collision"));
        } catch (const std::invalid_argument&) {
          r.fail(o["collision"], key + ".collision", "exact, hull or decomposition");
        }
      }
      if (r.optional(o, "steppable")) spec.steppable = r.boolean(o, "steppable");
      s.objects.push_back(spec);
    }
  }
  s.step_over = model::measureStepOver(*s.robot);
  rebuildEnvironment(s);

  const YAML::Node start = r.required(y, "start");
  r.onlyKeys(start, "start", {"base", "configuration"});
  if (r.optional(start, "configuration")) {
    s.start.kind = Goal::Kind::kConfiguration;
    s.start_configuration = configurationFromColumns(
        *s.robot, readColumns(r, start, "configuration"), path + ": start.configuration");
    s.start.configuration = s.start_configuration;
  } else {
    s.start.kind = Goal::Kind::kBase;
    s.start.base = readBase(r, start);
    updateStart(s);
  }

  const YAML::Node goal = r.required(y, "goal");
  r.onlyKeys(goal, "goal", {"base", "configuration", "hand", "position", "orientation"});
  if (r.optional(goal, "hand")) {
    s.goal.kind = Goal::Kind::kHand;
    s.goal.hand = r.string(goal, "hand");
    if (s.robot->handIndex(s.goal.hand) < 0)
      r.fail(goal["hand"], "goal.hand", "a hand of the robot profile, got '" + s.goal.hand + "'");
    s.goal.position = r.vector(goal, "position", 3, -kFar, kFar, kPosition);
    if (r.optional(goal, "orientation"))
      s.goal.rpy = Eigen::Vector3d(r.vector(goal, "orientation", 3));
  } else if (r.optional(goal, "configuration")) {
    s.goal.kind = Goal::Kind::kConfiguration;
    s.goal.configuration = configurationFromColumns(*s.robot, readColumns(r, goal, "configuration"),
                                                    path + ": goal.configuration");
  } else {
    s.goal.kind = Goal::Kind::kBase;
    s.goal.base = readBase(r, goal);
  }

  s.planner.margin = s.robot->margin;
  s.planner.clearance = s.robot->clearance;
  if (auto p = r.optional(y, "planner")) {
    r.onlyKeys(p, "planner",
               {"seed", "timeout", "margin", "clearance", "bounds", "yaw", "max_samples"});
    if (r.optional(p, "seed"))
      s.planner.seed =
          static_cast<unsigned>(whole(r, p, "seed", 4294967295.0, "a whole number in [0, 2^32)"));
    if (r.optional(p, "max_samples"))
      s.planner.max_samples =
          static_cast<long>(whole(r, p, "max_samples", 1e12, "a whole number of samples >= 0"));
    if (r.optional(p, "timeout"))
      s.planner.timeout = positive(r, p, "timeout", 1e6, "a positive number of seconds");
    if (r.optional(p, "margin"))
      s.planner.margin = positive(r, p, "margin", 0.1, "a clearance in metres in (0, 0.1]");
    if (r.optional(p, "clearance"))
      s.planner.clearance = r.number(p, "clearance", 0, 1, "a clearance in metres in [0, 1]");
    if (auto b = r.optional(p, "bounds")) {
      const Eigen::VectorXd v = r.vector(p, "bounds", 4, -kFar, kFar, kPosition);
      if (!(v[0] < v[2] && v[1] < v[3]))
        r.fail(b, "planner.bounds", "[xmin, ymin, xmax, ymax] with xmin < xmax and ymin < ymax");
      s.planner.bounds_lo = v.head<2>();
      s.planner.bounds_hi = v.tail<2>();
    }
    if (auto b = r.optional(p, "yaw")) {
      const Eigen::VectorXd v = r.vector(p, "yaw", 2);
      if (!(v[0] <= 0 && v[1] >= 0 && v[0] >= -M_PI && v[1] <= M_PI))
        throw LoadError(path +
                        ": planner.yaw: expected [min, max] in radians with min <= 0 <= max "
                        "within [-pi, pi]");
      s.planner.yaw_lo = v[0];
      s.planner.yaw_hi = v[1];
    }
  }
  s.walk = walkParameters(*s.robot);
  if (auto w = r.optional(y, "walk")) {
    r.onlyKeys(w, "walk",
               {"single_support", "double_support", "step_height", "step_x", "step_y", "step_yaw",
                "zmp_edge", "duck", "dt", "preview"});
    const std::string seconds = "a positive number of seconds, at most 10";
    WalkParameters& wp = s.walk;
    model::readGait(r, w, wp);
    if (wp.zmp_edge >= 0.5 * s.robot->feet[model::kLeft].sole_size.y())
      r.fail(w, "walk.zmp_edge", "less than half the sole width");
    if (r.optional(w, "dt")) wp.dt = positive(r, w, "dt", 0.1, "a period in seconds in (0, 0.1]");
    if (r.optional(w, "preview")) wp.preview = positive(r, w, "preview", 10, seconds);
    // The preview controller samples both phases and its window at dt.
    if (!(wp.dt <= 0.25 * std::min(wp.single_support, wp.double_support) && wp.dt <= wp.preview))
      r.fail(w, "walk.dt",
             "a period at most a quarter of each support phase and the preview "
             "window, got dt " +
                 io::fmt(wp.dt, 6));
  }
  return s;
}

}  // namespace glissade::scene
