#include "render/scene_draw.h"

#include "core/model/kinematics.h"

namespace glissade::render {

DrawList sceneDrawList(const scene::Scene& s, const Eigen::VectorXd& q, const SceneContent& c,
                       const Overlays& on, Eigen::AlignedBox3d* scene_box) {
  DrawList list;
  addEnvironment(list, s);
  model::RobotData d(*s.robot);
  model::forwardKinematics(*s.robot, d, q);
  addRobot(list, *s.robot, d);
  if (scene_box) *scene_box = list.bounds;
  addFloorGrid(list, list.bounds);
  if (on.goal) addGoal(list, s);
  if (c.path) addSlidingPath(list, *s.robot, *c.path, on);
  if (c.walk) addWalkOverlays(list, *s.robot, *c.walk, c.t, on);
  if (c.replay && !c.replay->q.empty()) addReplay(list, *s.robot, *c.replay, c.t, on);
  return list;
}

}  // namespace glissade::render
