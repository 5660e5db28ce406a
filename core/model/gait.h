#pragma once
#include <Eigen/Core>

namespace YAML {
class Node;
}

namespace glissade::model {

struct RobotModel;
class YamlReader;

/// A robot's walking gait: the profile's `walk:` keys, each defaulting to a value derived from
/// the robot's own dimensions (derivedGait). A scene's `walk:` may override any of them.
struct Gait {
  double single_support = 0;  ///< s
  double double_support = 0;  ///< s
  double step_height = 0;     ///< m
  /// Where the next right foot may land in the left sole's frame (mirrored for the left foot):
  /// forward x, lateral y (negative: to the right) in metres, yaw in radians.
  Eigen::Vector2d step_x = Eigen::Vector2d::Zero();
  Eigen::Vector2d step_y = Eigen::Vector2d::Zero();
  Eigen::Vector2d step_yaw = Eigen::Vector2d::Zero();
  double zmp_edge = 0;  ///< short steps keep the ZMP this far from the sole's inner edge (m)
  /// How far the CoM may sink below its standing height to pass under something, knees bent
  /// (m); the walk keeps the CoM at the sliding path's height (0: it stays at the start's).
  double duck = 0;
};

/// Leg length L: from the first joint of the left leg below the root to the sole centre with
/// every joint at zero (straight legs), in metres.
double legLength(const RobotModel& m);

/// The gait scaled from HRP-2's (Dalibard et al. 2011; ../shared/FACTS.md: L = 0.705 m, strides
/// 0.2 m, steps 0.75 + 0.1 s, soles 0.14 m wide) by the robot's leg length L, half-sitting foot
/// spacing w, sole width b and CoM height zc: step_x = +-0.28 L, step_y = -w -+ 0.085 L,
/// step_yaw = [-pi/4, 0.1], step_height = 0.07 L, single support 2.6 sqrt(zc/g) and double
/// support 0.35 sqrt(zc/g) (pendulum time), zmp_edge = b / 7, duck = 0.15 L.
Gait derivedGait(const RobotModel& m);

/// Reads the gait keys of a `walk:` map into g (those present; others kept), failing with the
/// file, line and what was expected. The caller checks the map has no other keys.
void readGait(const YamlReader& r, const YAML::Node& walk, Gait& g);

}  // namespace glissade::model
