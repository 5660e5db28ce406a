#include "widgets/walk_charts.h"

#include <gtest/gtest.h>

#include <QApplication>
#include <QTemporaryDir>
#include <QtCharts/QLineSeries>
#include <cmath>
#include <fstream>
#include <random>

#include "widgets/walk_plot.h"

namespace glissade::widgets {
namespace {

void ensureApp() {
  static int argc = 1;
  static char name[] = "widgets_tests";
  static char* argv[] = {name, nullptr};
  if (QApplication::instance()) return;
  qputenv("QT_QPA_PLATFORM", "offscreen");
  static QApplication app(argc, argv);
}

// A walk-like series: 140 s, the CoM drifting 2.4 m in x and swaying in y.
WalkSeries sampleSeries() {
  WalkSeries w;
  for (int i = 0; i <= 28000; ++i) {
    const double t = 0.005 * i, x = -1.2 + 2.4 * t / 140, y = 0.05 * std::sin(t);
    w.t.push_back(t);
    for (auto* v : {&w.com_x, &w.ref_x, &w.cart_x, &w.zmp_x, &w.waist_x}) v->push_back(x);
    for (auto* v : {&w.com_y, &w.ref_y, &w.cart_y, &w.zmp_y, &w.waist_y}) v->push_back(y);
  }
  return w;
}

bool isOneTwoFive(double step) {
  const double m = step / std::pow(10.0, std::floor(std::log10(step) + 1e-9));
  return std::abs(m - 1) < 1e-9 || std::abs(m - 2) < 1e-9 || std::abs(m - 5) < 1e-9;
}

TEST(Ticks, AreOneTwoFiveStepsNearTheirTarget) {
  std::mt19937_64 rng(4);
  std::uniform_real_distribution<double> e(-4, 4);
  for (int i = 0; i < 1000; ++i) {
    const double span = std::pow(10.0, e(rng));
    const int target = 3 + i % 8;
    const double step = niceTickStep(span, target);
    EXPECT_TRUE(isOneTwoFive(step)) << span << " " << step;
    const double ticks = span / step + 1;  // within a factor of about 1.6 of the target
    EXPECT_GE(ticks, 1 + (target - 1) / 1.6 - 1e-9) << span << " " << target;
    EXPECT_LE(ticks, 1 + (target - 1) * 1.6 + 1e-9) << span << " " << target;
  }
}

TEST(Ticks, StepAtLeastIsTheSmallestRoundStepNotBelowIt) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> e(-4, 4);
  for (int i = 0; i < 1000; ++i) {
    const double least = std::pow(10.0, e(rng)), step = niceStepAtLeast(least);
    EXPECT_TRUE(isOneTwoFive(step)) << least << " " << step;
    EXPECT_GE(step, least * (1 - 1e-9));
    EXPECT_LE(step, 2.5 * least);  // the next smaller 1-2-5 step is below `least`
  }
}

// At a dock's width the time axis keeps a tick every label's width: a 140 s walk in 180 px.
TEST(Charts, NarrowChartsSpaceTheirTicksForTheirLabels) {
  ensureApp();
  auto chart = comZmpChart(sampleSeries(), 0);
  QGraphicsScene scene;
  scene.addItem(chart.get());
  chart->resize(180, 200);
  fitTicks(*chart);
  auto* ax = qobject_cast<QValueAxis*>(chart->axes(Qt::Horizontal).value(0));
  const double px = chart->plotArea().width() * ax->tickInterval() / (ax->max() - ax->min());
  const QFontMetrics fm(ax->labelsFont());
  EXPECT_GE(px, fm.horizontalAdvance("140") + 12) << ax->tickInterval();
  EXPECT_TRUE(isOneTwoFive(ax->tickInterval()));
  scene.removeItem(chart.get());
}

// The charts' axes label whole multiples of a round step, with as many decimals as it needs.
TEST(Charts, AxesTickAtRoundValues) {
  ensureApp();
  for (int axis : {0, 1}) {
    auto chart = comZmpChart(sampleSeries(), axis);
    for (QAbstractAxis* a : chart->axes()) {
      auto* v = qobject_cast<QValueAxis*>(a);
      ASSERT_NE(v, nullptr);
      EXPECT_EQ(v->tickType(), QValueAxis::TicksDynamic);
      EXPECT_EQ(v->tickAnchor(), 0);
      EXPECT_TRUE(isOneTwoFive(v->tickInterval())) << v->tickInterval();
      const int decimals =
          std::max(0, static_cast<int>(-std::floor(std::log10(v->tickInterval()))));
      EXPECT_EQ(v->labelFormat(), QString("%.%1f").arg(decimals));
      const double ticks = (v->max() - v->min()) / v->tickInterval();
      EXPECT_GE(ticks, 3);
      EXPECT_LE(ticks, 12);
    }
  }
}

// The top view is a map: a metre is as long across as up, in the written image.
TEST(Charts, TopViewHasEqualScales) {
  ensureApp();
  QTemporaryDir dir;
  auto chart = topViewChart(sampleSeries());
  writeChart(*chart, dir.filePath("top.png"), dir.filePath("top.svg"), 1200, 600);
  auto* ax = qobject_cast<QValueAxis*>(chart->axes(Qt::Horizontal).value(0));
  auto* ay = qobject_cast<QValueAxis*>(chart->axes(Qt::Vertical).value(0));
  ASSERT_TRUE(ax && ay);
  const QRectF area = chart->plotArea();
  const double sx = (ax->max() - ax->min()) / area.width();
  const double sy = (ay->max() - ay->min()) / area.height();
  EXPECT_NEAR(sx / sy, 1.0, 0.01);
  EXPECT_LE(ax->min(), -1.2);  // and the data still fits
  EXPECT_GE(ax->max(), 1.2);
  EXPECT_LE(ay->min(), -0.05);
  EXPECT_GE(ay->max(), 0.05);
}

TEST(Legend, FlowsIntoRowsAndNeverCutsANameShort) {
  ensureApp();
  WalkPlot plot(1);
  plot.resize(260, 300);  // a narrow dock
  plot.setSeries(sampleSeries());
  const std::vector<LegendItem> items = plot.legend();
  ASSERT_EQ(items.size(), 4u);
  const QStringList names = {"multibody ZMP", "cart-table ZMP", "ZMP reference", "CoM"};
  int rows = 0;
  for (size_t i = 0; i < items.size(); ++i) {
    EXPECT_EQ(items[i].name, names[static_cast<int>(i)]);
    EXPECT_GE(items[i].rect.left(), 0);
    EXPECT_LE(items[i].rect.right(), 260);
    EXPECT_GE(items[i].rect.width(), plot.fontMetrics().horizontalAdvance(items[i].name));
    for (size_t j = 0; j < i; ++j) EXPECT_FALSE(items[i].rect.intersects(items[j].rect));
    if (i == 0 || items[i].rect.top() != items[i - 1].rect.top()) ++rows;
  }
  EXPECT_GE(rows, 2);
  plot.resize(1200, 300);  // wide: one row
  const std::vector<LegendItem> wide = plot.legend();
  EXPECT_EQ(wide.front().rect.top(), wide.back().rect.top());
}

// A simulation beside the walk puts its measured CoP on the CoM/ZMP figures, in its own series.
TEST(Charts, ShowTheSimulatedCopWhereThereIsOne) {
  ensureApp();
  QTemporaryDir dir;
  const std::string d = dir.path().toStdString();
  {
    std::ofstream walk(d + "/walk.csv");
    walk << "t,com_x,com_y,zmp_ref_x,zmp_ref_y,zmp_cart_x,zmp_cart_y,zmp_x,zmp_y,root_x,root_y\n";
    for (int i = 0; i < 5; ++i) walk << 0.1 * i << ",0,0,0,0,0,0,0,0,0,0\n";
  }
  auto named = [](QChart& c, const QString& name) -> QLineSeries* {
    for (QAbstractSeries* s : c.series())
      if (s->name() == name) return qobject_cast<QLineSeries*>(s);
    return nullptr;
  };
  EXPECT_EQ(named(*comZmpChart(readWalkSeries(d), 1), "measured CoP (simulation)"), nullptr);
  {
    std::ofstream sim(d + "/simulation.csv");
    sim << "t,cop_x,cop_y\n0.1,0.01,0.02\n0.2,0.03,0.04\n0.3,0.05,-0.06\n0.4,0.07,0.08\n";
  }
  const WalkSeries w = readWalkSeries(d);
  auto chart = comZmpChart(w, 1);
  QLineSeries* cop = named(*chart, "measured CoP (simulation)");
  ASSERT_NE(cop, nullptr);
  ASSERT_EQ(cop->count(), 2);  // every other sample, as the other curves
  EXPECT_DOUBLE_EQ(cop->at(1).x(), 0.3);
  EXPECT_DOUBLE_EQ(cop->at(1).y(), -0.06);  // the y chart plots cop_y
}

}  // namespace
}  // namespace glissade::widgets
