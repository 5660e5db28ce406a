#include "render/offscreen_view.h"

namespace glissade::render {

OffscreenView::OffscreenView() : renderer_(context_.procAddress()) {}

std::vector<std::uint8_t> OffscreenView::image(const DrawList& list, const Camera& camera,
                                               int width, int height) {
  context_.makeCurrent();
  return renderer_.image(list, camera, width, height);
}

}  // namespace glissade::render
