#include "render/osmesa_context.h"

#include <GL/osmesa.h>

#include <stdexcept>
#include <vector>

namespace glissade::render {

struct OsmesaContext::Impl {
  OSMesaContext ctx = nullptr;
  std::vector<unsigned char> buffer = std::vector<unsigned char>(16 * 16 * 4);  // unused target
};

OsmesaContext::OsmesaContext() : impl_(std::make_unique<Impl>()) {
  const int attribs[] = {OSMESA_FORMAT,
                         OSMESA_RGBA,
                         OSMESA_DEPTH_BITS,
                         24,
                         OSMESA_PROFILE,
                         OSMESA_CORE_PROFILE,
                         OSMESA_CONTEXT_MAJOR_VERSION,
                         3,
                         OSMESA_CONTEXT_MINOR_VERSION,
                         3,
                         0};
  impl_->ctx = OSMesaCreateContextAttribs(attribs, nullptr);
  if (!impl_->ctx) throw std::runtime_error("OSMesa: cannot create an OpenGL 3.3 core context");
  makeCurrent();
}

OsmesaContext::~OsmesaContext() {
  OSMesaDestroyContext(impl_->ctx);
}

void OsmesaContext::makeCurrent() {
  if (!OSMesaMakeCurrent(impl_->ctx, impl_->buffer.data(), GL_UNSIGNED_BYTE, 16, 16))
    throw std::runtime_error("OSMesa: cannot make the context current");
}

GetProcAddress OsmesaContext::procAddress() const {
  return [](const char* name) { return reinterpret_cast<void*>(OSMesaGetProcAddress(name)); };
}

}  // namespace glissade::render
