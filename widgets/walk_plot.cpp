#include "widgets/walk_plot.h"

#include <QtCharts/QLegendMarker>
#include <QtCharts/QLineSeries>
#include <QtCharts/QValueAxis>

namespace glissade::widgets {

WalkPlot::WalkPlot(int axis, QWidget* parent) : QChartView(parent), axis_(axis) {
  setRenderHint(QPainter::Antialiasing);
  setMinimumHeight(160);
  clear();
}

void WalkPlot::clear() {
  auto* chart = new QChart;
  chart->setTitle(axis_ == 0 ? "CoM and ZMP, x (plan a walk)" : "CoM and ZMP, y (plan a walk)");
  setChart(chart);  // the view owns and deletes the previous chart
  cursor_ = nullptr;
}

void WalkPlot::setSeries(const WalkSeries& w) {
  QChart* chart = comZmpChart(w, axis_).release();
  chart->legend()->setAlignment(Qt::AlignBottom);
  chart->setMargins(QMargins(2, 2, 2, 2));
  auto* ay = qobject_cast<QValueAxis*>(chart->axes(Qt::Vertical).value(0));
  auto* ax = qobject_cast<QValueAxis*>(chart->axes(Qt::Horizontal).value(0));
  y0_ = ay ? ay->min() : 0;
  y1_ = ay ? ay->max() : 1;
  cursor_ = new QLineSeries;
  cursor_->setName("now");
  cursor_->setColor(Qt::black);
  chart->addSeries(cursor_);
  if (ax) cursor_->attachAxis(ax);
  if (ay) cursor_->attachAxis(ay);
  if (ax) ax->setTickCount(5);
  for (QLegendMarker* m : chart->legend()->markers(cursor_)) m->setVisible(false);
  setChart(chart);
  setCursor(cursor_t_);
}

void WalkPlot::setCursor(double t) {
  cursor_t_ = t;
  if (cursor_) cursor_->replace(QList<QPointF>{{t, y0_}, {t, y1_}});
}

}  // namespace glissade::widgets
