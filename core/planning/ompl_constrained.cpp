#include "core/planning/ompl_constrained.h"

#include <ompl/base/ConstrainedSpaceInformation.h>
#include <ompl/base/goals/GoalStates.h>
#include <ompl/base/samplers/UniformValidStateSampler.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/constraint/AtlasStateSpace.h>
#include <ompl/base/spaces/constraint/ProjectedStateSpace.h>
#include <ompl/base/spaces/constraint/TangentBundleStateSpace.h>
#include <ompl/datastructures/NearestNeighborsLinear.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>

#include <cmath>
#include <stdexcept>

#include "core/model/configuration.h"
#include "core/model/kinematics.h"

namespace glissade::planning {

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace {

// The configuration with its quaternion normalised: the constraints read a rotation.
Eigen::VectorXd normalised(const model::RobotModel& m, const Eigen::Ref<const Eigen::VectorXd>& x) {
  Eigen::VectorXd q = x;
  if (m.free_flyer) q.segment<4>(3).normalize();
  return q;
}

// A RealVectorStateSampler drawing from its own seed (OMPL's draws from a process-wide one).
class SeededSampler : public ob::RealVectorStateSampler {
 public:
  SeededSampler(const ob::StateSpace* space, unsigned seed) : RealVectorStateSampler(space) {
    rng_.setLocalSeed(seed);
  }
};

class Validity : public ob::StateValidityChecker {
 public:
  Validity(const ob::SpaceInformationPtr& si, Manifold& mf, const SamplingRegion& region)
      : StateValidityChecker(si), mf_(mf), region_(region) {}
  bool isValid(const ob::State* s) const override {
    const Eigen::VectorXd q =
        normalised(mf_.robot(), *s->as<ob::ConstrainedStateSpace::StateType>());
    if (!model::withinLimits(mf_.robot(), q, 1e-6)) return false;
    const double yaw = model::baseYaw(q);
    if (yaw < region_.yaw_lo || yaw > region_.yaw_hi) return false;
    if (q[0] < region_.lo.x() || q[0] > region_.hi.x() || q[1] < region_.lo.y() ||
        q[1] > region_.hi.y())
      return false;
    return mf_.valid(q);
  }

 private:
  Manifold& mf_;
  const SamplingRegion& region_;
};

}  // namespace

int constraintRows(Manifold& manifold) {
  int rows = manifold.robot().free_flyer ? 1 : 0;  // the quaternion's norm
  for (const auto& level : manifold.projector().levels())
    if (level.required)
      for (const auto& c : level.constraints) rows += c->dim();
  return rows;
}

StabilityConstraint::StabilityConstraint(Manifold& manifold)
    : ob::Constraint(manifold.robot().nq, constraintRows(manifold),
                     manifold.projector().options().tolerance),
      manifold_(manifold),
      rows_(constraintRows(manifold)) {}

void StabilityConstraint::evaluate(const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::VectorXd& e,
                                   Eigen::MatrixXd* J) const {
  const model::RobotModel& m = manifold_.robot();
  const Eigen::VectorXd q = normalised(m, x);
  model::RobotData d(m);
  model::forwardKinematics(m, d, q);
  model::centerOfMass(m, d);
  e.setZero(rows_);
  Eigen::MatrixXd Jt = Eigen::MatrixXd::Zero(rows_, m.nv);
  int r = 0;
  for (const auto& level : manifold_.projector().levels()) {
    if (!level.required) continue;
    for (const auto& c : level.constraints) {
      c->compute(m, d, q, e.segment(r, c->dim()), Jt.middleRows(r, c->dim()));
      r += c->dim();
    }
  }
  if (m.free_flyer) e[r] = x.segment<4>(3).squaredNorm() - 1;
  if (!J) return;
  // d v / d x: joints one to one; the base's linear twist R^T dp; its angular one, in the body
  // frame, 2 G(quat) d quat (coefficients x, y, z, w; G quat = 0, so scale does not matter).
  J->setZero(rows_, m.nq);
  if (!m.free_flyer) {
    J->topRows(r) = Jt;
    return;
  }
  const Eigen::Vector4d c = q.segment<4>(3);
  const Eigen::Matrix3d R = Eigen::Quaterniond(c[3], c[0], c[1], c[2]).toRotationMatrix();
  Eigen::Matrix<double, 3, 4> G;
  G << c[3], c[2], -c[1], -c[0], -c[2], c[3], c[0], -c[1], c[1], -c[0], c[3], -c[2];
  // Scaling x scales the normalised quaternion's derivative by 1 / |x|.
  const double inv = 1.0 / x.segment<4>(3).norm();
  J->topRows(r).leftCols<3>() = Jt.leftCols<3>() * R.transpose();
  J->topRows(r).middleCols<4>(3) = Jt.middleCols<3>(3) * (2 * inv) * G;
  J->topRows(r).rightCols(m.nq - 7) = Jt.rightCols(m.nv - 6);
  J->row(r).segment<4>(3) = 2 * x.segment<4>(3).transpose();
}

void StabilityConstraint::function(const Eigen::Ref<const Eigen::VectorXd>& x,
                                   Eigen::Ref<Eigen::VectorXd> out) const {
  Eigen::VectorXd e;
  evaluate(x, e, nullptr);
  out = e;
}

void StabilityConstraint::jacobian(const Eigen::Ref<const Eigen::VectorXd>& x,
                                   Eigen::Ref<Eigen::MatrixXd> out) const {
  Eigen::VectorXd e;
  Eigen::MatrixXd J;
  evaluate(x, e, &J);
  out = J;
}

ConstrainedSearch searchConstrained(Search kind, Manifold& mf, const SamplingRegion& region,
                                    const Eigen::VectorXd& start,
                                    const std::vector<Eigen::VectorXd>& goals, double range,
                                    unsigned seed, const std::function<bool()>& stop) {
  const model::RobotModel& m = mf.robot();
  auto ambient = std::make_shared<ob::RealVectorStateSpace>(m.nq);
  ob::RealVectorBounds b(m.nq);
  for (int i = 0; i < m.nq; ++i) {
    b.setLow(i, std::isfinite(m.lower[i]) ? m.lower[i] : -1.0);
    b.setHigh(i, std::isfinite(m.upper[i]) ? m.upper[i] : 1.0);
  }
  b.setLow(0, region.lo.x());
  b.setHigh(0, region.hi.x());
  b.setLow(1, region.lo.y());
  b.setHigh(1, region.hi.y());
  b.setLow(2, start[2] - 0.5);
  b.setHigh(2, start[2] + 0.5);
  ambient->setBounds(b);
  ambient->setStateSamplerAllocator([seed](const ob::StateSpace* s) -> ob::StateSamplerPtr {
    return std::make_shared<SeededSampler>(s, seed);
  });
  auto constraint = std::make_shared<StabilityConstraint>(mf);
  std::shared_ptr<ob::ConstrainedStateSpace> css;
  ob::SpaceInformationPtr si;
  switch (kind) {
    case Search::kGlissade:
      throw std::invalid_argument("searchConstrained: glissade is not one of OMPL's spaces");
    case Search::kOmplProjected:
      css = std::make_shared<ob::ProjectedStateSpace>(ambient, constraint);
      si = std::make_shared<ob::ConstrainedSpaceInformation>(css);
      break;
    case Search::kOmplAtlas:
      css = std::make_shared<ob::AtlasStateSpace>(ambient, constraint);
      si = std::make_shared<ob::ConstrainedSpaceInformation>(css);
      break;
    case Search::kOmplTangentBundle:
      css = std::make_shared<ob::TangentBundleStateSpace>(ambient, constraint);
      si = std::make_shared<ob::TangentBundleSpaceInformation>(css);
      break;
  }
  // Geodesic steps as fine as Glissade's local paths (configuration distance).
  css->setDelta(mf.options().step);
  si->setStateValidityChecker(std::make_shared<Validity>(si, mf, region));
  si->setup();

  ConstrainedSearch out;
  auto pdef = std::make_shared<ob::ProblemDefinition>(si);
  ob::ScopedState<> s(css);
  s->as<ob::ConstrainedStateSpace::StateType>()->copy(start);
  pdef->addStartState(s);
  auto goal = std::make_shared<ob::GoalStates>(si);
  std::vector<std::unique_ptr<ob::ScopedState<>>> kept;
  for (const auto& g : goals) {
    kept.push_back(std::make_unique<ob::ScopedState<>>(css));
    (*kept.back())->as<ob::ConstrainedStateSpace::StateType>()->copy(g);
    goal->addState(*kept.back());
  }
  pdef->setGoal(goal);
  if (kind != Search::kOmplProjected) {
    auto* atlas = css->as<ob::AtlasStateSpace>();
    atlas->anchorChart(s.get());
    for (const auto& g : kept) atlas->anchorChart(g->get());
  }
  auto rrt = std::make_shared<og::RRTConnect>(si);
  rrt->setRange(range);
  rrt->setNearestNeighbors<ompl::NearestNeighborsLinear>();
  rrt->setProblemDefinition(pdef);
  rrt->setup();
  const ob::PlannerStatus ps = rrt->solve(ob::PlannerTerminationCondition(stop));
  ob::PlannerData data(si);
  rrt->getPlannerData(data);
  out.tree_nodes = static_cast<int>(data.numVertices());
  if (ps != ob::PlannerStatus::EXACT_SOLUTION) {
    out.message = "no sliding path found (" + std::to_string(out.tree_nodes) + " tree nodes)";
    return out;
  }
  auto& path = *pdef->getSolutionPath()->as<og::PathGeometric>();
  path.interpolate();  // along the space's geodesics
  for (const ob::State* st : path.getStates())
    out.path.push_back(normalised(m, *st->as<ob::ConstrainedStateSpace::StateType>()));
  out.solved = true;
  return out;
}

}  // namespace glissade::planning
