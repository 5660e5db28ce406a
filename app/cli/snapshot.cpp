#include "app/cli/snapshot.h"

#include "render/png_file.h"

namespace glissade::cli {

void writeSnapshot(const scene::Scene& s, const Eigen::VectorXd& q, const render::SceneContent& c,
                   const SnapshotOptions& o, const std::string& png) {
  Eigen::AlignedBox3d box;
  const render::DrawList list = render::sceneDrawList(s, q, c, o.overlays, &box);
  const render::Camera camera =
      o.camera ? *o.camera
               : render::namedView(o.view, box, static_cast<double>(o.width) / o.height);
  render::OffscreenView view;
  view.setLevelOfDetail(o.lod_pixels);
  render::writePng(png, o.width, o.height, view.image(list, camera, o.width, o.height));
}

}  // namespace glissade::cli
