#pragma once
#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

#include "render/camera.h"
#include "render/draw_list.h"

namespace glissade::render {

/// What the last draw drew: mesh draw calls, triangles, meshes culled outside the view.
struct RenderStats {
  int draws = 0;
  long triangles = 0;
  int culled = 0;
};

/// The level of detail interactive views draw with (GlRenderer::setLevelOfDetail): half a
/// pixel keeps thin parts (a lamp's stem, a chair's tubes) that a pixel's error would drop.
constexpr float kInteractiveLevelOfDetail = 0.5f;

/// Looks a GL function up by name (OSMesaGetProcAddress, QOpenGLContext::getProcAddress, ...).
using GetProcAddress = std::function<void*(const char*)>;

/// Draws a DrawList with OpenGL 3.3 core: lit meshes (per-vertex colours where the mesh has
/// them), unlit lines. The same code runs in an OSMesa context and in Qt's. Needs its context
/// current for every call, the destructor included.
class GlRenderer {
 public:
  /// Loads the functions it uses; throws std::runtime_error naming one that is missing.
  explicit GlRenderer(const GetProcAddress& getProcAddress);
  ~GlRenderer();
  GlRenderer(const GlRenderer&) = delete;
  GlRenderer& operator=(const GlRenderer&) = delete;

  /// Draws into the bound framebuffer, viewport width x height. The scene's objects (meshes
  /// with a pick tag >= 0) are merged by texture and floor cell, once until one changes; every
  /// mesh and merged batch outside the view is skipped.
  void draw(const DrawList& list, const Camera& camera, int width, int height);
  /// Draws multisampled into a framebuffer kept for the purpose, then resolves into the bound
  /// one (a window's framebuffer without samples of its own); plain draw where the context has
  /// no multisampling.
  void drawMultisampled(const DrawList& list, const Camera& camera, int width, int height,
                        int samples = 4);
  /// Draws into an offscreen framebuffer, multisampled (`samples` > 1) where the context can,
  /// else rendered `samples` times larger per side and averaged down. Returns RGBA rows from
  /// the top.
  std::vector<std::uint8_t> image(const DrawList& list, const Camera& camera, int width, int height,
                                  int samples = 4);
  const RenderStats& stats() const;
  /// Draws the scene's merged objects with simplified levels where their error covers at
  /// most `pixels` on screen (MeshBatch::meshFor); 0, the default, draws full detail.
  void setLevelOfDetail(float pixels);

 private:
  void drawAxesTriad(const Camera& camera, int width, int height);
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace glissade::render
