#include "core/scene/scene_writer.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <sstream>

#include "core/io/atomic_file.h"
#include "core/model/collision_proxy.h"
#include "core/model/lie.h"

namespace fs = std::filesystem;

namespace glissade::scene {

namespace {

using model::Geometry;

// The shortest decimal that reads back to the same double.
std::string num(double v) {
  if (v == 0) return "0";
  char buf[32];
  for (int digits = 6; digits <= 17; ++digits) {
    std::snprintf(buf, sizeof buf, "%.*g", digits, v);
    if (std::strtod(buf, nullptr) == v) break;
  }
  return buf;
}

// The shortest decimal that reads back to the same float (colours are floats).
std::string numf(float v) {
  char buf[32];
  for (int digits = 3; digits <= 9; ++digits) {
    std::snprintf(buf, sizeof buf, "%.*g", digits, static_cast<double>(v));
    if (std::strtof(buf, nullptr) == v) break;
  }
  return buf;
}

std::string list(std::initializer_list<double> values) {
  std::string out = "[";
  for (double v : values) out += (out.size() > 1 ? ", " : "") + num(v);
  return out + "]";
}

std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

// A path relative to folder `from` rewritten relative to folder `to`; absolute ones stay.
std::string rebase(const std::string& p, const fs::path& from, const fs::path& to) {
  if (p.empty() || fs::path(p).is_absolute()) return p;
  return relativePath((from / p).string(), to.string());
}

std::string pose(const Eigen::Isometry3d& m) {
  const Eigen::Vector3d t = m.translation(), r = model::toRpy(m.linear());
  std::string out = "{ xyz: " + list({t.x(), t.y(), t.z()});
  if (r.norm() > 0) out += ", rpy: " + list({r.x(), r.y(), r.z()});
  return out + " }";
}

std::string columns(const model::RobotModel& robot, const Eigen::VectorXd& q) {
  std::string out = "{ ";
  for (size_t i = 0; i < robot.q_names.size(); ++i)
    out += (i ? ", " : "") + robot.q_names[i] + ": " + num(q[static_cast<long>(i)]);
  return out + " }";
}

std::string base(const BasePose& b) {
  return "{ base: " + list({b.x, b.y, b.yaw}) + " }";
}

}  // namespace

std::string sceneYaml(const Scene& s, const std::string& target) {
  const fs::path from = fs::path(s.path).parent_path(), to = fs::path(target).parent_path();
  std::ostringstream y;
  y << "name: " << quoted(s.name) << "\n";
  y << "robot: " << quoted(rebase(s.robot_profile, from, to)) << "\n";
  if (!s.objects.empty()) y << "environment:\n";
  for (const ObjectSpec& o : s.objects) {
    y << "  - name: " << quoted(o.name) << "\n";
    const Geometry& g = o.geometry;
    if (!o.urdf.empty()) {
      y << "    urdf: " << quoted(rebase(o.urdf, from, to)) << "\n";
      if (!o.joints.empty()) {
        y << "    joints: {";
        const char* sep = " ";
        for (const auto& [joint, value] : o.joints) {
          y << sep << joint << ": " << num(value);
          sep = ", ";
        }
        y << " }\n";
      }
    } else {
      switch (g.shape) {
        case Geometry::Shape::Box:
          y << "    box: " << list({g.size.x(), g.size.y(), g.size.z()}) << "\n";
          break;
        case Geometry::Shape::Cylinder:
          y << "    cylinder: { radius: " << num(g.size.x()) << ", length: " << num(g.size.y())
            << " }\n";
          break;
        case Geometry::Shape::Sphere:
          y << "    sphere: " << num(g.size.x()) << "\n";
          break;
        case Geometry::Shape::Mesh:
          y << "    mesh: " << quoted(rebase(g.uri, from, to)) << "\n";
          if (g.scale != Eigen::Vector3d::Ones())
            y << "    scale: " << list({g.scale.x(), g.scale.y(), g.scale.z()}) << "\n";
          break;
      }
      y << "    color: [" << numf(g.color[0]) << ", " << numf(g.color[1]) << ", "
        << numf(g.color[2]) << ", " << numf(g.color[3]) << "]\n";
    }
    y << "    pose: " << pose(o.pose) << "\n";
    if (o.collision != model::CollisionGeometry::Exact)
      y << "    collision: " << model::collisionGeometryName(o.collision) << "\n";
    if (o.steppable) y << "    steppable: " << (*o.steppable ? "true" : "false") << "\n";
  }
  if (s.start.kind == Goal::Kind::kConfiguration)
    y << "start: { configuration: " << columns(*s.robot, s.start.configuration) << " }\n";
  else
    y << "start: " << base(s.start.base) << "\n";
  switch (s.goal.kind) {
    case Goal::Kind::kBase:
      y << "goal: " << base(s.goal.base) << "\n";
      break;
    case Goal::Kind::kConfiguration:
      y << "goal: { configuration: " << columns(*s.robot, s.goal.configuration) << " }\n";
      break;
    case Goal::Kind::kHand: {
      const Eigen::Vector3d& p = s.goal.position;
      y << "goal: { hand: " << quoted(s.goal.hand) << ", position: " << list({p.x(), p.y(), p.z()});
      if (s.goal.rpy)
        y << ", orientation: " << list({s.goal.rpy->x(), s.goal.rpy->y(), s.goal.rpy->z()});
      y << " }\n";
      break;
    }
  }
  const PlannerParameters& p = s.planner;
  y << "planner: { seed: " << p.seed << ", timeout: " << num(p.timeout)
    << ", margin: " << num(p.margin) << ", clearance: " << num(p.clearance)
    << ", bounds: " << list({p.bounds_lo.x(), p.bounds_lo.y(), p.bounds_hi.x(), p.bounds_hi.y()})
    << ", yaw: " << list({p.yaw_lo, p.yaw_hi});
  if (p.max_samples > 0) y << ", max_samples: " << p.max_samples;
  y << " }\n";
  const WalkParameters& w = s.walk;
  y << "walk: { single_support: " << num(w.single_support)
    << ", double_support: " << num(w.double_support) << ", step_height: " << num(w.step_height)
    << ", step_x: " << list({w.step_x[0], w.step_x[1]})
    << ", step_y: " << list({w.step_y[0], w.step_y[1]})
    << ", step_yaw: " << list({w.step_yaw[0], w.step_yaw[1]}) << ", zmp_edge: " << num(w.zmp_edge)
    << ", duck: " << num(w.duck) << ", dt: " << num(w.dt) << ", preview: " << num(w.preview)
    << " }\n";
  return y.str();
}

void saveScene(const Scene& s, const std::string& path) {
  io::writeFileAtomic(path, sceneYaml(s, path));
}

}  // namespace glissade::scene
