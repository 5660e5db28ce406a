#pragma once
#include <QElapsedTimer>
#include <QTimer>
#include <QWidget>

class QComboBox;
class QLabel;
class QSlider;
class QToolButton;

namespace glissade::widgets {

/// Playback of a motion over [0, duration]: play/pause, speed, a scrub slider and frame steps.
/// The time is a walk's seconds or, for a sliding path, its parameter (played at one unit a
/// second).
class Timeline : public QWidget {
  Q_OBJECT
 public:
  explicit Timeline(QWidget* parent = nullptr);

  /// A new motion: time back to 0, playback stopped. step: one frame step.
  void setRange(double duration, double step, const QString& unit);
  double time() const { return time_; }
  double duration() const { return duration_; }
  bool playing() const { return timer_.isActive(); }
  QComboBox* sourceBox() const { return source_; }

 public slots:
  void setTime(double t);
  void play();
  void pause();
  void togglePlay();
  void stepFrames(int frames);
  void setSpeed(double speed);

 signals:
  void timeChanged(double t);

 private:
  void tick();
  void refresh();

  double duration_ = 0, step_ = 0.04, time_ = 0, speed_ = 1;
  QString unit_ = "s";
  QTimer timer_;
  QElapsedTimer clock_;
  QToolButton* play_;
  QSlider* slider_;
  QLabel* label_;
  QComboBox* speed_box_;
  QComboBox* source_;
};

}  // namespace glissade::widgets
