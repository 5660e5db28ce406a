#pragma once
#include <cstdint>
#include <vector>

#include "render/gl_renderer.h"
#include "render/osmesa_context.h"

namespace glissade::render {

/// An OSMesa context and a renderer, kept for many frames (on the thread that made them).
class OffscreenView {
 public:
  OffscreenView();
  std::vector<std::uint8_t> image(const DrawList& list, const Camera& camera, int width,
                                  int height);
  /// GlRenderer::setLevelOfDetail: 0, the default, renders full detail.
  void setLevelOfDetail(float pixels) { renderer_.setLevelOfDetail(pixels); }

 private:
  OsmesaContext context_;
  GlRenderer renderer_;
};

}  // namespace glissade::render
