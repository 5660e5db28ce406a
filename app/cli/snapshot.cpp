#include "app/cli/snapshot.h"

#include "core/model/kinematics.h"
#include "render/gl_renderer.h"
#include "render/osmesa_context.h"
#include "render/png_file.h"

namespace glissade::cli {

void writeSnapshot(const scene::Scene& s, const Eigen::VectorXd& q,
                   const walk::WalkTrajectory* walk, double t, const SnapshotOptions& o,
                   const std::string& png) {
  render::DrawList list;
  render::addEnvironment(list, s);
  model::RobotData d(*s.robot);
  model::forwardKinematics(*s.robot, d, q);
  render::addRobot(list, *s.robot, d);
  const Eigen::AlignedBox3d scene_box = list.bounds;
  render::addFloorGrid(list, scene_box);
  if (walk) render::addWalkOverlays(list, *s.robot, *walk, t, o.overlays);
  const render::Camera camera =
      o.camera ? *o.camera : render::frameBox(scene_box, static_cast<double>(o.width) / o.height);
  render::OsmesaContext context;
  render::GlRenderer renderer(context.procAddress());
  render::writePng(png, o.width, o.height, renderer.image(list, camera, o.width, o.height));
}

}  // namespace glissade::cli
