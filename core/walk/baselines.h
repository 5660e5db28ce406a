#pragma once
#include <string>

#include "core/walk/scene_planner.h"

namespace glissade::walk {

/// The two strategies the paper argues against (Dalibard et al. 2011, section VI: "neither
/// bounding box nor footstep planning strategies could find a collision-free walk trajectory"),
/// each feeding the same stage 2 and its whole-body certification, the upper body held in
/// half-sitting all along.
enum class Method { kGlissade, kBoundingBox, kFootsteps };
const char* methodName(Method m);  ///< "glissade", "bounding-box", "footsteps"
bool methodFromName(const std::string& name, Method& out);

/// The robot as one rigid box: the bounding box, in the base frame, of its collision shapes in
/// half-sitting, every joint held there (stage 1 then slides it on the floor in x, y and yaw).
model::RobotModelPtr boundingBoxRobot(const model::RobotModel& m);

/// Bounding box: stage 1 with boundingBoxRobot (the same RRTConnect and certified edges), then
/// stage 2 walks that path as is with the whole robot.
ScenePlan planBoundingBox(const scene::Scene& s, const collision::CollisionModel& whole_body,
                          bool walk_too, const planning::Termination& stop);

/// Footsteps: weighted A* (weight 2) over footstep placements within the gait's limits (a 4 x 2
/// x 3 grid of forward, sideways and turning steps), each placed foot checked with its lower leg
/// (the links of its last three joints, posed as in half-sitting) against the environment; the
/// feet's midline, the robot in half-sitting on it, is then walked by stage 2 and certified
/// whole-body.
ScenePlan planFootsteps(const scene::Scene& s, const collision::CollisionModel& whole_body,
                        bool walk_too, const planning::Termination& stop);

/// The method's plan: planScene for Glissade (with `options`), else the baseline's.
ScenePlan planWithMethod(Method method, const scene::Scene& s,
                         const collision::CollisionModel& whole_body, bool walk_too,
                         const planning::Termination& stop,
                         const planning::SlidingOptions& options = {});

}  // namespace glissade::walk
