#pragma once
#include <Eigen/Core>
#include <vector>

#include "core/sim/mj_world.h"
#include "core/walk/walk_trajectory.h"

namespace glissade::sim {

/// The planned walk in MuJoCo's coordinates, sample by sample.
struct PlannedMotion {
  std::vector<Eigen::VectorXd> qpos, qvel;  ///< (m->nq), (m->nv): velocities by central differences
  std::vector<Eigen::VectorXd> torque;      ///< (m->nv) joint torques that produce the motion
};

/// Inverse dynamics of the plan (mj_inverse): tau = M(q) qdd + c(q, qd) - sum J_f^T w_f, where the sole wrenches
/// w_f carry what the floating base needs (the first six rows, which no motor drives). In single
/// support the stance wrench is that alone; in double support it is shared by the weighted least
/// norm that gives each sole the share the planned ZMP implies (alpha for the left sole, from
/// where the ZMP lies between the sole centres; Kajita et al. 2014, ch. 3 use the same ratio).
PlannedMotion plannedMotion(MjWorld& world, const walk::WalkTrajectory& walk,
                            const std::vector<Eigen::Vector2d>& zmp, bool feedforward);

}  // namespace glissade::sim
