#include "render/gl_renderer.h"

#include "render/mesh_batch.h"

#include <GL/glcorearb.h>

#include <algorithm>
#include <map>
#include <stdexcept>
#include <string>

namespace glissade::render {

namespace {

// The GL 3.3 core functions used, loaded by name.
// clang-format off
#define GLISSADE_GL_FUNCTIONS(X) \
  X(PFNGLACTIVETEXTUREPROC, ActiveTexture) \
  X(PFNGLATTACHSHADERPROC, AttachShader) \
  X(PFNGLBINDBUFFERPROC, BindBuffer) \
  X(PFNGLBINDFRAMEBUFFERPROC, BindFramebuffer) \
  X(PFNGLBINDRENDERBUFFERPROC, BindRenderbuffer) \
  X(PFNGLBINDTEXTUREPROC, BindTexture) \
  X(PFNGLBINDVERTEXARRAYPROC, BindVertexArray) \
  X(PFNGLBLENDFUNCPROC, BlendFunc) \
  X(PFNGLBLENDFUNCSEPARATEPROC, BlendFuncSeparate) \
  X(PFNGLBLITFRAMEBUFFERPROC, BlitFramebuffer) \
  X(PFNGLBUFFERDATAPROC, BufferData) \
  X(PFNGLCHECKFRAMEBUFFERSTATUSPROC, CheckFramebufferStatus) \
  X(PFNGLCLEARPROC, Clear) \
  X(PFNGLCLEARCOLORPROC, ClearColor) \
  X(PFNGLCOMPILESHADERPROC, CompileShader) \
  X(PFNGLCREATEPROGRAMPROC, CreateProgram) \
  X(PFNGLCREATESHADERPROC, CreateShader) \
  X(PFNGLDELETEBUFFERSPROC, DeleteBuffers) \
  X(PFNGLDELETEFRAMEBUFFERSPROC, DeleteFramebuffers) \
  X(PFNGLDELETEPROGRAMPROC, DeleteProgram) \
  X(PFNGLDELETERENDERBUFFERSPROC, DeleteRenderbuffers) \
  X(PFNGLDELETESHADERPROC, DeleteShader) \
  X(PFNGLDELETETEXTURESPROC, DeleteTextures) \
  X(PFNGLDELETEVERTEXARRAYSPROC, DeleteVertexArrays) \
  X(PFNGLDEPTHFUNCPROC, DepthFunc) \
  X(PFNGLDEPTHMASKPROC, DepthMask) \
  X(PFNGLDISABLEPROC, Disable) \
  X(PFNGLDRAWARRAYSPROC, DrawArrays) \
  X(PFNGLDRAWELEMENTSPROC, DrawElements) \
  X(PFNGLENABLEPROC, Enable) \
  X(PFNGLENABLEVERTEXATTRIBARRAYPROC, EnableVertexAttribArray) \
  X(PFNGLFRAMEBUFFERRENDERBUFFERPROC, FramebufferRenderbuffer) \
  X(PFNGLGENBUFFERSPROC, GenBuffers) \
  X(PFNGLGENFRAMEBUFFERSPROC, GenFramebuffers) \
  X(PFNGLGENRENDERBUFFERSPROC, GenRenderbuffers) \
  X(PFNGLGENTEXTURESPROC, GenTextures) \
  X(PFNGLGENVERTEXARRAYSPROC, GenVertexArrays) \
  X(PFNGLGENERATEMIPMAPPROC, GenerateMipmap) \
  X(PFNGLGETINTEGERVPROC, GetIntegerv) \
  X(PFNGLGETPROGRAMINFOLOGPROC, GetProgramInfoLog) \
  X(PFNGLGETPROGRAMIVPROC, GetProgramiv) \
  X(PFNGLGETSHADERINFOLOGPROC, GetShaderInfoLog) \
  X(PFNGLGETSHADERIVPROC, GetShaderiv) \
  X(PFNGLGETUNIFORMLOCATIONPROC, GetUniformLocation) \
  X(PFNGLLINKPROGRAMPROC, LinkProgram) \
  X(PFNGLPIXELSTOREIPROC, PixelStorei) \
  X(PFNGLPOLYGONOFFSETPROC, PolygonOffset) \
  X(PFNGLREADPIXELSPROC, ReadPixels) \
  X(PFNGLRENDERBUFFERSTORAGEMULTISAMPLEPROC, RenderbufferStorageMultisample) \
  X(PFNGLSHADERSOURCEPROC, ShaderSource) \
  X(PFNGLTEXIMAGE2DPROC, TexImage2D) \
  X(PFNGLTEXPARAMETERIPROC, TexParameteri) \
  X(PFNGLUNIFORM1IPROC, Uniform1i) \
  X(PFNGLUNIFORM3FVPROC, Uniform3fv) \
  X(PFNGLUNIFORM4FVPROC, Uniform4fv) \
  X(PFNGLUNIFORMMATRIX4FVPROC, UniformMatrix4fv) \
  X(PFNGLUSEPROGRAMPROC, UseProgram) \
  X(PFNGLVERTEXATTRIBPOINTERPROC, VertexAttribPointer) \
  X(PFNGLVIEWPORTPROC, Viewport)
// clang-format on

struct Gl {
#define GLISSADE_DECLARE(type, name) type name = nullptr;
  GLISSADE_GL_FUNCTIONS(GLISSADE_DECLARE)
#undef GLISSADE_DECLARE
};

const char* kMeshVertex = R"(#version 330 core
layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;
layout(location = 2) in vec4 color;
layout(location = 3) in vec2 uv;
uniform mat4 mvp;
uniform mat4 model;
uniform vec4 tint;
uniform int vertex_colors;
out vec3 n;
out vec4 c;
out vec2 t;
void main() {
  gl_Position = mvp * vec4(position, 1.0);
  n = mat3(model) * normal;  // models are rotations times positive scales: renormalised below
  // Vertices the file gave no colour are marked negative: the object's colour applies. The
  // tint's alpha applies to all (a see-through object, a stale plan's robot).
  c = vertex_colors != 0 && color.r >= 0.0 ? vec4(color.rgb, color.a * tint.a) : tint;
  t = uv;
}
)";

const char* kMeshFragment = R"(#version 330 core
in vec3 n;
in vec4 c;
in vec2 t;
uniform vec3 light;
uniform int textured;
uniform sampler2D image;
out vec4 frag;
void main() {
  vec3 nn = normalize(n);
  float d = abs(dot(nn, light));  // two-sided: open meshes look right from inside too
  // Parts of a textured mesh without the texture have coordinates (-1, -1).
  vec4 base = textured != 0 && t.x >= 0.0 ? texture(image, t) * vec4(1.0, 1.0, 1.0, c.a) : c;
  frag = vec4(base.rgb * (0.35 + 0.65 * d), base.a);
}
)";

