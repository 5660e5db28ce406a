// The window at the sizes people use (issue 40, items 2 and 10), driven under a real X server:
// the timeline's slider, the scene panel's names and the plots' axes stay usable from 800 x 600
// to 1920 x 1080, docks come back as wide as they were left, and the log keeps one line a
// message. Each size's screenshot is written to GLISSADE_SCREENSHOT_DIR (or the temp folder).
#include <QDockWidget>
#include <QHeaderView>
#include <QPlainTextEdit>
#include <QSlider>
#include <QStandardPaths>
#include <QTextBlock>
#include <QTreeWidget>
#include <QtCharts/QValueAxis>
#include <QtTest/QtTest>
#include <cmath>

#include "app/gui/main_window.h"
#include "gui_helpers.h"
#include "widgets/timeline.h"
#include "widgets/walk_plot.h"

using glissade::gui::MainWindow;

namespace {

QString screenshotDir() {
  const QString d = qEnvironmentVariable("GLISSADE_SCREENSHOT_DIR");
  return d.isEmpty() ? QDir::tempPath() : d;
}

// Every name in the tree is drawn whole in its column, and the columns fit the panel.
QString cutNames(const QTreeWidget& tree) {
  const QFontMetrics fm(tree.font());
  QString cut;
  std::function<void(const QTreeWidgetItem*, int)> walk = [&](const QTreeWidgetItem* it,
                                                              int depth) {
    for (int c = 0; c < 2; ++c) {
      const int room = tree.header()->sectionSize(c) - (c == 0 ? tree.indentation() * depth : 0);
      // The style keeps 3 px each side of a cell's text.
      if (fm.horizontalAdvance(it->text(c)) + 6 > room) cut += " '" + it->text(c) + "'";
    }
    for (int k = 0; k < it->childCount(); ++k) walk(it->child(k), depth + 1);
  };
  for (int k = 0; k < tree.topLevelItemCount(); ++k) walk(tree.topLevelItem(k), 1);
  if (tree.header()->length() > tree.viewport()->width()) cut += " (columns wider than the panel)";
  return cut;
}

// The widest tick label of a value axis fits between two ticks of the plot area.
QString crowdedAxes(const glissade::widgets::WalkPlot& plot) {
  const QChart* chart = plot.chart();
  QString out;
  for (QAbstractAxis* a : chart->axes()) {
    auto* v = qobject_cast<QValueAxis*>(a);
    if (!v || v->tickInterval() <= 0) continue;
    const bool horizontal = v->orientation() == Qt::Horizontal;
    const double px = (horizontal ? chart->plotArea().width() : chart->plotArea().height()) *
                      v->tickInterval() / (v->max() - v->min());
    const QFontMetrics fm(v->labelsFont());
    int widest = 0;
    for (double t = std::ceil(v->min() / v->tickInterval()) * v->tickInterval(); t <= v->max();
         t += v->tickInterval())
      widest = std::max(widest, horizontal ? fm.horizontalAdvance(QString::asprintf(
                                                 v->labelFormat().toLatin1().data(), t))
                                           : fm.height());
    if (px < widest)
      out += QString(" %1 axis: %2 px a tick for %3 px labels")
                 .arg(horizontal ? "time" : "value")
                 .arg(px, 0, 'f', 0)
                 .arg(widest);
  }
  return out;
}

}  // namespace

// Drags the separator on the inner edge of a side dock by dx pixels, as a user widens it
// (through the window, as the X server's events come: QMainWindow moves separators itself).
void dragSeparator(QDockWidget& dock, int dx) {
  auto* w = static_cast<QWidget*>(dock.parent());
  const QRect g = dock.geometry();
  const bool left = g.center().x() < w->width() / 2;
  const QPoint at(left ? g.right() + 3 : g.left() - 3, g.center().y());
  QTest::mousePress(w->windowHandle(), Qt::LeftButton, {}, at);
  for (int k = 1; k <= 4; ++k) QTest::mouseMove(w->windowHandle(), at + QPoint(dx * k / 4, 0));
  QTest::mouseRelease(w->windowHandle(), Qt::LeftButton, {}, at + QPoint(dx, 0));
  QTest::qWait(100);
}

// Empty when the side docks are back within 4 px of the widths they had; else what they are.
QString widthsBack(const QDockWidget& scene, const QDockWidget& plots, int left, int right) {
  if (std::abs(scene.width() - left) <= 4 && std::abs(plots.width() - right) <= 4) return {};
  return QString("left at %1 and %2 px, back at %3 and %4")
      .arg(left)
      .arg(right)
      .arg(scene.width())
      .arg(plots.width());
}

class LayoutTest : public QObject {
  Q_OBJECT
  std::unique_ptr<MainWindow> w_;

 private slots:
  void initTestCase() { QStandardPaths::setTestModeEnabled(true); }
  void init() { QVERIFY((w_ = gui_test::shownWindow())); }
  void cleanup() { w_.reset(); }

