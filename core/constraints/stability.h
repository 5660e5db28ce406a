#pragma once
#include <Eigen/Geometry>
#include <optional>
#include <vector>

#include "core/constraints/constraint.h"

namespace glissade::constraints {

/// The paper's static stability (Dalibard et al. 2011, section III) around a reference
/// configuration: left sole flat on the floor, right sole at the reference's pose relative to
/// the left, CoM x-y over the support centre, CoM at the reference's height (or up to `duck`
/// below it: knees bent to pass under something), waist vertical, and the profile's locked
/// joints at the reference's values. Base x, y and yaw stay free.
std::vector<ConstraintPtr> staticStability(const model::RobotModel& model,
                                           const Eigen::VectorXd& reference, double duck = 0);

/// A hand's point at a world position, and its frame at a world orientation when given.
std::vector<ConstraintPtr> handTask(const model::RobotModel& model, int hand,
                                    const Eigen::Vector3d& position,
                                    const std::optional<Eigen::Matrix3d>& rotation = {});

}  // namespace glissade::constraints