const char* kLineVertex = R"(#version 330 core
layout(location = 0) in vec3 position;
uniform mat4 mvp;
void main() { gl_Position = mvp * vec4(position, 1.0); }
)";

const char* kLineFragment = R"(#version 330 core
uniform vec4 tint;
out vec4 frag;
void main() { frag = tint; }
)";

struct GpuMesh {
  GLuint vao = 0, buffers[5] = {0, 0, 0, 0, 0};
  GLsizei count = 0;
  bool colors = false;
  Eigen::Vector3f lo = Eigen::Vector3f::Zero(), hi = Eigen::Vector3f::Zero();  ///< local bounds
};

}  // namespace

struct GlRenderer::Impl {
  Gl gl;
  GLuint mesh_program = 0, line_program = 0;
  GLuint line_vao = 0, line_buffer = 0;
  std::map<const model::Mesh*, GpuMesh> meshes;
  std::vector<std::shared_ptr<const model::Mesh>> keep;  // cached meshes stay alive
  std::map<const Image*, GLuint> textures;
  std::vector<std::shared_ptr<const Image>> keep_images;
  // drawMultisampled's framebuffer, remade when the size or sample count changes.
  GLuint ms_fbo = 0, ms_rbo[2] = {0, 0};
  int ms_width = 0, ms_height = 0, ms_samples = 0;

