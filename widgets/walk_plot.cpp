#include "widgets/walk_plot.h"

#include <QPainter>
#include <QtCharts/QLineSeries>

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

void WalkPlot::paintEvent(QPaintEvent*) {
  const qreal dpr = devicePixelRatioF();
  if (cache_.isNull()) {
    // The chart above, the legend in the rows it needs below.
    const std::vector<LegendItem> items = legend();
    const int legend_h = items.empty() ? 0 : items.back().rect.bottom() + 4;
    const QSize chart_size(width(), std::max(1, height() - legend_h));
    chart_->resize(chart_size);
    if (has_series_) fitTicks(*chart_);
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
  QAbstractSeries* s = chart_->series().front();
  const double x = chart_->mapToPosition(QPointF(cursor_t_, 0), s).x();
  const QRectF area = chart_->plotArea();
  if (x < area.left() || x > area.right()) return;
  p.setPen(QPen(Qt::black, 1.5));
  p.drawLine(QPointF(x, area.top()), QPointF(x, area.bottom()));
}

}  // namespace glissade::widgets
