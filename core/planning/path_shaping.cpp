#include "core/planning/path_shaping.h"

#include <chrono>

#include "core/planning/shortcut.h"
#include "core/planning/square_crossings.h"
#include "core/planning/yaw_profile.h"

namespace glissade::planning {

namespace {

// Runs pass(), returning its count; adds its seconds to `seconds`.
template <class Pass>
int timed(double& seconds, Pass&& pass) {
  const auto t0 = std::chrono::steady_clock::now();
  const int count = pass();
  seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return count;
}

}  // namespace

void shapePath(Manifold& mf, std::vector<Eigen::VectorXd>& path, const SlidingOptions& o,
               const WalkRates& rates, std::mt19937_64& rng, const Termination& stop,
               SlidingStats& stats) {
  const double room = o.shortcut_room;
  stats.shortcuts = timed(stats.shortcut_seconds, [&] {
    return shortcutPath(mf, path, o.shortcut_attempts, room, rng, stop);
  });
  // Its own copy of the draws: the base's shortcuts draw what they drew before it came in.
  std::mt19937_64 limb_rng = rng;
  stats.limb_shortcuts = timed(stats.limb_shortcut_seconds, [&] {
    return straightenLimbs(mf, path, o.limb_shortcut_attempts, room, limb_rng, stop);
  });
  stats.base_shortcuts = timed(stats.base_shortcut_seconds, [&] {
    return straightenBase(mf, path, o.base_shortcut_attempts, room, rng, stop);
  });
  stats.turned = timed(stats.turn_seconds, [&] { return faceTravel(mf, path, o.face, stop); });
  stats.turned +=
      timed(stats.turn_seconds, [&] { return profileYaws(mf, path, rates, o.yaw_profile, stop); });
  stats.squared = timed(stats.turn_seconds,
                        [&] { return squareCrossings(mf, path, o.crossing_approach, stop); });
  stats.cleared =
      timed(stats.clearance_seconds, [&] { return raiseClearance(mf, path, o.clearance, stop); });
}

}  // namespace glissade::planning
