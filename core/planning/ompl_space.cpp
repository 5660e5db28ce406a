#include "core/planning/ompl_space.h"

#include <ompl/base/SpaceInformation.h>

#include <cmath>
#include <cstring>

#include "core/model/configuration.h"

namespace glissade::planning {

namespace ob = ompl::base;

namespace {

size_t hashOf(const Eigen::VectorXd& q) {
  size_t h = 1469598103934665603ull;
  for (int i = 0; i < q.size(); ++i) {
    uint64_t bits;
    const double v = q[i] == 0 ? 0.0 : q[i];  // -0 and +0 alike
    std::memcpy(&bits, &v, sizeof bits);
    h = (h ^ bits) * 1099511628211ull;
  }
  return h;
}

}  // namespace

ConfigurationSpace::ConfigurationSpace(Manifold& manifold, SamplingRegion region, unsigned seed)
    : RealVectorStateSpace(manifold.robot().nq),
      manifold_(&manifold),
      region_(std::move(region)),
      rng_(seed) {
  const model::RobotModel& m = manifold.robot();
  ob::RealVectorBounds b(m.nq);
  for (int i = 0; i < m.nq; ++i) {
    b.setLow(i, std::isfinite(m.lower[i]) ? m.lower[i] : -1e3);
    b.setHigh(i, std::isfinite(m.upper[i]) ? m.upper[i] : 1e3);
  }
  setBounds(b);
  setName("glissade_configuration");
}

Eigen::Map<Eigen::VectorXd> ConfigurationSpace::vec(ob::State* s) const {
  return {s->as<StateType>()->values, static_cast<Eigen::Index>(dimension_)};
}

Eigen::Map<const Eigen::VectorXd> ConfigurationSpace::vec(const ob::State* s) const {
  return {s->as<StateType>()->values, static_cast<Eigen::Index>(dimension_)};
}

double ConfigurationSpace::distance(const ob::State* a, const ob::State* b) const {
  return model::distance(manifold_->robot(), vec(a), vec(b));
}

void ConfigurationSpace::interpolate(const ob::State* from, const ob::State* to, double t,
                                     ob::State* state) const {
  const Eigen::VectorXd a = vec(from), b = vec(to);
  if (t >= 1) {
    vec(state) = b;
    return;
  }
  manifold_->walk(a, b, t * model::distance(manifold_->robot(), a, b), last_chain_);
  vec(state) = last_chain_.back();
}

void ConfigurationSpace::enforceBounds(ob::State* state) const {
  Eigen::VectorXd q = vec(state);
  model::clampToLimits(manifold_->robot(), q);
  vec(state) = q;
}

bool ConfigurationSpace::satisfiesBounds(const ob::State* state) const {
  return model::withinLimits(manifold_->robot(), vec(state), 1e-9);
}

ob::StateSamplerPtr ConfigurationSpace::allocDefaultStateSampler() const {
  return std::make_shared<ManifoldSampler>(this);
}

bool ConfigurationSpace::storedChain(const Eigen::VectorXd& a, const Eigen::VectorXd& b,
                                     std::vector<Eigen::VectorXd>& chain) const {
  const size_t ha = hashOf(a), hb = hashOf(b);
  if (auto it = chains_.find({ha, hb}); it != chains_.end()) {
    chain = it->second;
  } else if (auto jt = chains_.find({hb, ha}); jt != chains_.end()) {
    chain.assign(jt->second.rbegin(), jt->second.rend());
  } else {
    return false;
  }
  return chain.front() == a && chain.back() == b;  // a hash collision is not a match
}

void ConfigurationSpace::storeChain(const std::vector<Eigen::VectorXd>& chain) const {
  chains_[{hashOf(chain.front()), hashOf(chain.back())}] = chain;
}

ManifoldSampler::ManifoldSampler(const ConfigurationSpace* space)
    : StateSampler(space), cs_(space) {
  // Joints of the legs (from the hips down) get the leg spread, the others the joint spread.
  const model::RobotModel& m = space->manifold().robot();
  const SamplingRegion& r = space->region();
  spread_ = Eigen::VectorXd::Constant(m.nq, r.joint_spread);
  leg_spread_ = Eigen::VectorXd::Zero(m.nq);
  const std::vector<bool> leg = m.onFootChains();
  for (size_t k = 0; k < m.links.size(); ++k) {
    const int i = m.links[k].idx_q;
    if (i < 0 || m.links[k].joint_type == model::JointType::FreeFlyer) continue;
    if (leg[k])
      spread_[i] = leg_spread_[i] = r.leg_spread;
    else if (std::isfinite(m.lower[i]) && std::isfinite(m.upper[i]))
      upper_.push_back(i);
  }
}

void ManifoldSampler::sampleUniform(ob::State* state) {
  const model::RobotModel& m = cs_->manifold().robot();
  const SamplingRegion& r = cs_->region();
  auto& rng = cs_->rng();
  std::uniform_real_distribution<double> u(-1, 1);
  ++cs_->manifold().stats().samples;
  for (int attempt = 0; attempt < 100; ++attempt) {
    const double x = r.lo.x() + (r.hi.x() - r.lo.x()) * 0.5 * (u(rng) + 1);
    const double y = r.lo.y() + (r.hi.y() - r.lo.y()) * 0.5 * (u(rng) + 1);
    // A yaw in range, mostly around the heading; the reference's height and tilt (the
    // projection settles them anyway).
    double yaw = r.yaw_lo + (r.yaw_hi - r.yaw_lo) * 0.5 * (u(rng) + 1);
    if (r.heading_share > 0 && 0.5 * (u(rng) + 1) < r.heading_share) {
      const double a = std::remainder(
          std::normal_distribution<double>(r.heading, r.heading_sigma)(rng), 2 * M_PI);
      if (a >= r.yaw_lo && a <= r.yaw_hi) yaw = a;
    }
    Eigen::VectorXd q = model::withBasePose(r.reference, x, y, yaw);
    if (r.reference_to.size() == q.size()) {
      const double t = 0.5 * (u(rng) + 1);
      for (int i : upper_) q[i] += t * (r.reference_to[i] - q[i]);
    }
    if (0.5 * (u(rng) + 1) < r.wide_share) {
      for (int i : upper_) q[i] = m.lower[i] + (m.upper[i] - m.lower[i]) * 0.5 * (u(rng) + 1);
      model::perturbJoints(m, q, leg_spread_, rng);
    } else {
      model::perturbJoints(m, q, spread_, rng);
    }
    if (cs_->manifold().project(q)) {
      cs_->vec(state) = q;
      return;
    }
  }
  cs_->vec(state) = r.reference;  // the reference is on the manifold
}

void ManifoldSampler::sampleUniformNear(ob::State* state, const ob::State* near, double distance) {
  sampleGaussian(state, near, distance);
}

void ManifoldSampler::sampleGaussian(ob::State* state, const ob::State* mean, double stddev) {
  const model::RobotModel& m = cs_->manifold().robot();
  std::normal_distribution<double> n(0, stddev / std::sqrt(static_cast<double>(m.nv)));
  for (int attempt = 0; attempt < 20; ++attempt) {
    Eigen::VectorXd v(m.nv);
    for (int i = 0; i < m.nv; ++i) v[i] = n(cs_->rng());
    Eigen::VectorXd q = model::integrate(m, cs_->vec(mean), v);
    model::clampToLimits(m, q);
    if (cs_->manifold().project(q)) {
      cs_->vec(state) = q;
      return;
    }
  }
  cs_->copyState(state, mean);
}

bool ValidityChecker::isValid(const ob::State* state) const {
  const auto* cs = si_->getStateSpace()->as<ConfigurationSpace>();
  const Eigen::VectorXd q = cs->vec(state);
  const double yaw = model::baseYaw(q);
  if (yaw < cs->region().yaw_lo || yaw > cs->region().yaw_hi) return false;
  return manifold_->valid(q);
}

CertifiedMotionValidator::CertifiedMotionValidator(const ob::SpaceInformationPtr& si)
    : MotionValidator(si), cs_(si->getStateSpace()->as<ConfigurationSpace>()) {}

bool CertifiedMotionValidator::checkMotion(const ob::State* s1, const ob::State* s2) const {
  const Eigen::VectorXd a = cs_->vec(s1), b = cs_->vec(s2);
  std::vector<Eigen::VectorXd> chain;
  // RRTConnect checks the motion it has just interpolated: reuse that walk, either direction.
  const auto& last = cs_->lastChain();
  if (!last.empty() && last.front() == a && last.back() == b) {
    chain = last;
  } else if (!last.empty() && last.front() == b && last.back() == a) {
    chain.assign(last.rbegin(), last.rend());
  } else if (!cs_->manifold().walk(a, b, std::numeric_limits<double>::infinity(), chain)) {
    ++invalid_;
    return false;
  }
  if (!cs_->manifold().certify(chain)) {
    ++invalid_;
    return false;
  }
  ++valid_;
  cs_->storeChain(chain);
  return true;
}

bool CertifiedMotionValidator::checkMotion(const ob::State* s1, const ob::State* s2,
                                           std::pair<ob::State*, double>& last_valid) const {
  if (checkMotion(s1, s2)) return true;
  if (last_valid.first) si_->copyState(last_valid.first, s1);
  last_valid.second = 0;
  return false;
}

}  // namespace glissade::planning
