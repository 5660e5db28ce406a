#include "app/cli/snapshot.h"

#include "render/png_file.h"

namespace glissade::cli {

OffscreenView::OffscreenView() : renderer_(context_.procAddress()) {}

std::vector<std::uint8_t> OffscreenView::image(const render::DrawList& list,
                                               const render::Camera& camera, int width,
                                               int height) {
  context_.makeCurrent();
  return renderer_.image(list, camera, width, height);
}

void writeSnapshot(const scene::Scene& s, const Eigen::VectorXd& q, const render::SceneContent& c,
                   const SnapshotOptions& o, const std::string& png) {
  Eigen::AlignedBox3d box;
  const render::DrawList list = render::sceneDrawList(s, q, c, o.overlays, &box);
  const render::Camera camera =
      o.camera ? *o.camera
               : render::namedView(o.view, box, static_cast<double>(o.width) / o.height);
  OffscreenView view;
  render::writePng(png, o.width, o.height, view.image(list, camera, o.width, o.height));
}

}  // namespace glissade::cli
