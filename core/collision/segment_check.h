#pragma once
#include <Eigen/Core>
#include <limits>

#include "core/collision/queries.h"
#include "core/model/robot_data.h"

namespace glissade::collision {

struct SegmentCheckOptions {
  /// Clearance every evaluated configuration must keep (m); the whole segment keeps margin / 2.
  /// Must be > 0 so that advancement ends.
  double margin = 1e-3;
  /// Larger clearance kept from the environment when set (stage 1 leaves the walk room to sway).
  double obstacle_margin = 0;
  bool check_self = true;
  int max_steps = 100000;
};

struct SegmentCheckResult {
  bool free = false;
  double t = 0;     ///< where certification stopped: 1 when free, else the blocked parameter
  Contact contact;  ///< the pair that blocked it (when not free)
  int steps = 0;    ///< configurations evaluated
  /// The smallest distance measured exactly on the way (pairs near contact are; distance is
  /// infinite when none was): the trajectory's clearance where it matters, at no extra cost.
  Contact closest = {"", "", false, std::numeric_limits<double>::infinity()};
};

/// Certifies that the whole geodesic q0 -> q1 (interpolate(q0, q1, t), t in [0, 1]) keeps at
/// least margin / 2 clearance, not only sampled points: conservative advancement per pair, a
/// distance lower bound against an upper bound on how fast the pair can approach (Schwarzer, Saha
/// and Latombe, "Exact collision checking of robot paths", 2002; self pairs ignore the base's
/// translation, which moves both alike). Uses rdata and cdata as scratch.
SegmentCheckResult checkSegment(const CollisionModel& model, model::RobotData& rdata,
                                CollisionData& cdata, const Eigen::VectorXd& q0,
                                const Eigen::VectorXd& q1, const SegmentCheckOptions& options = {});

/// Certifies a whole trajectory, each consecutive pair of configurations joined by its geodesic,
/// as checkSegment does for one: a pair far from contact is measured once for the whole
/// trajectory and again only when the motion since could have closed its gap. The result's t is
/// segment index + parameter where certification stopped.
SegmentCheckResult checkTrajectory(const CollisionModel& model, model::RobotData& rdata,
                                   CollisionData& cdata, const std::vector<Eigen::VectorXd>& qs,
                                   const SegmentCheckOptions& options = {});

/// Upper bound on how far any point of each robot geometry moves along q0 -> q1 (m).
std::vector<double> displacementBounds(const CollisionModel& model, const Eigen::VectorXd& dv);

}  // namespace glissade::collision
