#pragma once
#include <QElapsedTimer>
#include <QOpenGLWidget>
#include <QTimer>
#include <memory>
#include <optional>
#include <vector>

#include "render/camera.h"
#include "render/draw_list.h"
#include "render/gl_renderer.h"
#include "render/picking.h"

namespace glissade::widgets {

/// What the left button does in the viewport beyond moving the camera: placing a goal, dragging
/// the gizmo. press returns false to leave the drag to the camera (orbit).
class ViewportTool {
 public:
  virtual ~ViewportTool() = default;
  virtual bool press(const QPointF& pos, Qt::KeyboardModifiers modifiers) = 0;
  virtual void drag(const QPointF& /*pos*/) {}
  virtual void release(const QPointF& /*pos*/) {}
};

/// Frame timing over the last frames painted.
struct FrameStats {
  int frames = 0;
  double median_interval_ms = 0;  ///< between consecutive paints (what the eye sees)
  double median_paint_ms = 0;     ///< building and issuing the frame in paintGL
  render::RenderStats last;       ///< what the last frame drew
  double fps() const { return median_interval_ms > 0 ? 1000 / median_interval_ms : 0; }
};

/// A thin QOpenGLWidget over render::GlRenderer: draws a DrawList through a Camera. Left drag
/// orbits (unless the tool takes it), right or middle drag and shift-left pan, the wheel zooms
/// toward the point under the cursor.
class Viewport : public QOpenGLWidget {
  Q_OBJECT
 public:
  explicit Viewport(QWidget* parent = nullptr);
  ~Viewport() override;

  void setDrawList(render::DrawList list);
  const render::DrawList& drawList() const { return list_; }
  const render::Camera& camera() const { return camera_; }
  void setCamera(const render::Camera& c);
  /// Frames the box from the named view ("default", "front", "side", "top").
  void setView(const std::string& name, const Eigen::AlignedBox3d& box);
  void setTool(ViewportTool* tool) { tool_ = tool; }
  /// Whether the user moved the camera since the last setView or setCamera.
  bool cameraMoved() const { return camera_moved_; }

  render::Ray rayAt(const QPointF& pos) const;
  std::optional<render::Hit> pickAt(const QPointF& pos) const;
  /// Pixel where a world point appears (logical pixels, as mouse positions).
  QPointF project(const Eigen::Vector3d& p) const;

  /// Frames drawn while the view keeps changing (playback, drags) skip multisampling; a 4x
  /// multisampled frame follows once it has been still for a moment. This makes the next frame
  /// multisampled (before grabbing a screenshot).
  void smoothNextFrame() { smooth_next_ = true; }
  FrameStats frameStats() const;
  void resetFrameStats();

 signals:
  void resized();

 protected:
  void initializeGL() override;
  void paintGL() override;
  void resizeGL(int w, int h) override;
  void mousePressEvent(QMouseEvent* e) override;
  void mouseMoveEvent(QMouseEvent* e) override;
  void mouseReleaseEvent(QMouseEvent* e) override;
  void wheelEvent(QWheelEvent* e) override;

 private:
  enum class Drag { kNone, kOrbit, kPan, kTool };
  render::DrawList list_;
  render::Camera camera_;
  std::unique_ptr<render::GlRenderer> renderer_;
  QString gl_error_;
  ViewportTool* tool_ = nullptr;
  Drag drag_ = Drag::kNone;
  QPointF last_pos_;
  bool camera_moved_ = false;
  QElapsedTimer clock_;
  QTimer* still_;  // fires when no frame was asked for a while: time for a smooth one
  bool smooth_next_ = false;
  qint64 last_paint_ns_ = -1;
  std::vector<double> intervals_ms_, paints_ms_;  // ring buffers of the last frames
  size_t next_ = 0;
};

}  // namespace glissade::widgets
