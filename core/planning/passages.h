#pragma once
#include <random>
#include <vector>

#include "core/planning/manifold.h"
#include "core/planning/ompl_space.h"
#include "core/planning/termination.h"

namespace glissade::planning {

struct PassageOptions {
  double sweep_step = 0.05;  ///< m between the checked configurations of a slide
  int draws = 200;           ///< base offsets and yaws drawn per passage
  int limb_redraws = 24;     ///< per draw: the limb nearest an obstacle drawn again
  int pull_steps = 4;        ///< bisections drawing each drawn limb back toward the reference
  double extra_room = 0.04;  ///< m sought beyond stage 1's room by moving the base
  double sway = 0.03;        ///< m to either side the walk sways the robot, kept room for
  int room_steps = 20;       ///< random moves tried for it
  double room_lateral_step = 0.02, room_yaw_step = 0.05;
  double lateral_sigma = 0.1;  ///< m, across the way
  double yaw_sigma = 0.15;     ///< rad, about the way
};

/// A posture that slides through one passage of the straight way: at its entrance and its exit.
struct Passage {
  Eigen::VectorXd entrance, exit;
};

/// The passages of the straight way from `start` to `goal`: stretches where the start's posture,
/// slid along that line facing it, comes too close to an obstacle. For each, a base offset and
/// yaw are drawn and the limbs that come too close anywhere along the stretch are drawn again
/// until one posture slides through it all with stage 1's room; each drawn limb is then drawn
/// back toward the reference as far as that still holds, the base back onto the line and facing
/// along it likewise, and then moved toward room for the walk's sway; its slide is certified
/// whole, as the search takes it (else the base as pulled, or as drawn). Roots for the search (a
/// posture that passes the corridor's boxes has both arms raised, which uniform draws rarely
/// give, and a tree rooted inside a passage leaves it far more easily than one outside finds
/// it). In the order of the way; a stretch no posture passes (a wall) gets none. The draws,
/// bounded by `draws` and `limb_redraws`, are not search samples.
std::vector<Passage> findPassages(Manifold& mf, const SamplingRegion& region,
                                  const Eigen::VectorXd& start, const Eigen::VectorXd& goal,
                                  const PassageOptions& o, std::mt19937_64& rng,
                                  const Termination& stop);

}  // namespace glissade::planning
