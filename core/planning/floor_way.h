#pragma once
#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/collision/collision_model.h"
#include "core/scene/scene.h"

namespace glissade::planning {

/// Whether the feet can get from the start to a goal at all.
struct FloorWay {
  bool open = true;
  std::string message;  ///< when closed: the obstacle in the way and why the feet cannot pass it
};

/// The floor a foot can stand on: within the sampling bounds (grown by a sole's reach from the
/// base), less
/// what blocks a foot (an obstacle reaching lower than the shins' top that the feet cannot step
/// over), by half the sole's width; on a 2 cm grid, conservatively (a cell is blocked only where
/// every point of it is). Closed when no such floor joins a sole of the start to a sole of a
/// goal: then no walk exists, and the message names the lowest obstacle that bounds the start's
/// floor and why the feet do not pass it (too high or too deep to step over).
FloorWay floorWay(const scene::Scene& sc, const collision::CollisionModel& cm,
                  const Eigen::VectorXd& start, const std::vector<Eigen::VectorXd>& goals);

}  // namespace glissade::planning