  GLuint texture(const std::shared_ptr<const Image>& image) {
    auto it = textures.find(image.get());
    if (it != textures.end()) return it->second;
    GLuint id = 0;
    gl.GenTextures(1, &id);
    gl.BindTexture(GL_TEXTURE_2D, id);
    gl.PixelStorei(GL_UNPACK_ALIGNMENT, 1);
    // Rows from the top, and OBJ's v runs upward: uploading as is puts v = 0 at the bottom row.
    std::vector<std::uint8_t> flipped(image->rgba.size());
    const size_t row = static_cast<size_t>(image->width) * 4;
    for (int y = 0; y < image->height; ++y)
      std::copy_n(image->rgba.begin() + (image->height - 1 - y) * row, row,
                  flipped.begin() + y * row);
    gl.TexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, image->width, image->height, 0, GL_RGBA,
                  GL_UNSIGNED_BYTE, flipped.data());
    gl.GenerateMipmap(GL_TEXTURE_2D);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    keep_images.push_back(image);
    return textures.emplace(image.get(), id).first->second;
  }

  GLuint compile(GLenum type, const char* source) {
    const GLuint s = gl.CreateShader(type);
    gl.ShaderSource(s, 1, &source, nullptr);
    gl.CompileShader(s);
    GLint ok = 0;
    gl.GetShaderiv(s, GL_COMPILE_STATUS, &ok);
    if (!ok) {
      char log[1024];
      gl.GetShaderInfoLog(s, sizeof log, nullptr, log);
      throw std::runtime_error(std::string("GlRenderer: shader does not compile: ") + log);
    }
    return s;
  }

  GLuint program(const char* vs, const char* fs) {
    const GLuint p = gl.CreateProgram();
    const GLuint v = compile(GL_VERTEX_SHADER, vs), f = compile(GL_FRAGMENT_SHADER, fs);
    gl.AttachShader(p, v);
    gl.AttachShader(p, f);
    gl.LinkProgram(p);
    gl.DeleteShader(v);
    gl.DeleteShader(f);
    GLint ok = 0;
    gl.GetProgramiv(p, GL_LINK_STATUS, &ok);
    if (!ok) {
      char log[1024];
      gl.GetProgramInfoLog(p, sizeof log, nullptr, log);
      throw std::runtime_error(std::string("GlRenderer: program does not link: ") + log);
    }
    return p;
  }

  const GpuMesh& upload(const std::shared_ptr<const model::Mesh>& mesh) {
    auto it = meshes.find(mesh.get());
    if (it != meshes.end()) return it->second;
    GpuMesh g;
    gl.GenVertexArrays(1, &g.vao);
    gl.BindVertexArray(g.vao);
    gl.GenBuffers(5, g.buffers);
    auto attribute = [&](int index, GLuint buffer, const void* data, size_t bytes, int size) {
      gl.BindBuffer(GL_ARRAY_BUFFER, buffer);
      gl.BufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(bytes), data, GL_STATIC_DRAW);
      gl.EnableVertexAttribArray(index);
      gl.VertexAttribPointer(index, size, GL_FLOAT, GL_FALSE, 0, nullptr);
    };
    const size_t n = mesh->positions.size();
    attribute(0, g.buffers[0], mesh->positions.data(), n * sizeof(Eigen::Vector3f), 3);
    if (mesh->normals.size() == n)
      attribute(1, g.buffers[1], mesh->normals.data(), n * sizeof(Eigen::Vector3f), 3);
    g.colors = mesh->colors.size() == n && n > 0;
    if (g.colors) attribute(2, g.buffers[2], mesh->colors.data(), n * sizeof(Eigen::Vector4f), 4);
    if (mesh->uvs.size() == n && n > 0)
      attribute(3, g.buffers[4], mesh->uvs.data(), n * sizeof(Eigen::Vector2f), 2);
    gl.BindBuffer(GL_ELEMENT_ARRAY_BUFFER, g.buffers[3]);
    gl.BufferData(GL_ELEMENT_ARRAY_BUFFER,
                  static_cast<GLsizeiptr>(mesh->triangles.size() * sizeof(Eigen::Vector3i)),
                  mesh->triangles.data(), GL_STATIC_DRAW);
    g.count = static_cast<GLsizei>(3 * mesh->triangles.size());
    g.lo = mesh->lower();
    g.hi = mesh->upper();
    gl.BindVertexArray(0);
    keep.push_back(mesh);
    return meshes.emplace(mesh.get(), g).first->second;
  }

  void release(const model::Mesh* mesh) {
    auto it = meshes.find(mesh);
    if (it == meshes.end()) return;
    gl.DeleteBuffers(5, it->second.buffers);
    gl.DeleteVertexArrays(1, &it->second.vao);
    meshes.erase(it);
    keep.erase(
        std::remove_if(keep.begin(), keep.end(), [&](const auto& k) { return k.get() == mesh; }),
        keep.end());
  }

  // The environment's objects merged (batchMeshes), remade when any of them changes.
  void updateBatches(const std::vector<const DrawMesh*>& statics) {
    const std::uint64_t signature = batchSignature(statics);
    if (signature == batch_signature) return;
    for (const MeshBatch& b : batches) {
      release(b.mesh.get());
      for (const auto& level : b.coarser) release(level.mesh.get());
    }
    batches = batchMeshes(statics, 4.f, lod_pixels > 0);
    batch_signature = signature;
  }

  std::vector<MeshBatch> batches;
  std::uint64_t batch_signature = 0;
  float lod_pixels = 0;
  RenderStats stats;
};

