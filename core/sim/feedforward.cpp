#include "core/sim/feedforward.h"

#include <Eigen/Dense>
#include <algorithm>

namespace glissade::sim {

namespace {

using MatX = Eigen::Matrix<mjtNum, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

// Share of the weight on the left sole: where the ZMP lies between the two sole centres.
double leftShare(const walk::WalkSample& s, const Eigen::Vector2d& zmp, const Eigen::Vector2d& l,
                 const Eigen::Vector2d& r) {
  if (s.support == walk::Support::kLeft) return 1;
  if (s.support == walk::Support::kRight) return 0;
  const Eigen::Vector2d d = l - r;
  const double a = d.squaredNorm() > 1e-12 ? (zmp - r).dot(d) / d.squaredNorm() : 0.5;
  return std::clamp(a, 0.01, 0.99);
}

Eigen::VectorXd inverseDynamics(MjWorld& w, const walk::WalkSample& s, const Eigen::Vector2d& zmp,
                                const Eigen::VectorXd& qacc) {
  const mjModel* m = w.m;
  mjData* d = w.d;
  const int nv = m->nv;
  std::copy(qacc.data(), qacc.data() + nv, d->qacc);
  mj_fwdPosition(m, d);
  mj_fwdVelocity(m, d);
  Eigen::VectorXd tau(nv);
  mj_rne(m, d, 1, tau.data());
  for (int i = 0; i < nv; ++i) tau[i] += m->dof_armature[i] * qacc[i];  // rne leaves it out
  // Sole Jacobians (6 x nv, linear over angular) and their base columns.
  std::array<MatX, 2> J;
  std::array<Eigen::Vector2d, 2> centre;
  for (int f : {0, 1}) {
    Eigen::Vector3d c = w.soleCenter(d, f);
    centre[f] = c.head<2>();
    J[f].resize(6, nv);
    mj_jac(m, d, J[f].data(), J[f].data() + 3 * nv, c.data(), w.foot_body[f]);
  }
  const double a = leftShare(s, zmp, centre[0], centre[1]);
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
  out.qvel.assign(n, Eigen::VectorXd::Zero(m->nv));
  for (size_t k = 0; n > 1 && k < n; ++k) {
    const size_t a = k == 0 ? 0 : k - 1, b = std::min(k + 1, n - 1);
    mj_differentiatePos(m, out.qvel[k].data(), static_cast<double>(b - a) * walk.dt,
                        out.qpos[a].data(), out.qpos[b].data());
  }
  out.torque.assign(n, Eigen::VectorXd::Zero(m->nv));
  if (!feedforward) return out;
  for (size_t k = 0; k < n; ++k) {
    const size_t a = k == 0 ? 0 : k - 1, b = std::min(k + 1, n - 1);
    const Eigen::VectorXd qacc =
        b > a
            ? Eigen::VectorXd((out.qvel[b] - out.qvel[a]) / (static_cast<double>(b - a) * walk.dt))
            : Eigen::VectorXd::Zero(m->nv);
    std::copy(out.qpos[k].data(), out.qpos[k].data() + m->nq, w.d->qpos);
    std::copy(out.qvel[k].data(), out.qvel[k].data() + m->nv, w.d->qvel);
    out.torque[k] = inverseDynamics(w, walk.samples[k], zmp[k], qacc);
  }
  return out;
}

}  // namespace glissade::sim
