#include "widgets/walk_charts.h"

#include <QFile>
#include <QGraphicsLayout>
#include <QGraphicsScene>
#include <QImage>
#include <QPainter>
#include <QSvgGenerator>
#include <QtCharts/QLegendMarker>
#include <QtCharts/QLineSeries>
#include <QtCharts/QValueAxis>
#include <algorithm>
#include <cmath>

#include "core/io/csv.h"
#include "core/model/errors.h"

namespace glissade::widgets {

namespace {

std::vector<double> column(const io::CsvTable& t, const std::string& name) {
  const int c = t.column(name);
  if (c < 0) throw LoadError(t.path() + ": header: missing column '" + name + "'");
  std::vector<double> v(t.rows());
  for (size_t r = 0; r < t.rows(); ++r) v[r] = t.number(r, c);
  return v;
}

QLineSeries* series(const QString& name, const std::vector<double>& x, const std::vector<double>& y,
                    const QColor& color, size_t every = 2) {
  auto* s = new QLineSeries;
  s->setName(name);
  s->setColor(color);
  QList<QPointF> pts;
  for (size_t i = 0; i < x.size(); i += every) pts.append(QPointF(x[i], y[i]));
  s->replace(pts);
  return s;
}

}  // namespace

double niceTickStep(double span, int target) {
  if (!(span > 0) || target < 2) return 1;
  const double raw = span / (target - 1);
  const double p = std::pow(10.0, std::floor(std::log10(raw)));
  double best = p;  // the 1-2-5 step nearest the raw one, on a log scale
  for (double m : {2.0, 5.0, 10.0})
    if (std::abs(std::log(m * p / raw)) < std::abs(std::log(best / raw))) best = m * p;
  return best;
}

void setNiceRange(QValueAxis& axis, double lo, double hi, int target_ticks) {
  axis.setRange(lo, hi);
  setTickStep(axis, niceTickStep(hi - lo, target_ticks));
}

void setTickStep(QValueAxis& axis, double step) {
  // Ticks at whole multiples of the step, whatever the ends of the range.
  axis.setTickType(QValueAxis::TicksDynamic);
  axis.setTickAnchor(0);
  axis.setTickInterval(step);
  const int decimals = std::max(0, static_cast<int>(-std::floor(std::log10(step) + 1e-9)));
  axis.setLabelFormat(QString("%.%1f").arg(decimals));
}

double niceStepAtLeast(double least) {
  if (!(least > 0)) return 1;
  const double p = std::pow(10.0, std::floor(std::log10(least)));
  for (double m : {1.0, 2.0, 5.0})
    if (m * p >= least * (1 - 1e-9)) return m * p;
  return 10 * p;
}

void fitTicks(QChart& chart) {
  // Twice: the labels' widths move the plot area's edges.
  for (int pass = 0; pass < 2; ++pass) {
    if (chart.layout()) chart.layout()->activate();
    const QRectF area = chart.plotArea();
    for (QAbstractAxis* a : chart.axes()) {
      auto* v = qobject_cast<QValueAxis*>(a);
      if (!v || !(v->max() > v->min())) continue;
      const bool horizontal = v->orientation() == Qt::Horizontal;
      const double span = horizontal ? area.width() : area.height();
      if (span <= 0) continue;
      const QFontMetrics fm(v->labelsFont());
      int label = std::max(36, fm.height() + 8);  // a row of text and a gap
      if (horizontal)
        for (double end : {v->min(), v->max()})
          label = std::max(label, fm.horizontalAdvance(QString::asprintf(
                                      v->labelFormat().toLatin1().constData(), end)) +
                                      12);
      setTickStep(*v, niceStepAtLeast((v->max() - v->min()) * label / span));
    }
  }
}

void equalizeScales(QChart& chart) {
  auto* ax = qobject_cast<QValueAxis*>(chart.axes(Qt::Horizontal).value(0));
  auto* ay = qobject_cast<QValueAxis*>(chart.axes(Qt::Vertical).value(0));
  if (!ax || !ay) return;
  // Ranges grow (about their centres) until a metre is as long on both axes; the labels'
  // widths move the plot area a little, so twice.
  const QRectF data(QPointF(ax->min(), ay->min()), QPointF(ax->max(), ay->max()));
  for (int pass = 0; pass < 2; ++pass) {
    if (chart.layout()) chart.layout()->activate();
    const QRectF area = chart.plotArea();
    if (area.width() <= 0 || area.height() <= 0) return;
    const double scale = std::max(data.width() / area.width(), data.height() / area.height());
    const QPointF c = data.center();
    setNiceRange(*ax, c.x() - 0.5 * scale * area.width(), c.x() + 0.5 * scale * area.width(),
                 std::max(3, static_cast<int>(area.width() / 90)));
    setNiceRange(*ay, c.y() - 0.5 * scale * area.height(), c.y() + 0.5 * scale * area.height(),
                 std::max(3, static_cast<int>(area.height() / 60)));
  }
}

namespace {

void addAxes(QChart& chart, const QString& x, const QString& y) {
  auto* ax = new QValueAxis;
  auto* ay = new QValueAxis;
  ax->setTitleText(x);
  ay->setTitleText(y);
  chart.addAxis(ax, Qt::AlignBottom);
  chart.addAxis(ay, Qt::AlignLeft);
  // Every series fits: the axes do not fit them on their own.
  double x0 = INFINITY, x1 = -INFINITY, y0 = INFINITY, y1 = -INFINITY;
  for (auto* s : chart.series()) {
    s->attachAxis(ax);
    s->attachAxis(ay);
    for (const QPointF& p : static_cast<QLineSeries*>(s)->points()) {
      x0 = std::min(x0, p.x());
      x1 = std::max(x1, p.x());
      y0 = std::min(y0, p.y());
      y1 = std::max(y1, p.y());
    }
  }
  if (!(x1 >= x0 && y1 >= y0)) return;
  const double px = 0.03 * (x1 - x0) + 1e-6, py = 0.05 * (y1 - y0) + 1e-6;
  setNiceRange(*ax, x0 - px, x1 + px, 8);
  setNiceRange(*ay, y0 - py, y1 + py, 6);
}

// Colours of render/'s overlays, so figures and 3D views agree.
const QColor kCom(217, 26, 26), kRef(26, 89, 230), kCart(26, 179, 230), kZmp(242, 153, 13);
const QColor kCop(204, 13, 115);      // as the 3D view draws it
const QColor kEpsilon(120, 60, 200);  // the walk-in-place band: a colour no curve has

}  // namespace

WalkSeries walkSeries(const walk::WalkTrajectory& walk, const model::RobotModel& robot) {
  WalkSeries w;
  for (const walk::WalkSample& s : walk.samples) {
    w.t.push_back(s.t);
    w.com_x.push_back(s.com.x());
    w.com_y.push_back(s.com.y());
    w.ref_x.push_back(s.zmp_ref.x());
    w.ref_y.push_back(s.zmp_ref.y());
    w.cart_x.push_back(s.zmp_cart.x());
    w.cart_y.push_back(s.zmp_cart.y());
    w.zmp_x.push_back(s.zmp.x());
    w.zmp_y.push_back(s.zmp.y());
    w.waist_x.push_back(s.q[0]);
    w.waist_y.push_back(s.q[1]);
  }
  if (!walk.samples.empty())
    for (const walk::Footprint& f : walk.samples.front().feet) w.footprints.push_back(f);
  for (const walk::Step& st : walk.steps) w.footprints.push_back(st.to);
  w.sole = robot.feet[0].sole_size;
  return w;
}

WalkSeries readWalkSeries(const std::string& dir) {
  const io::CsvTable t = io::CsvTable::read(dir + "/walk.csv");
  WalkSeries w;
  w.t = column(t, "t");
  w.com_x = column(t, "com_x");
  w.com_y = column(t, "com_y");
  w.ref_x = column(t, "zmp_ref_x");
  w.ref_y = column(t, "zmp_ref_y");
  w.cart_x = column(t, "zmp_cart_x");
  w.cart_y = column(t, "zmp_cart_y");
  w.zmp_x = column(t, "zmp_x");
  w.zmp_y = column(t, "zmp_y");
  w.waist_x = column(t, "root_x");
  w.waist_y = column(t, "root_y");
  if (QFile::exists(QString::fromStdString(dir + "/footsteps.csv"))) {
    const io::CsvTable f = io::CsvTable::read(dir + "/footsteps.csv");
    const std::vector<double> x = column(f, "x"), y = column(f, "y"), yaw = column(f, "yaw");
    const int foot = f.column("foot");
    for (size_t r = 0; r < f.rows(); ++r) {
      walk::Footprint p;
      p.side = foot >= 0 && f.text(r, foot) == "left" ? model::kLeft : model::kRight;
      p.x = x[r];
      p.y = y[r];
      p.yaw = yaw[r];
      w.footprints.push_back(p);
    }
  }
  if (QFile::exists(QString::fromStdString(dir + "/simulation.csv"))) {
    const io::CsvTable c = io::CsvTable::read(dir + "/simulation.csv");
    w.cop_t = column(c, "t");
    w.cop_x = column(c, "cop_x");
    w.cop_y = column(c, "cop_y");
  }
  return w;
}

std::unique_ptr<QChart> comZmpChart(const WalkSeries& w, int axis) {
  auto chart = std::make_unique<QChart>();
  const bool x = axis == 0;
  chart->setTitle(x ? "CoM and ZMP, x" : "CoM and ZMP, y");
  // The noisiest curve underneath, the CoM on top.
  if (!w.cop_t.empty())
    chart->addSeries(series("measured CoP (simulation)", w.cop_t, x ? w.cop_x : w.cop_y, kCop));
  chart->addSeries(series("multibody ZMP", w.t, x ? w.zmp_x : w.zmp_y, kZmp));
  chart->addSeries(series("cart-table ZMP", w.t, x ? w.cart_x : w.cart_y, kCart));
  chart->addSeries(series("ZMP reference", w.t, x ? w.ref_x : w.ref_y, kRef));
  chart->addSeries(series("CoM", w.t, x ? w.com_x : w.com_y, kCom));
  addAxes(*chart, "time (s)", x ? "x (m)" : "y (m)");
  return chart;
}

std::unique_ptr<QChart> topViewChart(const WalkSeries& w) {
  auto chart = std::make_unique<QChart>();
  chart->setTitle("Top view: CoM and waist over the footprints");
  for (const auto& f : w.footprints) {
    auto* s = new QLineSeries;
    s->setColor(f.side == model::kLeft ? QColor(38, 166, 51) : QColor(179, 51, 179));
    const auto corners = f.corners(w.sole);
    for (int k = 0; k <= 4; ++k) s->append(corners[k % 4].x(), corners[k % 4].y());
    chart->addSeries(s);
  }
  for (auto* m : chart->legend()->markers()) m->setVisible(false);  // footprints: no legend
  chart->addSeries(series("CoM", w.com_x, w.com_y, kCom));
  chart->addSeries(series("waist", w.waist_x, w.waist_y, QColor(60, 60, 60)));
  addAxes(*chart, "x (m)", "y (m)");
  chart->setProperty(kEqualScales, true);
  return chart;
}

std::unique_ptr<QChart> walkInPlaceChart(const std::vector<double>& t,
                                         const std::vector<double>& com_y,
                                         const std::vector<double>& zmp_y, double epsilon,
                                         double half_width) {
  auto chart = std::make_unique<QChart>();
  chart->setTitle("Walking in place (section IV): CoM within epsilon");
  auto level = [&](const QString& name, double y, const QColor& color) {
    const std::vector<double> ends = {t.front(), t.back()}, ys = {y, y};
    QLineSeries* s = series(name, ends, ys, color, 1);
    s->setPen(QPen(color, 1, Qt::DashLine));
    return s;
  };
  chart->addSeries(series("CoM y", t, com_y, kCom, 1));
  chart->addSeries(series("ZMP y", t, zmp_y, kZmp, 1));
  chart->addSeries(level("+epsilon", epsilon, kEpsilon));
  chart->addSeries(level("-epsilon", -epsilon, kEpsilon));
  chart->addSeries(level("feet centres", half_width, QColor(90, 90, 90)));
  chart->addSeries(level("", -half_width, QColor(90, 90, 90)));
  for (auto* m : chart->legend()->markers())
    if (m->label().isEmpty()) m->setVisible(false);
  addAxes(*chart, "time (s)", "y (m)");
  return chart;
}

void writeChart(QChart& chart, const QString& png, const QString& svg, int width, int height) {
  QGraphicsScene scene;
  scene.addItem(&chart);
  chart.resize(width, height);
  scene.setSceneRect(0, 0, width, height);
  if (chart.property(kEqualScales).toBool()) equalizeScales(chart);
  auto commit = [](const QString& tmp, const QString& file) {
    QFile::remove(file);
    if (!QFile::rename(tmp, file)) throw std::runtime_error(file.toStdString() + ": cannot write");
  };
  QImage image(width, height, QImage::Format_ARGB32);
  image.fill(Qt::white);
  {
    QPainter p(&image);
    p.setRenderHint(QPainter::Antialiasing);
    scene.render(&p);
  }
  if (!image.save(png + ".tmp", "PNG"))
    throw std::runtime_error(png.toStdString() + ": cannot write");
  commit(png + ".tmp", png);
  {
    QSvgGenerator gen;
    gen.setFileName(svg + ".tmp");
    gen.setSize(QSize(width, height));
    gen.setViewBox(QRect(0, 0, width, height));
    gen.setTitle(chart.title());
    QPainter p(&gen);
    scene.render(&p);
  }
  commit(svg + ".tmp", svg);
  scene.removeItem(&chart);
}

}  // namespace glissade::widgets