GlRenderer::GlRenderer(const GetProcAddress& get) : impl_(std::make_unique<Impl>()) {
  Gl& gl = impl_->gl;
#define GLISSADE_LOAD(type, name)                                   \
  gl.name = reinterpret_cast<type>(get("gl" #name));                \
  if (!gl.name)                                                     \
    throw std::runtime_error("GlRenderer: OpenGL function gl" #name \
                             " is missing ("                        \
                             "OpenGL 3.3 core expected)");
  GLISSADE_GL_FUNCTIONS(GLISSADE_LOAD)
#undef GLISSADE_LOAD
  impl_->mesh_program = impl_->program(kMeshVertex, kMeshFragment);
  impl_->line_program = impl_->program(kLineVertex, kLineFragment);
  gl.GenVertexArrays(1, &impl_->line_vao);
  gl.GenBuffers(1, &impl_->line_buffer);
}

GlRenderer::~GlRenderer() {
  Gl& gl = impl_->gl;
  if (impl_->ms_fbo) {
    gl.DeleteFramebuffers(1, &impl_->ms_fbo);
    gl.DeleteRenderbuffers(2, impl_->ms_rbo);
  }
  for (auto& [image, id] : impl_->textures) gl.DeleteTextures(1, &id);
  for (auto& [mesh, g] : impl_->meshes) {
    gl.DeleteBuffers(5, g.buffers);
    gl.DeleteVertexArrays(1, &g.vao);
  }
  gl.DeleteBuffers(1, &impl_->line_buffer);
  gl.DeleteVertexArrays(1, &impl_->line_vao);
  gl.DeleteProgram(impl_->mesh_program);
  gl.DeleteProgram(impl_->line_program);
}

void GlRenderer::setLevelOfDetail(float pixels) {
  if ((pixels > 0) != (impl_->lod_pixels > 0)) impl_->batch_signature = 0;  // levels to make
  impl_->lod_pixels = pixels;
}

const RenderStats& GlRenderer::stats() const {
  return impl_->stats;
}

void GlRenderer::draw(const DrawList& list, const Camera& camera, int width, int height) {
  Impl& im = *impl_;
  Gl& gl = im.gl;
  gl.Viewport(0, 0, width, height);
  const Eigen::Vector4f& bg = list.background;
  gl.ClearColor(bg.x(), bg.y(), bg.z(), bg.w());
  gl.Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  gl.Enable(GL_DEPTH_TEST);
  gl.DepthFunc(GL_LEQUAL);
  const Eigen::Matrix4f vp =
      (camera.projection(static_cast<double>(width) / height) * camera.view()).cast<float>();
  // Light from over the camera's shoulder.
  const Eigen::Vector3f light =
      ((camera.eye - camera.target).normalized() + Eigen::Vector3d(0, 0, 0.6))
          .normalized()
          .cast<float>();

  gl.UseProgram(im.mesh_program);
  const GLint u_mvp = gl.GetUniformLocation(im.mesh_program, "mvp");
  const GLint u_model = gl.GetUniformLocation(im.mesh_program, "model");
  const GLint u_tint = gl.GetUniformLocation(im.mesh_program, "tint");
  const GLint u_vc = gl.GetUniformLocation(im.mesh_program, "vertex_colors");
  const GLint u_light = gl.GetUniformLocation(im.mesh_program, "light");
  const GLint u_textured = gl.GetUniformLocation(im.mesh_program, "textured");
  gl.Uniform1i(gl.GetUniformLocation(im.mesh_program, "image"), 0);
  gl.ActiveTexture(GL_TEXTURE0);
  gl.Uniform3fv(u_light, 1, light.data());
  // Lines drawn after meshes with a small offset win depth ties on the floor.
  gl.Enable(GL_POLYGON_OFFSET_FILL);
  gl.PolygonOffset(1, 1);
  im.stats = {};
  auto drawMesh = [&](const std::shared_ptr<const model::Mesh>& mesh, const Eigen::Matrix4f& model,
                      const Eigen::Vector4f& color, const std::shared_ptr<const Image>& texture,
                      bool tinted) {
    const GpuMesh& g = im.upload(mesh);
    const Eigen::Matrix4f mvp = vp * model;
    if (outsideView(vp, worldBounds(model, g.lo, g.hi))) {
      ++im.stats.culled;
      return;
    }
    gl.UniformMatrix4fv(u_mvp, 1, GL_FALSE, mvp.data());
    gl.UniformMatrix4fv(u_model, 1, GL_FALSE, model.data());
    gl.Uniform4fv(u_tint, 1, color.data());
    gl.Uniform1i(u_vc, g.colors && !tinted ? 1 : 0);
    const bool textured = texture && !tinted;  // one colour means one colour
    gl.Uniform1i(u_textured, textured ? 1 : 0);
    if (textured) gl.BindTexture(GL_TEXTURE_2D, im.texture(texture));
    gl.BindVertexArray(g.vao);
    gl.DrawElements(GL_TRIANGLES, g.count, GL_UNSIGNED_INT, nullptr);
    ++im.stats.draws;
    im.stats.triangles += g.count / 3;
  };
  // Scene objects change only when edited: merged, they take a few draw calls, not hundreds.
  // Not those drawn see-through or in one colour (a failed plan's obstacle).
  auto merged = [](const DrawMesh& d) { return d.pick >= 0 && d.color.w() >= 1 && !d.tinted; };
  std::vector<const DrawMesh*> statics;
  for (const DrawMesh& d : list.meshes)
    if (merged(d)) statics.push_back(&d);
  im.updateBatches(statics);
  // Nearest first: llvmpipe's early depth test then skips the shading of what is behind.
  std::vector<std::pair<float, const MeshBatch*>> order;
  const Eigen::Vector3f eye = camera.eye.cast<float>();
  for (const MeshBatch& b : im.batches) order.emplace_back(b.bounds.exteriorDistance(eye), &b);
  std::sort(order.begin(), order.end(),
            [](const auto& a, const auto& b) { return a.first < b.first; });
  const float pixels_per_radian =
      0.5f * static_cast<float>(height) / std::tan(static_cast<float>(camera.fov_y * M_PI / 360));
  for (const auto& [distance, b] : order)
    drawMesh(b->meshFor(distance, pixels_per_radian, im.lod_pixels), Eigen::Matrix4f::Identity(),
             Eigen::Vector4f::Ones(), b->texture, false);
  for (const DrawMesh& d : list.meshes)
    if (!merged(d) && d.color.w() >= 1) drawMesh(d.mesh, d.model, d.color, d.texture, d.tinted);
  // Translucent meshes (a simulated robot over the planned one, a see-through object) last,
  // blended over the rest without hiding each other.
  gl.Enable(GL_BLEND);
  // The frame stays opaque: a window composites a translucent pixel with what is behind it
  // (the robot came out cyan over a red ghost).
  gl.BlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ZERO, GL_ONE);
  gl.DepthMask(GL_FALSE);
  for (const DrawMesh& d : list.meshes)
    if (d.color.w() < 1) drawMesh(d.mesh, d.model, d.color, d.texture, d.tinted);
  gl.DepthMask(GL_TRUE);
  gl.Disable(GL_BLEND);
  gl.Disable(GL_POLYGON_OFFSET_FILL);

  gl.UseProgram(im.line_program);
  const GLint l_mvp = gl.GetUniformLocation(im.line_program, "mvp");
  const GLint l_tint = gl.GetUniformLocation(im.line_program, "tint");
  gl.UniformMatrix4fv(l_mvp, 1, GL_FALSE, vp.data());
  gl.BindVertexArray(im.line_vao);
  gl.BindBuffer(GL_ARRAY_BUFFER, im.line_buffer);
  gl.EnableVertexAttribArray(0);
  gl.VertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 0, nullptr);
  for (const DrawLines& l : list.lines) {
    if (l.points.empty()) continue;
    gl.BufferData(GL_ARRAY_BUFFER,
                  static_cast<GLsizeiptr>(l.points.size() * sizeof(Eigen::Vector3f)),
                  l.points.data(), GL_STREAM_DRAW);
    gl.Uniform4fv(l_tint, 1, l.color.data());
    if (l.on_top) gl.Disable(GL_DEPTH_TEST);
    gl.DrawArrays(GL_LINES, 0, static_cast<GLsizei>(l.points.size()));
    if (l.on_top) gl.Enable(GL_DEPTH_TEST);
  }
  if (list.axes_triad) drawAxesTriad(camera, width, height);
  gl.BindVertexArray(0);
  gl.UseProgram(0);
}

