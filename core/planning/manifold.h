#pragma once
#include <Eigen/Core>
#include <limits>
#include <memory>
#include <utility>
#include <vector>

#include "core/collision/collision_data.h"
#include "core/collision/segment_check.h"
#include "core/constraints/projector.h"

namespace glissade::planning {

struct ManifoldOptions {
  double step = 0.1;     ///< local-path resolution: configuration distance between projections
  double jump = 2.0;     ///< a projection moving more than jump * step is a jump: rejected
  double margin = 1e-3;  ///< clearance certified along every segment (m)
  /// Clearance from the environment along stage 1 (m): room for the walk's sway around the
  /// sliding path, which the walk itself then only needs to keep `margin` from.
  double obstacle_margin = 0;
  double tolerance = 1e-6;
  /// Share of its effort limit an upper-body joint's static load may take (model/static_load.h;
  /// inf: unbounded). The rest is the walk's: its accelerations add to the weight (issue 41).
  double load_limit = std::numeric_limits<double>::infinity();
};

/// Counters of the work done (summed over a run).
struct ManifoldStats {
  long samples = 0;  ///< configurations drawn by the sampler
  long projections = 0;
  long projection_failures = 0;
  long segment_checks = 0;
  long segment_steps = 0;  ///< configurations evaluated by the certified checks
  long state_checks = 0;
};

/// The statically stable, collision-free configuration space of stage 1, for one thread: the
/// projector onto the constraints, local paths on the manifold and their certification.
/// Where the levels let the CoM sink within a band (staticStability's duck), the manifold holds
/// it at a chosen height: the band's top unless asked otherwise, so samples stand up, and
/// local paths carry it from one end's height to the other's.
class Manifold {
 public:
  Manifold(const collision::CollisionModel& cm, std::vector<constraints::Level> levels,
           ManifoldOptions options = {});

  const model::RobotModel& robot() const { return cm_.robot(); }
  const collision::CollisionModel& collisionModel() const { return cm_; }
  const ManifoldOptions& options() const { return options_; }
  /// The projector, the CoM held at the top of its band.
  constraints::Projector& projector() {
    pinAt(high_);
    return projector_;
  }
  ManifoldStats& stats() { return stats_; }

  /// Projects q in place, the CoM at the top of its band; true on success.
  bool project(Eigen::VectorXd& q);
  /// Projects q in place with its CoM at `height`, clamped into the band.
  bool project(Eigen::VectorXd& q, double height);
  /// The CoM's band [low, high]: low == high where the CoM stays at its height.
  double comLow() const { return low_; }
  double comHigh() const { return high_; }
  /// CoM height at q.
  double comHeight(const Eigen::VectorXd& q);
  /// Max |e| of the constraints at q, the CoM anywhere in its band, and the worst's name.
  double residual(const Eigen::VectorXd& q, std::string* worst = nullptr);
  /// Joint limits, the upper body's load within load_limit, and no collision (exact FCL test).
  bool valid(const Eigen::VectorXd& q);
  /// The upper-body joint whose static load is over load_limit at q, with its torque and limit
  /// ("torso_pitch needs 52 N m, over 85 % of its 58.7 N m effort limit"); empty when none is.
  std::string overloaded(const Eigen::VectorXd& q);
  /// Every colliding pair at q.
  std::vector<collision::Contact> contacts(const Eigen::VectorXd& q);
  /// Smallest distance at q with its pair.
  collision::Contact clearance(const Eigen::VectorXd& q);
  /// Smallest distance at q to an obstacle (robot pairs left out); min(up_to, it), sooner.
  double obstacleDistance(const Eigen::VectorXd& q,
                          double up_to = std::numeric_limits<double>::infinity());
  /// The obstacle pair nearest at q when nearer than up_to (else unnamed, distance up_to).
  collision::Contact nearestObstacle(const Eigen::VectorXd& q, double up_to);
  /// False when q is too close to leave it by a certified motion: an obstacle within
  /// obstacle_margin + margin, or a robot pair within 2 margin; `why` names the pair.
  bool roomy(const Eigen::VectorXd& q, std::string& why);
  /// Local path on the manifold from a toward b: repeated interpolate-then-project steps of
  /// `step`, rejecting jumps and steps that do not get closer. Stops after max_length; chain gets
  /// a, the projected configurations and, when reached, b. Returns true when b was reached.
  bool walk(const Eigen::VectorXd& a, const Eigen::VectorXd& b, double max_length,
            std::vector<Eigen::VectorXd>& chain);
  /// walk() from a all the way to b, and the chain certified: a certified local path a -> b.
  bool join(const Eigen::VectorXd& a, const Eigen::VectorXd& b,
            std::vector<Eigen::VectorXd>& chain);
  /// Certifies every segment of the chain collision-free (conservative advancement).
  bool certify(const std::vector<Eigen::VectorXd>& chain);
  /// Every configuration of the chain within load_limit.
  bool carried(const std::vector<Eigen::VectorXd>& chain);
  /// Certified segment check with the blocking pair.
  collision::SegmentCheckResult checkSegment(const Eigen::VectorXd& a, const Eigen::VectorXd& b);

 private:
  Manifold(const collision::CollisionModel& cm, std::vector<constraints::Level>&& levels,
           ManifoldOptions options, std::pair<double, double> band);
  bool loadWithin();  ///< at rdata_'s configuration (after forwardKinematics)

  void pinAt(double height);  ///< the projector's CoM held at height

  const collision::CollisionModel& cm_;
  ManifoldOptions options_;
  std::vector<constraints::Level> levels_;  ///< as given: the CoM within its band
  double low_ = 0, high_ = 0, pinned_ = 0;
  constraints::Projector projector_;                ///< the CoM held at pinned_
  std::unique_ptr<constraints::Projector> banded_;  ///< levels_ as given, for residuals
  model::RobotData rdata_;
  collision::CollisionData cdata_;
  ManifoldStats stats_;
};

}  // namespace glissade::planning
