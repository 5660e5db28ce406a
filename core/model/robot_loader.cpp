#include "core/model/robot_loader.h"

#include <filesystem>

#include "core/model/collision_proxy.h"
#include "core/model/configuration.h"
#include "core/model/gait.h"
#include "core/model/kinematics.h"
#include "core/model/srdf.h"
#include "core/model/urdf_loader.h"
#include "core/model/yaml_util.h"

namespace fs = std::filesystem;

namespace glissade::model {

namespace {

int rigidRoot(const RobotModel& m, int i) {
  while (m.links[i].parent >= 0 && m.links[i].joint_type == JointType::Fixed) i = m.links[i].parent;
  return i;
}

int linkOrFail(const RobotModel& m, const YamlReader& r, const YAML::Node& n,
               const std::string& key) {
  const std::string name = r.string(n, key);
  const int i = m.linkIndex(name);
  if (i < 0) r.fail(n[key], key, "a link of the URDF, got '" + name + "'");
  return i;
}

int jointOrFail(const RobotModel& m, const YamlReader& r, const YAML::Node& n,
                const std::string& key, const std::string& name) {
  const int i = m.jointLink(name);
  if (i >= 0 && m.links[i].mimic >= 0)
    r.fail(n, key,
           "an independent joint, got '" + name + "', which mimics '" +
               m.links[m.links[i].mimic].joint_name + "' (set that one: its mimics follow)");
  if (i < 0 || m.links[i].idx_q < 0 || m.links[i].joint_type == JointType::FreeFlyer)
    r.fail(n, key, "a movable joint of the URDF, got '" + name + "'");
  return i;
}

void addPair(RobotModel& m, int a, int b) {
  if (a > b) std::swap(a, b);
  if (a != b) m.disabled_collisions.insert({a, b});
}

// Rests both soles on z = 0: the base height is the mean sole depth below it.
void placeOnFloor(RobotModel& m) {
  RobotData d(m);
  Eigen::VectorXd q = m.half_sitting;
  q.head<3>().setZero();
  forwardKinematics(m, d, q);
  const double z = 0.5 * (d.oMf[m.feet[kLeft].frame].translation().z() +
                          d.oMf[m.feet[kRight].frame].translation().z());
  m.half_sitting[2] = -z;
}

}  // namespace

void applyGroupState(const RobotModel& m, const std::string& srdf_path, const std::string& state,
                     const std::map<std::string, double>& values, Eigen::VectorXd& q) {
  for (const auto& [joint, value] : values) {
    const int li = m.jointLink(joint);
    if (li >= 0 && m.links[li].mimic >= 0) continue;  // it follows its master
    if (li < 0 || m.links[li].idx_q < 0)
      throw LoadError(srdf_path + ": group_state '" + state + "': joint '" + joint +
                      "' is not a movable joint of " + m.urdf_path);
    q[m.links[li].idx_q] = value;
  }
}

bool collisionPairDisabled(const RobotModel& m, int a, int b) {
  if (a == b) return true;
  const int ra = rigidRoot(m, a), rb = rigidRoot(m, b);
  if (ra == rb) return true;
  auto parentRoot = [&](int r) {
    return m.links[r].parent < 0 ? -1 : rigidRoot(m, m.links[r].parent);
  };
  if (parentRoot(ra) == rb || parentRoot(rb) == ra) return true;
  return m.disabled_collisions.count({std::min(a, b), std::max(a, b)}) > 0;
}

RobotModelPtr loadRobot(const std::string& profile_path) {
  const YamlReader r(profile_path);
  const YAML::Node& y = r.root();
  r.onlyKeys(y, "",
             {"name", "urdf", "srdf", "packages", "feet", "hands", "half_sitting", "locked_joints",
              "disable_collisions", "collision_geometry", "effort_limits", "walk"});
  const fs::path dir = fs::path(profile_path).parent_path();
  auto rel = [&](const std::string& p) {
    return fs::path(p).is_absolute() ? p : (dir / p).lexically_normal().string();
  };

  std::map<std::string, std::string> packages;
  if (auto p = r.optional(y, "packages")) {
    if (!p.IsMap()) r.fail(p, "packages", "a map from package name to folder");
    for (const auto& kv : p)
      packages[r.scalar(kv.first, "packages key")] = rel(r.scalar(kv.second, "packages value"));
  }
  const std::string urdf_path = rel(r.string(y, "urdf"));
  if (std::error_code ec; !fs::is_regular_file(urdf_path, ec))
    r.fail(y["urdf"], "urdf", "an existing file, got " + urdf_path);
  const ResourceLocator locator(fs::path(urdf_path).parent_path().string(), packages);
  auto m = std::make_shared<RobotModel>(loadUrdf(urdf_path, locator, /*free_flyer=*/true));
  m->name = r.string(y, "name");

  // Feet and hands become frames after the link frames.
  const YAML::Node feet = r.required(y, "feet");
  r.onlyKeys(feet, "feet", {"left", "right"});
  for (int side : {kLeft, kRight}) {
    const std::string key = side == kLeft ? "left" : "right";
    const YAML::Node f = r.required(feet, key);
    r.onlyKeys(f, "feet." + key, {"link", "sole_center", "sole_size"});
    Foot& foot = m->feet[side];
    foot.link = linkOrFail(*m, r, f, "link");
    foot.sole_center =
        r.vector(f, "sole_center", 3, -10, 10, "a point in the link frame, within 10 m");
    foot.sole_size = r.vector(f, "sole_size", 2, 0, 2, "[length, width] in metres, at most 2");
    if (foot.sole_size.minCoeff() <= 0) r.fail(f["sole_size"], "sole_size", "two positive numbers");
    Eigen::Isometry3d placement = Eigen::Isometry3d::Identity();
    placement.translation() = foot.sole_center;
    foot.frame = static_cast<int>(m->frames.size());
    m->frames.push_back({key + "_sole", foot.link, placement});
  }
  if (auto hands = r.optional(y, "hands")) {
    if (!hands.IsMap()) r.fail(hands, "hands", "a map from hand name to {link, point}");
    for (const auto& kv : hands) {
      Hand h;
      h.name = r.scalar(kv.first, "hands key");
      r.onlyKeys(kv.second, "hands." + h.name, {"link", "point"});
      h.link = linkOrFail(*m, r, kv.second, "link");
      h.point = r.optional(kv.second, "point")
                    ? Eigen::Vector3d(r.vector(kv.second, "point", 3, -10, 10,
                                               "a point in the link frame, within 10 m"))
                    : Eigen::Vector3d::Zero();
      Eigen::Isometry3d placement = Eigen::Isometry3d::Identity();
      placement.translation() = h.point;
      h.frame = static_cast<int>(m->frames.size());
      m->frames.push_back({h.name + "_hand", h.link, placement});
      m->hands.push_back(h);
    }
  }

  // Half-sitting: SRDF group state, then the profile's overrides; unnamed joints are 0.
  m->half_sitting = neutral(*m);
  auto setJoint = [&](const YAML::Node& n, const std::string& key, const std::string& joint,
                      double value) {
    const int li = jointOrFail(*m, r, n, key, joint);
    m->half_sitting[m->links[li].idx_q] = value;
  };
  if (auto s = r.optional(y, "srdf")) {
    const std::string srdf_path = rel(r.string(y, "srdf"));
    const Srdf srdf = loadSrdf(srdf_path);
    if (auto it = srdf.group_states.find("half_sitting"); it != srdf.group_states.end())
      applyGroupState(*m, srdf_path, it->first, it->second, m->half_sitting);
    for (const auto& [a, b] : srdf.disabled_collisions) {
      const int ia = m->linkIndex(a), ib = m->linkIndex(b);
      if (ia < 0 || ib < 0)
        throw LoadError(srdf_path + ": disable_collisions: link '" + (ia < 0 ? a : b) +
                        "' is not in " + urdf_path);
      addPair(*m, ia, ib);
    }
  }
  if (auto hs = r.optional(y, "half_sitting")) {
    if (!hs.IsMap()) r.fail(hs, "half_sitting", "a map from joint name to value");
    for (const auto& kv : hs) {
      const std::string joint = r.scalar(kv.first, "half_sitting key");
      setJoint(hs, "half_sitting." + joint, joint, r.number(hs, joint));
    }
  }
  if (auto lj = r.optional(y, "locked_joints")) {
    if (!lj.IsSequence()) r.fail(lj, "locked_joints", "a list of joint names");
    for (const auto& j : lj)
      m->locked_joints.push_back(
          jointOrFail(*m, r, j, "locked_joints", r.scalar(j, "locked_joints")));
  }
  if (auto dc = r.optional(y, "disable_collisions")) {
    if (!dc.IsSequence()) r.fail(dc, "disable_collisions", "a list of [LINK_A, LINK_B] pairs");
    for (const auto& pair : dc) {
      if (!pair.IsSequence() || pair.size() != 2)
        r.fail(pair, "disable_collisions", "a pair [LINK_A, LINK_B]");
      const int ia = m->linkIndex(r.scalar(pair[0], "disable_collisions"));
      const int ib = m->linkIndex(r.scalar(pair[1], "disable_collisions"));
      if (ia < 0 || ib < 0) r.fail(pair, "disable_collisions", "two links of the URDF");
      addPair(*m, ia, ib);
    }
  }
  for (int i = 7; i < m->nq; ++i)
    if (m->half_sitting[i] < m->lower[i] - 1e-9 || m->half_sitting[i] > m->upper[i] + 1e-9)
      throw LoadError(profile_path + ": half-sitting value of joint '" + m->q_names[i] +
                      "' is outside its limits");
  try {
    applyCollisionGeometry(*m, parseCollisionGeometry(r.optional(y, "collision_geometry")
                                                          ? r.string(y, "collision_geometry")
                                                          : "decomposition"));
  } catch (const std::invalid_argument&) {
    r.fail(y["collision_geometry"], "collision_geometry", "exact, hull or decomposition");
  }
  if (r.optional(y, "effort_limits")) {
    const std::string e = r.string(y, "effort_limits");
    if (e != "published" && e != "placeholder")
      r.fail(y["effort_limits"], "effort_limits", "published or placeholder");
    m->effort_limits_published = e == "published";
  }
  placeOnFloor(*m);
  m->gait = derivedGait(*m);
  if (auto w = r.optional(y, "walk")) {
    r.onlyKeys(w, "walk",
               {"single_support", "double_support", "step_height", "step_x", "step_y", "step_yaw",
                "zmp_edge", "duck", "margin", "clearance"});
    readGait(r, w, m->gait);
    if (r.optional(w, "margin")) {
      m->margin = r.number(w, "margin", 0, 0.1, "a clearance in metres in (0, 0.1]");
      if (m->margin <= 0) r.fail(w["margin"], "walk.margin", "a clearance in metres in (0, 0.1]");
    }
    if (r.optional(w, "clearance"))
      m->clearance = r.number(w, "clearance", 0, 1, "a clearance in metres in [0, 1]");
  }
  if (m->gait.zmp_edge >= 0.5 * m->feet[kLeft].sole_size.y())
    r.fail(y["walk"], "walk.zmp_edge", "less than half the sole width");
  return m;
}

}  // namespace glissade::model