void GlRenderer::drawAxesTriad(const Camera& camera, int width, int height) {
  Gl& gl = impl_->gl;
  // In a square of its own, the camera's turn only: each axis in clip space, three pixels
  // thick (core-profile lines are one pixel wide).
  const int side = std::max(48, std::min(width, height) / 7);
  gl.Viewport(0, 0, side, side);
  gl.Disable(GL_DEPTH_TEST);
  const Eigen::Matrix4f identity = Eigen::Matrix4f::Identity();
  gl.UniformMatrix4fv(gl.GetUniformLocation(impl_->line_program, "mvp"), 1, GL_FALSE,
                      identity.data());
  const Eigen::Matrix3f turn = camera.view().topLeftCorner<3, 3>().cast<float>();
  const float px = 2.0f / static_cast<float>(side);
  for (int a = 0; a < 3; ++a) {
    Eigen::Vector3f tip = 0.8f * turn.col(a);
    tip.z() = 0;
    std::vector<Eigen::Vector3f> points;
    for (const Eigen::Vector3f& d :
         {Eigen::Vector3f(0, 0, 0), Eigen::Vector3f(px, 0, 0), Eigen::Vector3f(0, px, 0)}) {
      points.push_back(d);
      points.push_back(tip + d);
    }
    Eigen::Vector4f color(0.15f, 0.15f, 0.15f, 1);
    color[a] = 0.85f;
    gl.BufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(points.size() * sizeof(points[0])),
                  points.data(), GL_STREAM_DRAW);
    gl.Uniform4fv(gl.GetUniformLocation(impl_->line_program, "tint"), 1, color.data());
    gl.DrawArrays(GL_LINES, 0, static_cast<GLsizei>(points.size()));
  }
  gl.Enable(GL_DEPTH_TEST);
  gl.Viewport(0, 0, width, height);
}

