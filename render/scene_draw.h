#pragma once
#include "core/planning/sliding_path.h"
#include "core/scene/scene.h"
#include "core/walk/walk_trajectory.h"
#include "render/draw_list.h"

namespace glissade::render {

/// What a frame shows besides the scene and the robot.
struct SceneContent {
  const planning::SlidingPath* path = nullptr;
  const walk::WalkTrajectory* walk = nullptr;
  double t = 0;  ///< walk time of the overlays
  const Replay* replay = nullptr;
  /// The plan was made for the scene before an edit (live mode, while its replan runs): the
  /// robot and the plan's overlays are drawn faded toward the background.
  bool stale = false;
  /// Per object (by index): 1 drawn as it is, below 1 see-through (and clicks pass through
  /// it), 0 hidden. Objects past the end are drawn as they are.
  std::vector<float> object_alpha = {};
  /// A failed plan's evidence: the robot drawn red and see-through at this configuration (a
  /// goal in collision), and the obstacles of these names (as collision pairs name them) red.
  const Eigen::VectorXd* failed_q = nullptr;
  std::vector<std::string> failed_obstacles = {};
};

/// The scene, the robot at q, the goal and the content's overlays (those switched on);
/// scene_box gets the bounds of the scene and the robot (what the default camera frames).
DrawList sceneDrawList(const scene::Scene& scene, const Eigen::VectorXd& q,
                       const SceneContent& content, const Overlays& on,
                       Eigen::AlignedBox3d* scene_box = nullptr);

}  // namespace glissade::render
