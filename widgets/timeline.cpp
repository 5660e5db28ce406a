#include "widgets/timeline.h"

#include <QComboBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QMouseEvent>
#include <QSignalBlocker>
#include <QSlider>
#include <QStyle>
#include <QStyleOptionSlider>
#include <QToolButton>
#include <QVBoxLayout>
#include <algorithm>

namespace glissade::widgets {

namespace {
constexpr int kSliderSteps = 10000;

// A click on the track jumps to that time, as a media player's does (QSlider pages toward it).
class JumpSlider : public QSlider {
 public:
  using QSlider::QSlider;

 protected:
  void mousePressEvent(QMouseEvent* e) override {
    if (e->button() == Qt::LeftButton) {
      QStyleOptionSlider o;
      initStyleOption(&o);
      const QRect handle =
          style()->subControlRect(QStyle::CC_Slider, &o, QStyle::SC_SliderHandle, this);
      if (!handle.contains(e->pos())) {
        const int span = width() - handle.width();
        setValue(QStyle::sliderValueFromPosition(minimum(), maximum(),
                                                 e->pos().x() - handle.width() / 2, span));
      }
    }
    QSlider::mousePressEvent(e);
  }
};
}  // namespace

Timeline::Timeline(QWidget* parent) : QWidget(parent) {
  // The slider on a row of its own, as wide as the view: beside the buttons, a narrow window
  // squeezed it to a few pixels.
  auto* column = new QVBoxLayout(this);
  column->setContentsMargins(4, 2, 4, 2);
  column->setSpacing(0);
  auto* row = new QHBoxLayout;
  source_ = new QComboBox;
  source_->setToolTip("What the timeline plays");
  auto button = [&](QStyle::StandardPixmap icon, const QString& tip, auto slot) {
    auto* b = new QToolButton;
    b->setIcon(style()->standardIcon(icon));
    b->setToolTip(tip);
    b->setObjectName(tip);
    connect(b, &QToolButton::clicked, this, slot);
    row->addWidget(b);
    return b;
  };
  row->addWidget(source_);
  button(QStyle::SP_MediaSkipBackward, "To the start (Home)", [this] { setTime(0); });
  button(QStyle::SP_ArrowLeft, "Back one frame (Left)", [this] { stepFrames(-1); });
  play_ = button(QStyle::SP_MediaPlay, "Play / pause (Space)", [this] { togglePlay(); });
  button(QStyle::SP_ArrowRight, "Forward one frame (Right)", [this] { stepFrames(1); });
  button(QStyle::SP_MediaSkipForward, "To the end (End)", [this] { setTime(duration_); });
  slider_ = new JumpSlider(Qt::Horizontal);
  slider_->setRange(0, kSliderSteps);
  slider_->setToolTip("Scrub");
  connect(slider_, &QSlider::valueChanged, this,
          [this](int v) { setTime(duration_ * v / kSliderSteps); });
  column->addWidget(slider_);
  column->addLayout(row);
  label_ = new QLabel;
  row->addWidget(label_);
  row->addStretch(1);
  speed_box_ = new QComboBox;
  for (double s : {0.25, 0.5, 1.0, 2.0, 4.0, 8.0}) speed_box_->addItem(QString("%1x").arg(s), s);
  speed_box_->setCurrentIndex(2);
  speed_box_->setToolTip("Playback speed");
  connect(speed_box_, &QComboBox::currentIndexChanged, this,
          [this](int i) { speed_ = speed_box_->itemData(i).toDouble(); });
  row->addWidget(speed_box_);
  timer_.setInterval(15);
  connect(&timer_, &QTimer::timeout, this, &Timeline::tick);
  refresh();
}

void Timeline::setRange(double duration, double step, const QString& unit) {
  pause();
  duration_ = std::max(0.0, duration);
  step_ = step;
  unit_ = unit;
  time_ = -1;  // so that setTime announces 0
  setTime(0);
}

void Timeline::setTime(double t) {
  t = std::clamp(t, 0.0, duration_);
  if (t == time_) return;
  time_ = t;
  refresh();
  emit timeChanged(time_);
}

void Timeline::play() {
  if (duration_ <= 0) return;
  if (time_ >= duration_) setTime(0);
  clock_.start();
  timer_.start();
  refresh();
}

void Timeline::pause() {
  timer_.stop();
  refresh();
}

void Timeline::togglePlay() {
  playing() ? pause() : play();
}

void Timeline::stepFrames(int frames) {
  pause();
  setTime(time_ + frames * step_);
}

void Timeline::setSpeed(double speed) {
  const int i = speed_box_->findData(speed);
  if (i >= 0) speed_box_->setCurrentIndex(i);
  speed_ = speed;
}

void Timeline::tick() {
  // Real time, not timer ticks: playback keeps its speed when frames take longer.
  const double elapsed = clock_.restart() * 1e-3;
  setTime(time_ + elapsed * speed_);
  if (time_ >= duration_) pause();
}

void Timeline::refresh() {
  play_->setIcon(style()->standardIcon(playing() ? QStyle::SP_MediaPause : QStyle::SP_MediaPlay));
  const QSignalBlocker block(slider_);
  slider_->setValue(duration_ > 0 ? static_cast<int>(std::lround(time_ / duration_ * kSliderSteps))
                                  : 0);
  slider_->setEnabled(duration_ > 0);
  label_->setText(QString("%1 / %2 %3").arg(time_, 0, 'f', 2).arg(duration_, 0, 'f', 2).arg(unit_));
}

}  // namespace glissade::widgets
