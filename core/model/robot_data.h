#pragma once
#include <Eigen/Geometry>
#include <vector>

#include "core/model/robot_model.h"

namespace glissade::model {

/// Per-thread workspace of the kinematics: everything the algorithms write.
struct RobotData {
  explicit RobotData(const RobotModel& model);

  std::vector<Eigen::Isometry3d> oMl;  ///< link poses in world (nlinks)
  std::vector<Eigen::Vector3d> axis;   ///< joint axes in world (nlinks; unused for 0-dof joints)
  std::vector<Eigen::Isometry3d> oMf;  ///< frame poses in world (nframes)
  std::vector<double> subtree_mass;    ///< mass of each link's subtree (nlinks)
  std::vector<Eigen::Vector3d>
      subtree_mc;  ///< mass-weighted com sum of each subtree, world (nlinks)
  Eigen::Vector3d com = Eigen::Vector3d::Zero();  ///< centre of mass, world
  double mass = 0;
};

}  // namespace glissade::model
