#pragma once
#include <QtCharts/QChartView>

#include "widgets/walk_charts.h"

class QLineSeries;

namespace glissade::widgets {

/// CoM and ZMP against time for one axis (comZmpChart) with a vertical cursor at the current
/// time.
class WalkPlot : public QChartView {
  Q_OBJECT
 public:
  explicit WalkPlot(int axis, QWidget* parent = nullptr);
  void setSeries(const WalkSeries& w);
  void clear();
  void setCursor(double t);
  double cursorTime() const { return cursor_t_; }

 private:
  int axis_;
  QLineSeries* cursor_ = nullptr;
  double y0_ = 0, y1_ = 0, cursor_t_ = 0;
};

}  // namespace glissade::widgets