void GlRenderer::drawMultisampled(const DrawList& list, const Camera& camera, int width, int height,
                                  int samples) {
  Impl& im = *impl_;
  Gl& gl = im.gl;
  GLint max_samples = 0;
  gl.GetIntegerv(GL_MAX_SAMPLES, &max_samples);
  samples = std::min(samples, static_cast<int>(max_samples));
  if (samples <= 1) return draw(list, camera, width, height);
  GLint target = 0;
  gl.GetIntegerv(GL_FRAMEBUFFER_BINDING, &target);
  if (!im.ms_fbo || im.ms_width != width || im.ms_height != height || im.ms_samples != samples) {
    if (im.ms_fbo) {
      gl.DeleteFramebuffers(1, &im.ms_fbo);
      gl.DeleteRenderbuffers(2, im.ms_rbo);
    }
    gl.GenFramebuffers(1, &im.ms_fbo);
    gl.GenRenderbuffers(2, im.ms_rbo);
    gl.BindFramebuffer(GL_FRAMEBUFFER, im.ms_fbo);
    const GLenum formats[2] = {GL_RGBA8, GL_DEPTH_COMPONENT24};
    const GLenum attachments[2] = {GL_COLOR_ATTACHMENT0, GL_DEPTH_ATTACHMENT};
    for (int k = 0; k < 2; ++k) {
      gl.BindRenderbuffer(GL_RENDERBUFFER, im.ms_rbo[k]);
      gl.RenderbufferStorageMultisample(GL_RENDERBUFFER, samples, formats[k], width, height);
      gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, attachments[k], GL_RENDERBUFFER, im.ms_rbo[k]);
    }
    im.ms_width = width;
    im.ms_height = height;
    im.ms_samples = samples;
  }
  gl.BindFramebuffer(GL_FRAMEBUFFER, im.ms_fbo);
  draw(list, camera, width, height);
  gl.BindFramebuffer(GL_READ_FRAMEBUFFER, im.ms_fbo);
  gl.BindFramebuffer(GL_DRAW_FRAMEBUFFER, static_cast<GLuint>(target));
  gl.BlitFramebuffer(0, 0, width, height, 0, 0, width, height, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  gl.BindFramebuffer(GL_FRAMEBUFFER, static_cast<GLuint>(target));
}

