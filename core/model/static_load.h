#pragma once
#include <Eigen/Core>

#include "core/model/robot_data.h"

namespace glissade::model {

/// The joints that hold the upper body up (every dof off the feet's chains) carry, standing
/// still, the weight of what lies beyond them: tau_j = a_j . ((c_j - p_j) x M_j g), with c_j
/// and M_j the subtree's centre of mass and mass and p_j, a_j the joint's origin and axis. It
/// does not depend on how the floor's wrench is shared between the soles, so stage 1 can bound
/// it (issue 41). A mimic joint's torque goes to its master by its multiplier. Returns the
/// per-dof torques (nv; zero on the legs and the free flyer). d must hold forwardKinematics and
/// centerOfMass of the configuration.
Eigen::VectorXd upperBodyLoad(const RobotModel& m, const RobotData& d);

/// The largest |upperBodyLoad| / effort limit; 0 without limits. worst gets its dof.
double upperBodyLoadRatio(const RobotModel& m, const RobotData& d, int* worst = nullptr);

}  // namespace glissade::model
