#include "app/cli/snapshot.h"

#include "core/model/kinematics.h"
#include "render/png_file.h"

namespace glissade::cli {

render::DrawList sceneDrawList(const scene::Scene& s, const Eigen::VectorXd& q,
                               const SnapshotContent& c, const render::Overlays& on,
                               Eigen::AlignedBox3d* scene_box) {
  render::DrawList list;
  render::addEnvironment(list, s);
  model::RobotData d(*s.robot);
  model::forwardKinematics(*s.robot, d, q);
  render::addRobot(list, *s.robot, d);
  if (scene_box) *scene_box = list.bounds;
  render::addFloorGrid(list, list.bounds);
  if (on.goal) render::addGoal(list, s);
  if (c.path) render::addSlidingPath(list, *s.robot, *c.path, on);
  if (c.walk) render::addWalkOverlays(list, *s.robot, *c.walk, c.t, on);
  return list;
}

OffscreenView::OffscreenView() : renderer_(context_.procAddress()) {}

std::vector<std::uint8_t> OffscreenView::image(const render::DrawList& list,
                                               const render::Camera& camera, int width,
                                               int height) {
  context_.makeCurrent();
  return renderer_.image(list, camera, width, height);
}

void writeSnapshot(const scene::Scene& s, const Eigen::VectorXd& q, const SnapshotContent& c,
                   const SnapshotOptions& o, const std::string& png) {
  Eigen::AlignedBox3d box;
  const render::DrawList list = sceneDrawList(s, q, c, o.overlays, &box);
  const render::Camera camera =
      o.camera ? *o.camera
               : render::namedView(o.view, box, static_cast<double>(o.width) / o.height);
  OffscreenView view;
  render::writePng(png, o.width, o.height, view.image(list, camera, o.width, o.height));
}

}  // namespace glissade::cli
