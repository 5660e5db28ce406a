#pragma once
#include <QGraphicsScene>
#include <QPixmap>
#include <QWidget>
#include <memory>
#include <vector>

#include "widgets/walk_charts.h"

namespace glissade::widgets {

/// A legend entry: the curve's colour and its whole name, where the plot draws them.
struct LegendItem {
  QString name;
  QColor color;
  QRect rect;  ///< swatch and name
};

/// Entries flowed left to right in rows `width` wide, never elided (Qt's own legend elides
/// names to "multibo..." in a narrow dock).
std::vector<LegendItem> layoutLegend(std::vector<LegendItem> items, const QFontMetrics& fm,
                                     int width);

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
  const QChart* chart() const { return chart_; }
  /// The legend as drawn at the widget's current width.
  std::vector<LegendItem> legend() const;
  /// The time shown at the left and right ends of the plot area (the wheel zooms it).
  std::pair<double, double> timeRange() const;
  /// The time at a point of the widget (x only), and where a time is drawn.
  double timeAt(const QPointF& pos) const;
  double xOf(double t) const;

 signals:
  /// A click on the plot: go to this time.
  void seekRequested(double t);

 protected:
  void paintEvent(QPaintEvent* e) override;
  void resizeEvent(QResizeEvent* e) override;
  void mousePressEvent(QMouseEvent* e) override;
  void mouseMoveEvent(QMouseEvent* e) override;
  void mouseDoubleClickEvent(QMouseEvent* e) override;
  void wheelEvent(QWheelEvent* e) override;

 private:
  void setChart(std::unique_ptr<QChart> chart);
  QValueAxis* timeAxis() const;
  /// Sizes the chart to the widget, less the legend's rows, and fits its ticks; returns the
  /// chart's size.
  QSize layOut() const;
  void setTimeRange(double lo, double hi);
  std::pair<double, double> full_ = {0, 0};  // the whole walk's time axis
  int axis_;
  QGraphicsScene scene_;  // owns the chart
  QChart* chart_ = nullptr;
  std::vector<LegendItem> entries_;
  QPixmap cache_;
  bool has_series_ = false;
  double cursor_t_ = 0;
};

}  // namespace glissade::widgets
