#pragma once
#include <Eigen/Core>
#include <array>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "core/collision/collision_model.h"
#include "core/model/robot_model.h"
#include "core/sim/mjcf.h"
#include "core/walk/walk_trajectory.h"

namespace glissade::sim {

/// How the walk is replayed: the world, the joint servos and the verdict's bands.
struct SimOptions : WorldOptions {
  /// Each actuated joint is a PD servo of this bandwidth on the inertia it moves: kp = I w^2,
  /// kd = 2 zeta I w (w = 2 pi servo_hz), with I the inertia about the joint axis of what the
  /// joint carries at the first configuration: its subtree, or for a leg joint the larger of
  /// its subtree and the rest of the robot (which it holds up in stance), plus the armature.
  /// With the feed-forward exact, the servos only correct errors, and low gains do it best:
  /// stiff servos in the closed chain of double support fight each other. Over seeds 1-10 of
  /// the three shipped scenes, 2 Hz kept all 30 walks up (CoP within 1.2 cm rms of the ZMP);
  /// 4 Hz let two touch an obstacle; legs with only their subtree's inertia at 8 Hz fell in 19.
  /// 2 Hz is still three times the walk's pendulum frequency sqrt(g / zc) / 2 pi (0.6 Hz).
  double servo_hz = 2;
  double damping_ratio = 1;
  bool feedforward = true;  ///< add the planned motion's inverse-dynamics torques
  /// Clamp each joint's torque at its URDF effort limit (a motor that saturates) where the
  /// profile publishes them (effort_limits: published); `saturate` clamps placeholders too.
  /// Unclamped, the torques are applied whole and their peaks reported against the limits.
  bool limits = true;
  bool saturate = false;
  /// A clamped walk fails when a joint asks for more than its limit for longer than this (s):
  /// 20 ms, the touch-down impact's length at 1 ms steps (a harmonic drive's compliance and
  /// the motor's short-time rating take it); longer, the motor stalls where the plan needs it.
  double spike = 0.02;
  double hold = 1.0;  ///< s simulated after the walk ends, holding its last posture
  /// Fallen: the base this far below its planned height (m), or its vertical axis this far from
  /// the planned one (rad).
  double fall_height = 0.15;
  double fall_tilt = 0.5;
};

struct ObstacleContact {
  double t = 0;
  std::string link, obstacle;
  double depth = 0;  ///< deepest penetration seen between the two (m)
};

struct JointTorque {
  std::string joint;
  double peak = 0;  ///< largest |torque| the servo asked for (N m or N)
  double limit = std::numeric_limits<double>::infinity();  ///< URDF effort
  double saturated = 0;     ///< longest stretch asking more than the limit (s)
  double saturated_at = 0;  ///< when that stretch began (walk time)
};

struct SimSample {
  double t = 0;
  Eigen::VectorXd q;                              ///< simulated configuration (nq)
  Eigen::Vector2d cop = Eigen::Vector2d::Zero();  ///< measured centre of pressure
  Eigen::Vector2d zmp = Eigen::Vector2d::Zero();  ///< the plan's multibody ZMP at t
  std::array<double, 2> force = {0, 0};           ///< vertical force on each sole (N)
};

struct SimResult {
  bool fell = false;
  double fell_at = -1;  ///< walk time, as every time here
  /// The step diverged (MuJoCo found a bad acceleration and would reset the state): counted
  /// as a fall at that time.
  bool diverged = false;
  int dropped_contacts = 0;               ///< steps whose contacts overflowed MuJoCo's list
  double duration = 0;                    ///< simulated time (s)
  double wall_seconds = 0;                ///< time it took
  double max_base_position_error = 0;     ///< m, against the plan
  double max_base_orientation_error = 0;  ///< rad
  double max_slip = 0;  ///< largest horizontal drift of a loaded supporting sole (m)
  double cop_zmp_rms = 0, cop_zmp_max = 0;  ///< measured CoP against the planned ZMP (m)
  std::vector<ObstacleContact> contacts;    ///< first touch of each link-obstacle pair
  std::vector<JointTorque> torques;         ///< per actuated joint
  std::vector<SimSample> samples;           ///< one per planned sample
  /// The largest peak / limit ratio and its joint.
  std::pair<double, std::string> maxTorqueRatio() const;
  bool clamped = false;  ///< torques were clamped at the limits (SimOptions limits, saturate)
  double spike = 0;      ///< SimOptions spike
  /// The joint that stayed over its limit longest, when clamped and longer than the spike.
  const JointTorque* saturation() const;
  bool ok() const { return !fell && contacts.empty() && saturation() == nullptr; }
};

/// Replays a walk in MuJoCo (Todorov et al. 2012): the robot from buildMjcf starts at rest in
/// the walk's first configuration and its servos track the walk's joint trajectory; contacts,
/// friction and the arms' inertia are the simulator's. `progress` gets the simulated share and
/// returns false to stop early. Throws std::runtime_error with MuJoCo's message when the model
/// does not compile.
SimResult simulateWalk(const model::RobotModel& robot,
                       const std::vector<collision::Obstacle>& obstacles,
                       const walk::WalkTrajectory& walk, const SimOptions& options = {},
                       const std::function<bool(double)>& progress = {});

}  // namespace glissade::sim
