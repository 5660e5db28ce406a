#include "render/scene_draw.h"

#include <algorithm>

#include "core/model/kinematics.h"

namespace glissade::render {

namespace {
constexpr float kStaleAlpha = 0.3f;

// Objects the user made see-through or hid, to look at what is behind them.
void setObjectAlpha(DrawList& list, const std::vector<float>& alpha) {
  auto of = [&](const DrawMesh& m) {
    return m.pick >= 0 && static_cast<size_t>(m.pick) < alpha.size() ? alpha[m.pick] : 1.f;
  };
  list.meshes.erase(std::remove_if(list.meshes.begin(), list.meshes.end(),
                                   [&](const DrawMesh& m) { return of(m) <= 0; }),
                    list.meshes.end());
  for (DrawMesh& m : list.meshes) m.color.w() = std::min(m.color.w(), of(m));
}

}  // namespace

DrawList sceneDrawList(const scene::Scene& s, const Eigen::VectorXd& q, const SceneContent& c,
                       const Overlays& on, Eigen::AlignedBox3d* scene_box) {
  DrawList list;
  const std::vector<size_t> starts = addEnvironment(list, s);
  for (size_t v = 0; v < s.visuals.size(); ++v)
    if (std::find(c.failed_obstacles.begin(), c.failed_obstacles.end(), s.visuals[v].name) !=
        c.failed_obstacles.end())
      for (size_t i = starts[v]; i < starts[v + 1]; ++i) {
        list.meshes[i].color.head<3>() = colors::kFailure.head<3>();
        list.meshes[i].tinted = true;
      }
  setObjectAlpha(list, c.object_alpha);  // last: it drops hidden objects' meshes
  model::RobotData d(*s.robot);
  model::forwardKinematics(*s.robot, d, q);
  const size_t robot_from = list.meshes.size();
  addRobot(list, *s.robot, d);
  const size_t robot_to = list.meshes.size();
  if (c.failed_q) {
    model::RobotData f(*s.robot);
    model::forwardKinematics(*s.robot, f, *c.failed_q);
    addRobot(list, *s.robot, f, &colors::kFailureRobot);
  }
  if (scene_box) *scene_box = list.bounds;
  addFloorGrid(list, list.bounds);
  if (on.goal) {
    addGoal(list, s);
    addPlannerBounds(list, s);
  }
  const size_t meshes_from = list.meshes.size(), lines_from = list.lines.size();
  if (c.path) addSlidingPath(list, *s.robot, *c.path, on);
  if (c.walk) addWalkOverlays(list, *s.robot, *c.walk, c.t, on);
  if (c.replay && !c.replay->q.empty()) addReplay(list, *s.robot, *c.replay, c.t, on);
  if (c.stale) {
    // Meshes see-through, lines (drawn unlit, unblended) their colour most of the way to the
    // background's.
    for (size_t i = robot_from; i < robot_to; ++i) list.meshes[i].color.w() = kStaleAlpha;
    for (size_t i = meshes_from; i < list.meshes.size(); ++i)
      list.meshes[i].color.w() = std::min(list.meshes[i].color.w(), kStaleAlpha);
    for (size_t i = lines_from; i < list.lines.size(); ++i) {
      Eigen::Vector4f& c = list.lines[i].color;
      c.head<3>() = kStaleAlpha * c.head<3>() + (1 - kStaleAlpha) * list.background.head<3>();
    }
  }
  return list;
}

}  // namespace glissade::render
