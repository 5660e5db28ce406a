#pragma once
#include <limits>
#include <string>
#include <vector>

#include "core/collision/collision_model.h"
#include "core/collision/queries.h"
#include "core/planning/termination.h"
#include "core/walk/walk_generator.h"

namespace glissade::walk {

/// A stretch of the sliding path [a, b] and its strides' share of the nominal (the walk's
/// stride profile).
struct StrideSpan {
  double a = 0, b = 0, scale = 1;
};

struct Algorithm1Options {
  AnimationOptions animation;
  double min_piece = 0.05;  ///< give up on pieces shorter than this (configuration distance)
  double margin = 1e-3;     ///< clearance certified along the walk (m)
  double min_step_scale = 1.0 / 32;  ///< shortest stride allowed, as a share of the nominal
  /// Walks tried that give a shortened piece strides back (a count, not a time; a window that
  /// fails is not counted).
  int relax_attempts = 4;
  /// A shortened piece first gets its strides back outside this far (configuration distance)
  /// on either side of the failure that shortened it, then by halves (0: by halves only).
  double relax_window = 0.3;
  /// A stride profile to walk first, as one piece (a replan's, mapped onto this path): where it
  /// is certified it is the walk, with no cut or relax to find; otherwise Algorithm 1 runs.
  std::vector<StrideSpan> warm;
  /// The walk ends once no point of the robot has farther than this left to move (m,
  /// trimStandingEnd); 0: the generator's whole settling time.
  double end_still = 2e-4;
};

struct WalkResult {
  bool ok = false;
  std::string message;
  WalkTrajectory trajectory;
  int cuts = 0;               ///< times a piece was cut in half
  int relaxed = 0;            ///< halves of shortened pieces given their strides back
  int pieces = 0;             ///< pieces animated in the final walk
  double min_step_ratio = 1;  ///< shortest step's share of the nominal time and height
  /// The strides the walk was made with, piece by piece (for a replan's warm start).
  std::vector<StrideSpan> profile;
  bool warm = false;  ///< the warm profile was the walk
  collision::Contact min_clearance = {"", "", false, std::numeric_limits<double>::infinity()};
};

/// Algorithm 1 of Dalibard et al. (2011): animate the sliding path; certify the whole walk
/// collision-free (checkTrajectory); where it collides, or the IK cannot follow, cut the piece
/// in half and animate each half, recursively, with strides halved (AnimationOptions::
/// step_scale; a piece too short to cut only halves its strides). Short steps are faster and
/// lower by the step rule, so the CoM sways less about the path. Pieces start and end at rest on
/// both feet on the path, so they join continuously. Then the pieces are walked again as one,
/// and a piece whose strides were shortened gets them back where the walk stays certified,
/// outside a window about the collision that shortened them, then by halves: that collision
/// lies at one point.
WalkResult animateSlidingPath(const collision::CollisionModel& cm,
                              const planning::SlidingPath& path, const Eigen::VectorXd& start,
                              const scene::WalkParameters& wp, const Algorithm1Options& options,
                              const planning::Termination& stop);

}  // namespace glissade::walk
