#include "core/constraints/projector.h"

#include <Eigen/Cholesky>
#include <cmath>

#include "core/model/configuration.h"
#include "core/model/kinematics.h"

namespace glissade::constraints {

Projector::Projector(model::RobotModelPtr model, std::vector<Level> levels,
                     ProjectorOptions options)
    : model_(std::move(model)), options_(options), data_(*model_) {
  setLevels(std::move(levels));
}

void Projector::setLevels(std::vector<Level> levels) {
  levels_ = std::move(levels);
  level_row_.clear();
  rows_.clear();
  int row = 0;
  for (const Level& level : levels_) {
    level_row_.push_back(row);
    for (const auto& c : level.constraints) {
      rows_.push_back(row);
      row += c->dim();
    }
  }
  level_row_.push_back(row);
  // Dofs that every level leaves alone are left out of the solve.
  const int nv = model_->nv;
  std::vector<int> fixed_by(nv, 0);
  for (const Level& level : levels_)
    for (int i : level.fixed_dofs) ++fixed_by[i];
  active_.clear();
  reduced_.assign(nv, -1);
  for (int i = 0; i < nv; ++i)
    if (levels_.empty() || fixed_by[i] < static_cast<int>(levels_.size())) {
      reduced_[i] = static_cast<int>(active_.size());
      active_.push_back(i);
    }
  e_.setZero(row);  // no reallocation when the size is unchanged
  J_.setZero(row, model_->nv);
}

void Projector::evaluate(const Eigen::VectorXd& q) {
  model::forwardKinematics(*model_, data_, q);
  model::centerOfMass(*model_, data_);
  size_t c = 0;
  for (const Level& level : levels_)
    for (const auto& con : level.constraints) {
      const int r = rows_[c++], m = con->dim();
      con->compute(*model_, data_, q, e_.segment(r, m), J_.middleRows(r, m));
    }
}

double Projector::levelMax(size_t l) const {
  const int r0 = level_row_[l], m = level_row_[l + 1] - r0;
  return m ? e_.segment(r0, m).cwiseAbs().maxCoeff() : 0.0;
}

double Projector::levelNorm(size_t l) const {
  return e_.segment(level_row_[l], level_row_[l + 1] - level_row_[l]).squaredNorm();
}

double Projector::maxRequired(std::string* worst) const {
  double best = -1;
  size_t c = 0;
  for (const Level& level : levels_) {
    for (const auto& con : level.constraints) {
      const int r = rows_[c++];
      if (!level.required || con->dim() == 0) continue;
      const double v = e_.segment(r, con->dim()).cwiseAbs().maxCoeff();
      if (v > best) {
        best = v;
        if (worst) *worst = con->name();
      }
    }
  }
  return std::max(best, 0.0);
}

void Projector::step(const std::vector<bool>& frozen, size_t last, Eigen::VectorXd& dv) {
  // Solved over the active dofs only (those some level may use): the walk's IK leaves the upper
  // body to its posture, which halves the matrices.
  const int na = static_cast<int>(active_.size());
  Eigen::MatrixXd N = Eigen::MatrixXd::Identity(na, na);
  for (int i = 0; i < na; ++i)
    if (frozen[active_[i]]) N(i, i) = 0;
  Eigen::VectorXd x = Eigen::VectorXd::Zero(na);
  const double lambda2 = options_.damping * options_.damping;
  const double soft_lambda2 = options_.soft_damping * options_.soft_damping;
  for (size_t l = 0; l <= last && l < levels_.size(); ++l) {
    const int r0 = level_row_[l], m = level_row_[l + 1] - r0;
    if (m == 0) continue;
    const Eigen::MatrixXd J = J_.middleRows(r0, m)(Eigen::all, active_);
    Eigen::MatrixXd A = J * N;
    for (int i : levels_[l].fixed_dofs)
      if (reduced_[i] >= 0) A.col(reduced_[i]).setZero();
    const Eigen::VectorXd rhs = -e_.segment(r0, m) - J * x;
    // Damped least squares: x = A^T (A A^T + lambda^2 I)^-1 rhs, and the null space shrinks by
    // A^T (A A^T + lambda^2 I)^-1 A (the projector onto A's row space, with directions of
    // singular value below lambda fading out instead of being cut). A's rows lie in N's range,
    // so N stays a projector (Siciliano and Slotine). m <= 16 rows: an m x m LDLT.
    // A soft level (a posture over many joints, rank-deficient by design) gets the stronger
    // soft damping, which keeps G well conditioned; nothing below the last level needs N.
    Eigen::MatrixXd G = A * A.transpose();
    G.diagonal().array() += levels_[l].required ? lambda2 : soft_lambda2;
    ldlt_.compute(G);
    x.noalias() += A.transpose() * ldlt_.solve(rhs);
    if (l < last && l + 1 < levels_.size()) N.noalias() -= A.transpose() * ldlt_.solve(A);
  }
  dv.setZero(model_->nv);
  dv(active_) = x;
}

ProjectionResult Projector::project(Eigen::VectorXd& q) {
  const model::RobotModel& m = *model_;
  model::clampToLimits(m, q);
  ProjectionResult res;
  evaluate(q);
  res.residual = maxRequired(nullptr);
  const double tol = options_.tolerance;
  std::vector<bool> frozen(m.nv, false);
  Eigen::VectorXd dv;
  int soft_steps = 0;
  while ((res.residual > tol || soft_steps < options_.soft_iterations) &&
         res.iterations < options_.max_iterations && !levels_.empty()) {
    ++res.iterations;
    // Levels up to the first unmet required one: lower levels wait until it is met, so a far
    // low-priority target cannot swamp the step (a cascade of Newton solves). With every
    // required level met, a soft-iteration step takes all levels down to the last.
    size_t k = 0;
    while (k < levels_.size() && (!levels_[k].required || levelMax(k) <= tol)) ++k;
    const bool soft = k == levels_.size();
    size_t last_required = 0;
    for (size_t l = 0; l < levels_.size(); ++l)
      if (levels_[l].required) last_required = l;
    const size_t solve_to = options_.cascade ? k : last_required;
    if (soft) {
      k = levels_.size() - 1;
      if (levels_[k].required) break;  // nothing soft below: done
      ++soft_steps;
    }
    // Freeze joints at a limit that the step would push outward, then solve again.
    std::fill(frozen.begin(), frozen.end(), false);
    for (int pass = 0; pass < 3; ++pass) {
      step(frozen, soft ? levels_.size() - 1 : solve_to, dv);
      bool changed = false;
      for (const auto& link : m.links) {
        if (link.idx_v < 0 || link.joint_type == model::JointType::FreeFlyer) continue;
        const double x = q[link.idx_q], d = dv[link.idx_v];
        if (frozen[link.idx_v]) continue;
        if ((x <= m.lower[link.idx_q] + 1e-12 && d < 0) ||
            (x >= m.upper[link.idx_q] - 1e-12 && d > 0)) {
          frozen[link.idx_v] = true;
          changed = true;
        }
      }
      if (!changed) break;
    }
    // Cascade: a lexicographic line search, the first unmet required level must decrease while
    // the met levels above it stay within a linearisation slack (restored by the next
    // iteration, which then starts from them), so an infeasible low-priority task never trades
    // away stability; the last iterations allow no slack, so the upper levels end met. Without
    // cascade (feasible, nearby targets): the required levels' summed squares must decrease.
    // A soft step must lower the soft level and keep the required ones within the slack (the
    // next iterations meet them again).
    auto requiredNorm = [&] {
      double sum = 0;
      for (size_t l = 0; l < levels_.size(); ++l)
        if (levels_[l].required) sum += levelNorm(l);
      return sum;
    };
    const bool lexicographic = options_.cascade || soft;
    const double current = lexicographic ? levelNorm(k) : requiredNorm();
    const double slack = res.iterations + 3 > options_.max_iterations ? tol : 1e-3;
    double alpha = 1;
    bool accepted = false;
    Eigen::VectorXd trial;
    if (soft && options_.soft_gain > 0) {
      // A fixed fraction of the soft step, always taken: a smooth first-order pull toward the
      // posture (an accept-or-reject line search would make the motion jerk); the required
      // levels are met again by the next iterations.
      q = model::integrate(m, q, options_.soft_gain * dv);
      model::clampToLimits(m, q);
      evaluate(q);
      res.residual = maxRequired(nullptr);
      continue;
    }
    for (int b = 0; b <= options_.max_backtracks; ++b, alpha *= 0.5) {
      trial = model::integrate(m, q, alpha * dv);
      model::clampToLimits(m, trial);
      evaluate(trial);
      bool ok = (lexicographic ? levelNorm(k) : requiredNorm()) < current * (1 - 1e-4 * alpha);
      for (size_t l = 0; l < k && ok && lexicographic; ++l)
        ok = !levels_[l].required || levelMax(l) <= slack;
      if (ok) {
        q = trial;
        accepted = true;
        break;
      }
    }
    if (!accepted) {
      evaluate(q);  // restore e_ at q
      break;
    }
    res.residual = maxRequired(nullptr);
  }
  res.residual = maxRequired(&res.worst);
  res.success = res.residual <= options_.tolerance;
  return res;
}

double Projector::residual(const Eigen::VectorXd& q, std::string* worst) {
  evaluate(q);
  return maxRequired(worst);
}

std::vector<double> Projector::levelResiduals() const {
  std::vector<double> out;
  for (size_t l = 0; l < levels_.size(); ++l) out.push_back(levelMax(l));
  return out;
}

Eigen::VectorXd Projector::errors(const Eigen::VectorXd& q) {
  evaluate(q);
  return e_;
}

}  // namespace glissade::constraints