  // Item 2 at three sizes: the slider keeps room to scrub, no name in the scene panel is cut,
  // the plots' tick labels fit between their ticks.
  void theWindowIsUsableAtEverySize() {
    QVERIFY(gui_test::open(*w_, "chairs"));
    QVERIFY(gui_test::planAndWait(*w_));
    w_->timeline()->setTime(0.5 * w_->timeline()->duration());
    for (const QSize size : {QSize(800, 600), QSize(1280, 800), QSize(1920, 1080)}) {
      w_->resize(size);
      QTest::qWait(300);
      const QString at = QString("%1x%2").arg(size.width()).arg(size.height());
      QVERIFY(w_->grab().save(screenshotDir() + "/glissade_" + at + ".png"));
      auto* slider = w_->timeline()->findChild<QSlider*>();
      QVERIFY2(slider->width() >= 0.4 * w_->viewport().width(),
               qPrintable(at + ": slider " + QString::number(slider->width()) + " px"));
      const QString cut = cutNames(*w_->findChild<QTreeWidget*>());
      QVERIFY2(cut.isEmpty(), qPrintable(at + ": cut in the scene panel:" + cut));
      for (int a = 0; a < 2; ++a) {
        const QString crowded = crowdedAxes(*w_->plot(a));
        QVERIFY2(crowded.isEmpty(), qPrintable(at + ":" + crowded));
      }
      QVERIFY2(w_->viewport().width() >= 320, qPrintable(at));
    }
  }

  // Item 10: docks come back as wide as they were left.
  void docksComeBackAsTheyWereLeft() {
    auto* scene = w_->findChild<QDockWidget*>("Scene");
    auto* plots = w_->findChild<QDockWidget*>("Plots");
    w_->resize(1700, 1000);  // not the size a new window opens at
    QTest::qWait(200);
    dragSeparator(*scene, 80);
    dragSeparator(*plots, -90);
    QVERIFY(scene->width() > 300 && plots->width() > 400);
    const int left = scene->width(), right = plots->width();
    w_->saveLayout();
    w_.reset();
    w_ = std::make_unique<MainWindow>();
    w_->setInteractive(false);
    w_->restoreLayout();
    w_->show();
    QVERIFY(QTest::qWaitForWindowExposed(w_.get()));
    QTest::qWait(200);
    scene = w_->findChild<QDockWidget*>("Scene");
    plots = w_->findChild<QDockWidget*>("Plots");
    const QString back = widthsBack(*scene, *plots, left, right);
    QVERIFY2(back.isEmpty(), qPrintable(back));
  }

  // Item 10: docks a smaller window narrowed are as wide as they were once it is large again
  // (the plot's time axis had read "8 ... ... ..." since).
  void docksWidenAgainWithTheWindow() {
    QVERIFY(gui_test::open(*w_, "chairs"));
    QTest::qWait(200);
    auto* scene = w_->findChild<QDockWidget*>("Scene");
    auto* plots = w_->findChild<QDockWidget*>("Plots");
    const int left = scene->width(), right = plots->width();
    w_->resize(800, 600);
    QTest::qWait(200);
    w_->resize(1280, 800);
    QTest::qWait(200);
    const QString back = widthsBack(*scene, *plots, left, right);
    QVERIFY2(back.isEmpty(), qPrintable(back));
  }

  // Item 10: a dock closed and opened again from the View menu comes back as wide as it was.
  void aDockClosedAndReopenedKeepsItsWidth() {
    QVERIFY(gui_test::open(*w_, "chairs"));
    for (const char* name : {"Plots", "Scene"}) {
      auto* dock = w_->findChild<QDockWidget*>(name);
      w_->resizeDocks({dock}, {380}, Qt::Horizontal);
      QTest::qWait(200);
      const int was = dock->width();
      dock->toggleViewAction()->trigger();
      QTest::qWait(100);
      QVERIFY(!dock->isVisible());
      dock->toggleViewAction()->trigger();
      QTest::qWait(200);
      QVERIFY2(std::abs(dock->width() - was) <= 4,
               qPrintable(QString("%1: %2 px, back %3").arg(name).arg(was).arg(dock->width())));
      dock->setFloating(true);
      QTest::qWait(200);
      dock->setFloating(false);
      QTest::qWait(200);
      QVERIFY2(
          std::abs(dock->width() - was) <= 4,
          qPrintable(
              QString("%1 docked again: %2 px, back %3").arg(name).arg(was).arg(dock->width())));
    }
  }

  // Item 10: one line a message in the log, however narrow its dock.
  void theLogKeepsOneLineAMessage() {
    QVERIFY(gui_test::open(*w_, "chairs"));
    auto* log = w_->findChild<QPlainTextEdit*>();
    QVERIFY(log);
    QTest::qWait(100);
    for (QTextBlock b = log->document()->begin(); b.isValid(); b = b.next())
      QVERIFY2(!b.layout() || b.layout()->lineCount() <= 1, qPrintable("wrapped: " + b.text()));
  }
};

QTEST_MAIN(LayoutTest)
#include "layout_test.moc"
