#include "core/model/gait.h"

#include <cmath>

#include "core/model/configuration.h"
#include "core/model/kinematics.h"
#include "core/model/yaml_util.h"

namespace glissade::model {

double legLength(const RobotModel& m) {
  const Foot& foot = m.feet[kLeft];
  RobotData d(m);
  Eigen::VectorXd q = neutral(m);
  forwardKinematics(m, d, q);
  // The hip: the link of the chain root..foot just below the root.
  int hip = foot.link;
  while (hip >= 0 && m.links[hip].parent > 0) hip = m.links[hip].parent;
  if (hip < 0) return 0;
  return (d.oMf[foot.frame].translation() - d.oMl[hip].translation()).norm();
}

Gait derivedGait(const RobotModel& m) {
  RobotData d(m);
  forwardKinematics(m, d, m.half_sitting);
  const double zc = centerOfMass(m, d).z();
  const Eigen::Vector3d spacing =
      d.oMf[m.feet[kLeft].frame].inverse() * d.oMf[m.feet[kRight].frame].translation();
  const double L = legLength(m), w = std::abs(spacing.y());
  const double pendulum = std::sqrt(std::max(zc, 0.0) / 9.81);
  Gait g;
  g.single_support = 2.6 * pendulum;
  g.double_support = 0.35 * pendulum;
  g.step_height = 0.07 * L;
  g.step_x = Eigen::Vector2d(-0.28 * L, 0.28 * L);
  g.step_y = Eigen::Vector2d(-w - 0.085 * L, -w + 0.085 * L);
  g.step_yaw = Eigen::Vector2d(-M_PI / 4, 0.1);
  g.zmp_edge = m.feet[kLeft].sole_size.y() / 7;
  // A person ducks under a low beam by about this (a knee bend that leaves the stride whole).
  g.duck = 0.15 * L;
  return g;
}

void readGait(const YamlReader& r, const YAML::Node& w, Gait& g) {
  const std::string seconds = "a positive number of seconds, at most 10";
  auto positive = [&](const char* key, double hi, const std::string& expected, double& out) {
    if (!r.optional(w, key)) return;
    const double v = r.number(w, key);
    if (!(v > 0 && v <= hi)) r.fail(w[key], key, expected + ", got " + std::to_string(v));
    out = v;
  };
  positive("single_support", 10, seconds, g.single_support);
  positive("double_support", 10, seconds, g.double_support);
  positive("step_height", 0.5, "a height in metres in (0, 0.5]", g.step_height);
  auto range = [&](const char* key, double lo, double hi, bool (*ok)(const Eigen::Vector2d&),
                   const std::string& expected, Eigen::Vector2d& out) {
    if (!r.optional(w, key)) return;
    const Eigen::Vector2d v = r.vector(w, key, 2, lo, hi, expected);
    if (!(v[0] < v[1] && ok(v))) r.fail(w[key], key, expected);
    out = v;
  };
  range(
      "step_x", -2, 2, [](const Eigen::Vector2d& v) { return v[0] <= 0 && v[1] > 0; },
      "[min, max] forward reach of a step in metres, min <= 0 < max, within 2 m", g.step_x);
  range(
      "step_y", -2, 2, [](const Eigen::Vector2d& v) { return v[1] < 0; },
      "[min, max] lateral place of the right foot from the left in metres, both negative",
      g.step_y);
  range(
      "step_yaw", -M_PI, M_PI, [](const Eigen::Vector2d& v) { return v[0] <= 0 && v[1] >= 0; },
      "[min, max] turn of a step in radians, min <= 0 <= max, within [-pi, pi]", g.step_yaw);
  if (r.optional(w, "zmp_edge")) g.zmp_edge = r.number(w, "zmp_edge", 0, 0.5, "metres in [0, 0.5]");
  if (r.optional(w, "duck")) g.duck = r.number(w, "duck", 0, 0.5, "metres in [0, 0.5]");
}

}  // namespace glissade::model
