#pragma once
// OMPL glue for stage 1: the configuration space with on-manifold interpolation, a sampler
// that projects, a validity checker and a motion validator that certifies local paths.
#include <ompl/base/MotionValidator.h>
#include <ompl/base/StateSampler.h>
#include <ompl/base/StateValidityChecker.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>

#include <map>
#include <random>

#include "core/planning/manifold.h"

namespace glissade::planning {

/// Where the sampler draws configurations before projecting them.
struct SamplingRegion {
  Eigen::Vector2d lo = Eigen::Vector2d(-5, -5), hi = Eigen::Vector2d(5, 5);  ///< base x-y
  double yaw_lo = -M_PI, yaw_hi = M_PI;  ///< base yaw, also required of valid states
  Eigen::VectorXd reference;             ///< joints are drawn around it (nq)
  /// When set (nq), the upper body is drawn around a random point between reference and it: a
  /// search between two roots of their own postures (an arm raised over a box, then lowered).
  Eigen::VectorXd reference_to;
  double joint_spread = 0.5;  ///< fraction of each joint's half-range (upper body)
  double leg_spread = 0.1;    ///< the legs follow the constraints anyway
  /// Share of samples whose upper-body joints are drawn over their whole range instead: without
  /// them, postures far from the reference (a torso pitched to its limit to duck) are never drawn.
  double wide_share = 0.25;
  /// Share of samples whose yaw is drawn around `heading` (normal, heading_sigma) instead of
  /// uniformly, when that falls in range.
  double heading_share = 0;
  double heading = 0, heading_sigma = 0.3;
};

/// Configurations stored as the nq-vector q. Interpolation walks on the manifold, so states made
/// by the planner satisfy the constraints; local paths are kept by endpoints for extraction.
class ConfigurationSpace : public ompl::base::RealVectorStateSpace {
 public:
  ConfigurationSpace(Manifold& manifold, SamplingRegion region, unsigned seed);

  Eigen::Map<Eigen::VectorXd> vec(ompl::base::State* s) const;
  Eigen::Map<const Eigen::VectorXd> vec(const ompl::base::State* s) const;

  double distance(const ompl::base::State* a, const ompl::base::State* b) const override;
  void interpolate(const ompl::base::State* from, const ompl::base::State* to, double t,
                   ompl::base::State* state) const override;
  void enforceBounds(ompl::base::State* state) const override;
  bool satisfiesBounds(const ompl::base::State* state) const override;
  ompl::base::StateSamplerPtr allocDefaultStateSampler() const override;

  Manifold& manifold() const { return *manifold_; }
  const SamplingRegion& region() const { return region_; }
  /// Draws bases within [lo, hi] from now on (a search between two near roots).
  void setBaseBounds(const Eigen::Vector2d& lo, const Eigen::Vector2d& hi) {
    region_.lo = lo;
    region_.hi = hi;
  }
  /// Draws upper bodies between these two postures from now on (empty `to`: around `from`).
  void setReferences(const Eigen::VectorXd& from, const Eigen::VectorXd& to) {
    region_.reference = from;
    region_.reference_to = to;
  }
  std::mt19937_64& rng() const { return rng_; }

  /// The certified local path between two states (either direction), if one was recorded.
  bool storedChain(const Eigen::VectorXd& a, const Eigen::VectorXd& b,
                   std::vector<Eigen::VectorXd>& chain) const;
  void storeChain(const std::vector<Eigen::VectorXd>& chain) const;
  /// The chain of the last interpolate() call.
  const std::vector<Eigen::VectorXd>& lastChain() const { return last_chain_; }

 private:
  Manifold* manifold_;
  SamplingRegion region_;
  mutable std::mt19937_64 rng_;
  mutable std::vector<Eigen::VectorXd> last_chain_;
  mutable std::map<std::pair<size_t, size_t>, std::vector<Eigen::VectorXd>> chains_;
};

/// Draws base x-y and yaw uniformly and joints around the reference, then projects.
class ManifoldSampler : public ompl::base::StateSampler {
 public:
  explicit ManifoldSampler(const ConfigurationSpace* space);
  void sampleUniform(ompl::base::State* state) override;
  void sampleUniformNear(ompl::base::State* state, const ompl::base::State* near,
                         double distance) override;
  void sampleGaussian(ompl::base::State* state, const ompl::base::State* mean,
                      double stddev) override;

 private:
  const ConfigurationSpace* cs_;
  Eigen::VectorXd spread_;      ///< per configuration index: the region's leg or joint spread
  Eigen::VectorXd leg_spread_;  ///< the legs' spread only
  std::vector<int> upper_;      ///< configuration indices of the upper body's bounded joints
};

class ValidityChecker : public ompl::base::StateValidityChecker {
 public:
  ValidityChecker(const ompl::base::SpaceInformationPtr& si, Manifold& manifold)
      : StateValidityChecker(si), manifold_(&manifold) {}
  bool isValid(const ompl::base::State* state) const override;

 private:
  Manifold* manifold_;
};

/// A motion is valid when the manifold walk reaches its end and every segment is certified.
class CertifiedMotionValidator : public ompl::base::MotionValidator {
 public:
  explicit CertifiedMotionValidator(const ompl::base::SpaceInformationPtr& si);
  bool checkMotion(const ompl::base::State* s1, const ompl::base::State* s2) const override;
  bool checkMotion(const ompl::base::State* s1, const ompl::base::State* s2,
                   std::pair<ompl::base::State*, double>& last_valid) const override;

 private:
  const ConfigurationSpace* cs_;
};

}  // namespace glissade::planning
