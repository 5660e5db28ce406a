#include "core/model/static_load.h"

#include <Eigen/Geometry>
#include <cmath>

namespace glissade::model {

Eigen::VectorXd upperBodyLoad(const RobotModel& m, const RobotData& d) {
  const Eigen::Vector3d g(0, 0, -9.81);
  const std::vector<bool> leg = m.onFootChains();
  Eigen::VectorXd tau = Eigen::VectorXd::Zero(m.nv);
  for (size_t l = 0; l < m.links.size(); ++l) {
    const auto [dof, ratio] = m.jointDriver(static_cast<int>(l));
    if (dof < 0 || leg[l] || m.links[l].joint_type == JointType::FreeFlyer) continue;
    const Eigen::Vector3d arm = d.subtree_mc[l] - d.subtree_mass[l] * d.oMl[l].translation();
    // A prismatic joint carries the weight's share along its axis, a revolute one its moment.
    const double t = m.links[l].joint_type == JointType::Prismatic
                         ? -d.axis[l].dot(d.subtree_mass[l] * g)
                         : -d.axis[l].dot(arm.cross(g));
    tau[dof] += ratio * t;
  }
  return tau;
}

double upperBodyLoadRatio(const RobotModel& m, const RobotData& d, int* worst) {
  const Eigen::VectorXd tau = upperBodyLoad(m, d);
  double most = 0;
  for (int i = 0; i < m.nv; ++i) {
    const double e = m.effort_limit[i];
    if (!std::isfinite(e) || e <= 0) continue;
    const double r = std::abs(tau[i]) / e;
    if (r > most) {
      most = r;
      if (worst) *worst = i;
    }
  }
  return most;
}

}  // namespace glissade::model
