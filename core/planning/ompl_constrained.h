#pragma once
// OMPL's own constrained planning (Kingston, Moll and Kavraki 2018) on stage 1's problem, as a
// baseline beside Glissade's manifold: the same constraints, validity, goals and RRTConnect.
#include <Eigen/Core>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <ompl/base/Constraint.h>

#include "core/planning/manifold.h"
#include "core/planning/ompl_space.h"
#include "core/planning/sliding_planner.h"

namespace glissade::planning {

/// The manifold's required constraints as an ompl::base::Constraint over the configuration in
/// ambient coordinates (nq: the free flyer's position and quaternion as numbers), plus the
/// quaternion's unit norm. The Jacobian maps ours (in the body-twist tangent, nv columns)
/// through the derivative of the twist with respect to the ambient coordinates.
class StabilityConstraint : public ompl::base::Constraint {
 public:
  explicit StabilityConstraint(Manifold& manifold);
  void function(const Eigen::Ref<const Eigen::VectorXd>& x,
                Eigen::Ref<Eigen::VectorXd> out) const override;
  void jacobian(const Eigen::Ref<const Eigen::VectorXd>& x,
                Eigen::Ref<Eigen::MatrixXd> out) const override;

 private:
  void evaluate(const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::VectorXd& e,
                Eigen::MatrixXd* J) const;
  Manifold& manifold_;
  int rows_;
};

/// Rows of StabilityConstraint: the manifold's required constraints and the quaternion norm.
int constraintRows(Manifold& manifold);

struct ConstrainedSearch {
  bool solved = false;
  std::string message;
  std::vector<Eigen::VectorXd> path;  ///< OMPL's solution, interpolated along its geodesics
  int tree_nodes = 0;
};

/// RRTConnect in OMPL's constrained space `kind` (one of the kOmpl* searches; kGlissade is
/// std::invalid_argument) from start to any of the goals. Projected is seeded (its ambient
/// sampler draws from `seed`); the atlas spaces also draw from OMPL's process-wide generator,
/// so only a process's first run of them repeats.
ConstrainedSearch searchConstrained(Search kind, Manifold& manifold, const SamplingRegion& region,
                                    const Eigen::VectorXd& start,
                                    const std::vector<Eigen::VectorXd>& goals, double range,
                                    unsigned seed, const std::function<bool()>& stop);

}  // namespace glissade::planning
