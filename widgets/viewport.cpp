#include "widgets/viewport.h"

#include <QMouseEvent>
#include <QOpenGLContext>
#include <QPainter>
#include <QWheelEvent>
#include <algorithm>

#include "render/gl_renderer.h"

namespace glissade::widgets {

namespace {

constexpr size_t kStatsFrames = 120;

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  return v[v.size() / 2];
}

}  // namespace

Viewport::Viewport(QWidget* parent) : QOpenGLWidget(parent) {
  setMouseTracking(false);
  setFocusPolicy(Qt::StrongFocus);
  setMinimumSize(320, 240);
  clock_.start();
  still_ = new QTimer(this);
  still_->setSingleShot(true);
  still_->setInterval(150);
  connect(still_, &QTimer::timeout, this, [this] {
    smooth_next_ = true;
    update();
  });
}

Viewport::~Viewport() {
  // The renderer's GL objects belong to this widget's context.
  makeCurrent();
  renderer_.reset();
  doneCurrent();
}

void Viewport::setDrawList(render::DrawList list) {
  list_ = std::move(list);
  list_.axes_triad = true;
  update();
}

void Viewport::setCamera(const render::Camera& c) {
  camera_ = c;
  camera_moved_ = false;
  update();
}

void Viewport::setView(const std::string& name, const Eigen::AlignedBox3d& box) {
  setCamera(render::namedView(name, box, static_cast<double>(width()) / std::max(1, height())));
}

render::Ray Viewport::rayAt(const QPointF& pos) const {
  return render::rayThrough(camera_, pos.x(), pos.y(), width(), height());
}

std::optional<render::Hit> Viewport::pickAt(const QPointF& pos) const {
  return render::pickMesh(list_, rayAt(pos));
}

QPointF Viewport::project(const Eigen::Vector3d& p) const {
  const Eigen::Vector3d px = camera_.project(p, width(), height());
  return {px.x(), px.y()};
}

FrameStats Viewport::frameStats() const {
  return {static_cast<int>(intervals_ms_.size()), median(intervals_ms_), median(paints_ms_),
          renderer_ ? renderer_->stats() : render::RenderStats{}};
}

void Viewport::resetFrameStats() {
  intervals_ms_.clear();
  paints_ms_.clear();
  next_ = 0;
  last_paint_ns_ = -1;
}

void Viewport::initializeGL() {
  try {
    QOpenGLContext* ctx = context();
    renderer_ = std::make_unique<render::GlRenderer>(
        [ctx](const char* name) { return reinterpret_cast<void*>(ctx->getProcAddress(name)); });
    // Interactive frames: far objects simplified (headless renders keep full detail).
    renderer_->setLevelOfDetail(render::kInteractiveLevelOfDetail);
  } catch (const std::exception& e) {
    gl_error_ = QString::fromStdString(e.what());
  }
}

void Viewport::resizeGL(int, int) {
  emit resized();
}

void Viewport::paintGL() {
  const qint64 start = clock_.nsecsElapsed();
  if (!renderer_) {
    QPainter p(this);
    p.fillRect(rect(), Qt::white);
    p.drawText(rect(), Qt::AlignCenter, "OpenGL 3.3 is not available: " + gl_error_);
    return;
  }
  const qreal dpr = devicePixelRatioF();
  const int w = static_cast<int>(width() * dpr), h = static_cast<int>(height() * dpr);
  // llvmpipe takes twice as long for a multisampled frame: only still views get one.
  if (smooth_next_) {
    smooth_next_ = false;
    renderer_->drawMultisampled(list_, camera_, w, h, 4);
    last_paint_ns_ = -1;
    return;  // not a frame of a motion: kept out of the frame times
  }
  renderer_->draw(list_, camera_, w, h);
  still_->start();
  const qint64 end = clock_.nsecsElapsed();
  const double paint = (end - start) * 1e-6;
  if (last_paint_ns_ >= 0) {
    const double interval = (start - last_paint_ns_) * 1e-6;
    if (intervals_ms_.size() < kStatsFrames) {
      intervals_ms_.push_back(interval);
      paints_ms_.push_back(paint);
    } else {
      intervals_ms_[next_] = interval;
      paints_ms_[next_] = paint;
      next_ = (next_ + 1) % kStatsFrames;
    }
  }
  last_paint_ns_ = start;
}

void Viewport::mousePressEvent(QMouseEvent* e) {
  last_pos_ = e->position();
  const bool pan = e->button() == Qt::RightButton || e->button() == Qt::MiddleButton ||
                   (e->button() == Qt::LeftButton && (e->modifiers() & Qt::ShiftModifier));
  if (pan) {
    drag_ = Drag::kPan;
  } else if (e->button() == Qt::LeftButton) {
    drag_ = tool_ && tool_->press(e->position(), e->modifiers()) ? Drag::kTool : Drag::kOrbit;
  }
}

void Viewport::mouseMoveEvent(QMouseEvent* e) {
  const QPointF d = e->position() - last_pos_;
  last_pos_ = e->position();
  switch (drag_) {
    case Drag::kOrbit:
      render::orbit(camera_, -0.01 * d.x(), 0.01 * d.y());
      camera_moved_ = true;
      update();
      break;
    case Drag::kPan:
      render::pan(camera_, d.x(), d.y(), height());
      camera_moved_ = true;
      update();
      break;
    case Drag::kTool:
      tool_->drag(e->position());
      break;
    case Drag::kNone:
      break;
  }
}

void Viewport::mouseReleaseEvent(QMouseEvent* e) {
  const Drag was = drag_;
  drag_ = Drag::kNone;
  if (was == Drag::kTool) tool_->release(e->position());
}

void Viewport::wheelEvent(QWheelEvent* e) {
  // Toward what is under the cursor: the nearest surface, else the floor, else the target.
  Eigen::Vector3d at = camera_.target;
  if (const auto hit = pickAt(e->position()))
    at = hit->point;
  else if (!render::hitPlane(rayAt(e->position()), 0, at) ||
           (at - camera_.eye).norm() > 10 * (camera_.target - camera_.eye).norm())
    at = camera_.target;  // the floor near the horizon is too far to zoom toward
  render::zoomToward(camera_, std::pow(0.9, e->angleDelta().y() / 120.0), at);
  camera_moved_ = true;
  update();
}

}  // namespace glissade::widgets
