#pragma once
#include <string>

#include "core/model/robot_model.h"
#include "core/scene/scene.h"

namespace glissade::planning {

/// Farthest a frame can be from the root's origin over every configuration: the joint
/// placements along its chain and the frame's own offset, each at full length, plus prismatic
/// travel (triangle inequality; an upper bound, reached only when the chain is straight).
double chainReach(const model::RobotModel& m, int frame);

/// How far the hand's geometry (its link's and the links' below it, as collision checks them)
/// reaches from the hand's point: a hand target that far above a surface leaves the hand room
/// to reach it in any orientation.
double handExtent(const model::RobotModel& m, int hand);

/// Why the scene's start or goal lies where no state of the search can be, else "". Base poses
/// must be inside planner.bounds and planner.yaw; a hand target must be within the hand's
/// chainReach of some base position those bounds allow, the base between the floor and the
/// longer leg's reach above it.
std::string startOutsideRegion(const scene::Scene& s, const Eigen::VectorXd& start);
std::string goalOutsideRegion(const scene::Scene& s);

}  // namespace glissade::planning
