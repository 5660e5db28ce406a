#include "core/sim/feedforward.h"

#include <Eigen/Dense>
#include <algorithm>

#include "core/walk/joint_torques.h"

namespace glissade::sim {

namespace {

using MatX = Eigen::Matrix<mjtNum, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

Eigen::VectorXd inverseDynamics(MjWorld& w, const walk::WalkSample& s, const Eigen::Vector2d& zmp,
                                const Eigen::VectorXd& qacc) {
  const mjModel* m = w.m;
  mjData* d = w.d;
  const int nv = m->nv;
  std::copy(qacc.data(), qacc.data() + nv, d->qacc);
  // M qacc + bias, armature in M; no contact or equality forces: the soles' wrenches follow.
  const int flags = w.m->opt.disableflags;
  w.m->opt.disableflags |= mjDSBL_CONSTRAINT;
  mj_inverse(w.m, d);
  w.m->opt.disableflags = flags;
  Eigen::VectorXd tau = Eigen::Map<const Eigen::VectorXd>(d->qfrc_inverse, nv);
  // Sole Jacobians (6 x nv, linear over angular) and their base columns.
  std::array<MatX, 2> J;
  std::array<Eigen::Vector2d, 2> centre;
  for (int f : {0, 1}) {
    Eigen::Vector3d c = w.soleCenter(d, f);
    centre[f] = c.head<2>();
    J[f].resize(6, nv);
    mj_jac(m, d, J[f].data(), J[f].data() + 3 * nv, c.data(), w.foot_body[f]);
  }
  const double a = walk::leftSoleShare(s.support, zmp, centre[0], centre[1]);
  const std::array<double, 2> share = {a, 1 - a};
  // Weighted least norm: minimise sum |w_f|^2 / share_f subject to sum B_f^T w_f = tau_base.
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(6, 12);
  Eigen::VectorXd winv(12);
  for (int f : {0, 1}) {
    A.block(0, 6 * f, 6, 6) = J[f].leftCols(6).transpose();
    winv.segment(6 * f, 6).setConstant(share[f]);
  }
  const Eigen::MatrixXd AW = A * winv.asDiagonal();
  const Eigen::VectorXd wrench =
      winv.asDiagonal() * A.transpose() * (AW * A.transpose()).ldlt().solve(tau.head(6));
  for (int f : {0, 1}) tau -= J[f].transpose() * wrench.segment(6 * f, 6);
  return tau;
}

}  // namespace

PlannedMotion plannedMotion(MjWorld& w, const walk::WalkTrajectory& walk,
                            const std::vector<Eigen::Vector2d>& zmp, bool feedforward) {
  const mjModel* m = w.m;
  const size_t n = walk.samples.size();
  PlannedMotion out;
  out.qpos.assign(n, Eigen::VectorXd::Zero(m->nq));
  for (size_t k = 0; k < n; ++k) w.toQpos(walk.samples[k].q, out.qpos[k].data());
  // Velocities between samples; a sample's velocity is the mean of its two, its acceleration
  // their difference (an end sample takes its neighbour's).
  std::vector<Eigen::VectorXd> half(n > 1 ? n - 1 : 0, Eigen::VectorXd::Zero(m->nv));
  for (size_t k = 0; k + 1 < n; ++k)
    mj_differentiatePos(m, half[k].data(), walk.dt, out.qpos[k].data(), out.qpos[k + 1].data());
  out.qvel.assign(n, Eigen::VectorXd::Zero(m->nv));
  for (size_t k = 0; n > 1 && k < n; ++k)
    out.qvel[k] = k == 0 ? half[0] : k + 1 == n ? half[n - 2] : 0.5 * (half[k - 1] + half[k]);
  out.torque.assign(n, Eigen::VectorXd::Zero(m->nv));
  if (!feedforward) return out;
  for (size_t k = 0; k < n; ++k) {
    const size_t c = n < 3 ? 0 : std::clamp<size_t>(k, 1, n - 2);
    const Eigen::VectorXd qacc =
        n < 3 ? Eigen::VectorXd::Zero(m->nv) : Eigen::VectorXd((half[c] - half[c - 1]) / walk.dt);
    std::copy(out.qpos[k].data(), out.qpos[k].data() + m->nq, w.d->qpos);
    std::copy(out.qvel[k].data(), out.qvel[k].data() + m->nv, w.d->qvel);
    out.torque[k] = inverseDynamics(w, walk.samples[k], zmp[k], qacc);
  }
  return out;
}

}  // namespace glissade::sim
