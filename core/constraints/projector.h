#pragma once
#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/constraints/constraint.h"

namespace glissade::constraints {

/// One priority level of the projector.
struct Level {
  std::vector<ConstraintPtr> constraints;
  /// Required levels must reach the tolerance; a soft level (a posture task) is only followed
  /// in the null space of the levels above, while a required level below it is unmet, and never
  /// decides success.
  bool required = true;
  /// Velocity indices this level may not use (its Jacobian columns are dropped); a lower level
  /// moves them, and the next iterations restore this level with the others. The walk's IK
  /// meets feet and CoM with the legs alone, so the upper body is free to follow its posture.
  std::vector<int> fixed_dofs = {};
};

struct ProjectorOptions {
  double tolerance = 1e-6;  ///< success: max |e| over required levels below this
  int max_iterations = 40;
  double damping = 1e-6;       ///< Tikhonov damping of each required level's pseudo-inverse
  double soft_damping = 1e-2;  ///< and of soft levels
  int max_backtracks = 8;      ///< line search halvings
  /// Steps taken for a soft last level once the required ones are met (an IK posture task).
  int soft_iterations = 0;
  /// When > 0, each soft step is this fraction of the full step, always taken (no line search).
  double soft_gain = 0;
  /// Solve only down to the first unmet required level (robust when a low level is far or
  /// infeasible, as a hand target can be); false solves every level each iteration (an IK
  /// stack tracking nearby targets converges in one or two iterations that way).
  bool cascade = true;
};

struct ProjectionResult {
  bool success = false;
  int iterations = 0;
  double residual = 0;  ///< max |e| over required levels at the returned configuration
  std::string worst;    ///< name of the constraint holding that residual
};

/// Hierarchical Newton-Raphson: each iteration solves the levels down to the first unmet
/// required one, each in the null space of the levels above (Siciliano and Slotine 1991) with
/// damped pseudo-inverses (an LDLT of each level's damped Gram matrix), then backtracks
/// lexicographically: the first unmet required level must decrease and the met ones above it stay
/// met. Joints stay within limits: a joint at a limit that the step pushes outward is frozen for
/// that step. Holds scratch data: one per thread.
class Projector {
 public:
  Projector(model::RobotModelPtr model, std::vector<Level> levels, ProjectorOptions options = {});

  /// Replaces the levels, keeping the scratch data (an IK that changes its targets every sample).
  void setLevels(std::vector<Level> levels);

  /// Projects q in place (q stays within limits whatever the outcome).
  ProjectionResult project(Eigen::VectorXd& q);
  /// Max |e| over required levels at q, and the constraint holding it.
  double residual(const Eigen::VectorXd& q, std::string* worst = nullptr);
  /// Residual vector of every constraint of every level at q, in order (for reports).
  Eigen::VectorXd errors(const Eigen::VectorXd& q);
  /// Max |e| of each level at the configuration last projected or evaluated.
  std::vector<double> levelResiduals() const;

  const std::vector<Level>& levels() const { return levels_; }
  const ProjectorOptions& options() const { return options_; }
  const model::RobotModel& model() const { return *model_; }

 private:
  // Fills e_ and J_ at q.
  void evaluate(const Eigen::VectorXd& q);
  double levelMax(size_t level) const;   // max |e| of a level
  double levelNorm(size_t level) const;  // |e|^2 of a level
  double maxRequired(std::string* worst) const;
  void step(const std::vector<bool>& frozen, size_t last, Eigen::VectorXd& dv);

  model::RobotModelPtr model_;
  std::vector<Level> levels_;
  ProjectorOptions options_;
  model::RobotData data_;
  std::vector<int> level_row_;  // first row of each level in e_ (size levels + 1)
  std::vector<int> rows_;       // first row of each constraint, flattened over levels
  std::vector<int> active_;     // dofs some level may move
  std::vector<int> reduced_;    // each dof's index among them, -1 if none
  Eigen::VectorXd e_;
  Eigen::MatrixXd J_;
  Eigen::LDLT<Eigen::MatrixXd> ldlt_;
};

}  // namespace glissade::constraints
