#pragma once
#include <mujoco/mujoco.h>

#include <Eigen/Core>
#include <array>
#include <vector>

#include "core/collision/collision_model.h"
#include "core/model/robot_model.h"
#include "core/sim/mjcf.h"

namespace glissade::sim {

/// A compiled MuJoCo model of a robot among obstacles, with the maps between its indices and ours.
struct MjWorld {
  MjWorld(const model::RobotModel& robot, const std::vector<collision::Obstacle>& obstacles,
          const WorldOptions& options);
  ~MjWorld();
  MjWorld(const MjWorld&) = delete;
  MjWorld& operator=(const MjWorld&) = delete;

  /// Our configuration (free flyer [x y z qx qy qz qw], joints) as MuJoCo's qpos (quaternion
  /// w first, mimic joints from their masters).
  void toQpos(const Eigen::VectorXd& q, mjtNum* qpos) const;
  Eigen::VectorXd fromQpos(const mjtNum* qpos) const;
  /// Centre of a sole in the world, from d's body poses.
  Eigen::Vector3d soleCenter(const mjData* data, int side) const;

  const model::RobotModel& robot;
  mjModel* m = nullptr;
  mjData* d = nullptr;
  std::vector<int> link_of_body;      ///< per MuJoCo body, -1 for the world
  std::vector<int> obstacle_of_geom;  ///< per MuJoCo geom, -1 if not an obstacle
  std::vector<int> qpos_of_link;      ///< per link with a moving joint (mimics too), else -1
  std::vector<int> dof_of_link;
  std::array<int, 2> foot_body = {-1, -1};  ///< -1 for a robot without a humanoid profile
  int floor_geom = -1;
};

}  // namespace glissade::sim