std::vector<std::uint8_t> GlRenderer::image(const DrawList& list, const Camera& camera, int width,
                                            int height, int samples) {
  Gl& gl = impl_->gl;
  GLint max_samples = 0;
  gl.GetIntegerv(GL_MAX_SAMPLES, &max_samples);
  const bool msaa = samples > 1 && max_samples >= samples;
  const int scale = msaa || samples <= 1 ? 1 : samples / 2 + 1;  // supersampling otherwise
  const int w = width * scale, h = height * scale;
  GLint previous = 0;
  gl.GetIntegerv(GL_FRAMEBUFFER_BINDING, &previous);
  // Draw framebuffer (multisampled when the context can), then a resolved one to read.
  GLuint fbo[2], rbo[3];
  gl.GenFramebuffers(2, fbo);
  gl.GenRenderbuffers(3, rbo);
  gl.BindFramebuffer(GL_FRAMEBUFFER, fbo[0]);
  gl.BindRenderbuffer(GL_RENDERBUFFER, rbo[0]);
  gl.RenderbufferStorageMultisample(GL_RENDERBUFFER, msaa ? samples : 0, GL_RGBA8, w, h);
  gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, rbo[0]);
  gl.BindRenderbuffer(GL_RENDERBUFFER, rbo[1]);
  gl.RenderbufferStorageMultisample(GL_RENDERBUFFER, msaa ? samples : 0, GL_DEPTH_COMPONENT24, w,
                                    h);
  gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, rbo[1]);
  if (gl.CheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
    throw std::runtime_error("GlRenderer: offscreen framebuffer incomplete");
  draw(list, camera, w, h);
  gl.BindFramebuffer(GL_FRAMEBUFFER, fbo[1]);
  gl.BindRenderbuffer(GL_RENDERBUFFER, rbo[2]);
  gl.RenderbufferStorageMultisample(GL_RENDERBUFFER, 0, GL_RGBA8, w, h);
  gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, rbo[2]);
  gl.BindFramebuffer(GL_READ_FRAMEBUFFER, fbo[0]);
  gl.BindFramebuffer(GL_DRAW_FRAMEBUFFER, fbo[1]);
  gl.BlitFramebuffer(0, 0, w, h, 0, 0, w, h, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  gl.BindFramebuffer(GL_READ_FRAMEBUFFER, fbo[1]);
  std::vector<std::uint8_t> big(static_cast<size_t>(w) * h * 4);
  gl.PixelStorei(GL_PACK_ALIGNMENT, 1);
  gl.ReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, big.data());
  gl.BindFramebuffer(GL_FRAMEBUFFER, static_cast<GLuint>(previous));
  gl.DeleteFramebuffers(2, fbo);
  gl.DeleteRenderbuffers(3, rbo);
  // Flip to rows from the top, averaging scale x scale blocks when supersampled.
  std::vector<std::uint8_t> out(static_cast<size_t>(width) * height * 4);
  const size_t row = static_cast<size_t>(width) * 4;
  if (scale == 1) {
    for (int y = 0; y < height; ++y)
      std::copy_n(big.begin() + (height - 1 - y) * row, row, out.begin() + y * row);
    return out;
  }
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x)
      for (int c = 0; c < 4; ++c) {
        int sum = 0;
        for (int dy = 0; dy < scale; ++dy)
          for (int dx = 0; dx < scale; ++dx)
            sum +=
                big[(static_cast<size_t>(h - 1 - (y * scale + dy)) * w + x * scale + dx) * 4 + c];
        out[(static_cast<size_t>(y) * width + x) * 4 + c] =
            static_cast<std::uint8_t>((sum + scale * scale / 2) / (scale * scale));
      }
  return out;
}

}  // namespace glissade::render
