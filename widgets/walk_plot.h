#pragma once
#include <QGraphicsScene>
#include <QPixmap>
#include <QWidget>
#include <memory>

#include "widgets/walk_charts.h"

namespace glissade::widgets {

/// CoM and ZMP against time for one axis (comZmpChart) with a vertical cursor at the current
/// time. The chart is drawn once into a pixmap; moving the cursor only draws a line over it
/// (a chart repaint of 4 x 7000 points takes longer than a viewport frame).
class WalkPlot : public QWidget {
  Q_OBJECT
 public:
  explicit WalkPlot(int axis, QWidget* parent = nullptr);
  void setSeries(const WalkSeries& w);
  void clear();
  void setCursor(double t);
  double cursorTime() const { return cursor_t_; }
  bool hasSeries() const { return has_series_; }

 protected:
  void paintEvent(QPaintEvent* e) override;
  void resizeEvent(QResizeEvent* e) override;

 private:
  void setChart(std::unique_ptr<QChart> chart);
  int axis_;
  QGraphicsScene scene_;  // owns the chart
  QChart* chart_ = nullptr;
  QPixmap cache_;
  bool has_series_ = false;
  double cursor_t_ = 0;
};

}  // namespace glissade::widgets
