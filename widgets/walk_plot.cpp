#include "widgets/walk_plot.h"

#include <QMouseEvent>
#include <QPainter>
#include <QWheelEvent>
#include <QtCharts/QLineSeries>
#include <algorithm>
#include <cmath>

namespace glissade::widgets {

namespace {
constexpr int kSwatch = 18, kGap = 6, kSpacing = 14;  // legend geometry (px)
}

std::vector<LegendItem> layoutLegend(std::vector<LegendItem> items, const QFontMetrics& fm,
                                     int width) {
  const int h = fm.height() + 4;
  int x = kGap, y = 0;
  for (LegendItem& it : items) {
    const int w = kSwatch + kGap + fm.horizontalAdvance(it.name);
    if (x > kGap && x + w > width - kGap) {  // next row
      x = kGap;
      y += h;
    }
    it.rect = QRect(x, y, w, h);
    x += w + kSpacing;
  }
  return items;
}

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
  entries_.clear();
  auto chart = std::make_unique<QChart>();
  chart->setTitle(axis_ == 0 ? "CoM and ZMP, x (plan a walk)" : "CoM and ZMP, y (plan a walk)");
  has_series_ = false;
  setChart(std::move(chart));
}

void WalkPlot::setSeries(const WalkSeries& w) {
  auto chart = comZmpChart(w, axis_);
  chart->legend()->hide();
  entries_.clear();
  for (QAbstractSeries* s : chart->series())
    if (auto* line = qobject_cast<QLineSeries*>(s); line && !line->name().isEmpty())
      entries_.push_back({line->name(), line->color(), {}});
  has_series_ = true;
  setChart(std::move(chart));
  full_ = timeRange();
}

QValueAxis* WalkPlot::timeAxis() const {
  return has_series_ ? qobject_cast<QValueAxis*>(chart_->axes(Qt::Horizontal).value(0)) : nullptr;
}

std::pair<double, double> WalkPlot::timeRange() const {
  const QValueAxis* a = timeAxis();
  return a ? std::pair(a->min(), a->max()) : std::pair(0.0, 0.0);
}

double WalkPlot::timeAt(const QPointF& pos) const {
  layOut();  // the plot area where it will be drawn, even before the first paint
  const auto [lo, hi] = timeRange();
  const QRectF area = chart_->plotArea();
  return area.width() > 0 ? lo + (pos.x() - area.left()) / area.width() * (hi - lo) : lo;
}

double WalkPlot::xOf(double t) const {
  layOut();
  const auto [lo, hi] = timeRange();
  const QRectF area = chart_->plotArea();
  return hi > lo ? area.left() + (t - lo) / (hi - lo) * area.width() : area.left();
}

void WalkPlot::setTimeRange(double lo, double hi) {
  QValueAxis* a = timeAxis();
  if (!a) return;
  a->setRange(std::max(lo, full_.first), std::min(hi, full_.second));
  cache_ = QPixmap();  // ticks refit as it is drawn again
  update();
}

void WalkPlot::mousePressEvent(QMouseEvent* e) {
  if (has_series_ && e->button() == Qt::LeftButton) emit seekRequested(timeAt(e->position()));
}

void WalkPlot::mouseMoveEvent(QMouseEvent* e) {
  if (has_series_ && (e->buttons() & Qt::LeftButton)) emit seekRequested(timeAt(e->position()));
}

void WalkPlot::mouseDoubleClickEvent(QMouseEvent*) {
  setTimeRange(full_.first, full_.second);
}

void WalkPlot::wheelEvent(QWheelEvent* e) {
  if (!has_series_) return;
  // About the time under the cursor, which stays there; out no farther than the whole walk.
  const double t = timeAt(e->position()), f = std::pow(0.8, e->angleDelta().y() / 120.0);
  const auto [lo, hi] = timeRange();
  const double span = std::min(std::max((hi - lo) * f, 0.2), full_.second - full_.first);
  const double left = t - (t - lo) / (hi - lo) * span;
  const double from = std::clamp(left, full_.first, full_.second - span);
  setTimeRange(from, from + span);
}

std::vector<LegendItem> WalkPlot::legend() const {
  return layoutLegend(entries_, fontMetrics(), width());
}

void WalkPlot::setCursor(double t) {
  cursor_t_ = t;
  update();
}

void WalkPlot::resizeEvent(QResizeEvent*) {
  cache_ = QPixmap();
}

QSize WalkPlot::layOut() const {
  // The chart above, the legend in the rows it needs below.
  const std::vector<LegendItem> items = legend();
  const int legend_h = items.empty() ? 0 : items.back().rect.bottom() + 4;
  const QSize chart_size(width(), std::max(1, height() - legend_h));
  if (chart_->size().toSize() != chart_size || cache_.isNull()) {
    chart_->resize(chart_size);
    if (has_series_) fitTicks(*chart_);
  }
  return chart_size;
}

void WalkPlot::paintEvent(QPaintEvent*) {
  const qreal dpr = devicePixelRatioF();
  if (cache_.isNull()) {
    const QSize chart_size = layOut();
    const std::vector<LegendItem> items = legend();
    cache_ = QPixmap(size() * dpr);
    cache_.setDevicePixelRatio(dpr);
    cache_.fill(Qt::white);
    QPainter p(&cache_);
    p.setRenderHint(QPainter::Antialiasing);
    scene_.render(&p, QRect(QPoint(0, 0), chart_size), chart_->geometry());
    for (const LegendItem& it : items) {
      const QRect r = it.rect.translated(0, chart_size.height());
      p.setPen(QPen(it.color, 3));
      p.drawLine(r.left(), r.center().y(), r.left() + kSwatch, r.center().y());
      p.setPen(Qt::black);  // on the white pixmap, whatever the theme
      p.drawText(r.adjusted(kSwatch + kGap, 0, 0, 0), Qt::AlignVCenter | Qt::AlignLeft, it.name);
    }
  }
  QPainter p(this);
  p.drawPixmap(0, 0, cache_);
  if (!has_series_ || chart_->series().isEmpty()) return;
  const double x = xOf(cursor_t_);
  const QRectF area = chart_->plotArea();
  if (x < area.left() || x > area.right()) return;
  p.setPen(QPen(Qt::black, 1.5));
  p.drawLine(QPointF(x, area.top()), QPointF(x, area.bottom()));
}

}  // namespace glissade::widgets
