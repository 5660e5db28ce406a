#pragma once
#include <memory>

#include "render/gl_renderer.h"

namespace glissade::render {

/// An OpenGL 3.3 core context on OSMesa (Mesa's software rasteriser): no display needed.
/// Current from construction on; GlRenderer draws offscreen framebuffers in it.
class OsmesaContext {
 public:
  /// Throws std::runtime_error when OSMesa cannot make a core-profile context.
  OsmesaContext();
  ~OsmesaContext();
  OsmesaContext(const OsmesaContext&) = delete;
  OsmesaContext& operator=(const OsmesaContext&) = delete;

  void makeCurrent();
  GetProcAddress procAddress() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace glissade::render
