#include "widgets/walk_plot.h"

#include <QPainter>
#include <QtCharts/QLineSeries>

namespace glissade::widgets {

WalkPlot::WalkPlot(int axis, QWidget* parent) : QWidget(parent), axis_(axis) {
  setMinimumHeight(160);
  clear();
}

void WalkPlot::setChart(std::unique_ptr<QChart> chart) {
  scene_.clear();  // deletes the previous chart
  chart_ = chart.release();
  chart_->setMargins(QMargins(2, 2, 2, 2));
  scene_.addItem(chart_);
  cache_ = QPixmap();
  update();
}

void WalkPlot::clear() {
  auto chart = std::make_unique<QChart>();
  chart->setTitle(axis_ == 0 ? "CoM and ZMP, x (plan a walk)" : "CoM and ZMP, y (plan a walk)");
  has_series_ = false;
  setChart(std::move(chart));
}

void WalkPlot::setSeries(const WalkSeries& w) {
  auto chart = comZmpChart(w, axis_);
  chart->legend()->setAlignment(Qt::AlignBottom);
  has_series_ = true;
  setChart(std::move(chart));
}

void WalkPlot::setCursor(double t) {
  cursor_t_ = t;
  update();
}

void WalkPlot::resizeEvent(QResizeEvent*) {
  cache_ = QPixmap();
}

void WalkPlot::paintEvent(QPaintEvent*) {
  const qreal dpr = devicePixelRatioF();
  if (cache_.isNull()) {
    chart_->resize(size());
    cache_ = QPixmap(size() * dpr);
    cache_.setDevicePixelRatio(dpr);
    cache_.fill(Qt::white);
    QPainter p(&cache_);
    p.setRenderHint(QPainter::Antialiasing);
    scene_.render(&p, rect(), chart_->geometry());
  }
  QPainter p(this);
  p.drawPixmap(0, 0, cache_);
  if (!has_series_ || chart_->series().isEmpty()) return;
  QAbstractSeries* s = chart_->series().front();
  const double x = chart_->mapToPosition(QPointF(cursor_t_, 0), s).x();
  const QRectF area = chart_->plotArea();
  if (x < area.left() || x > area.right()) return;
  p.setPen(QPen(Qt::black, 1.5));
  p.drawLine(QPointF(x, area.top()), QPointF(x, area.bottom()));
}

}  // namespace glissade::widgets
