// The app as a newcomer meets it (issue 40), driven by real mouse and key events under a real X
// server: what the status bar says, what a tool does after its click, what the menus offer.
#include <QAction>
#include <QLabel>
#include <QMenuBar>
#include <QSignalSpy>
#include <QSlider>
#include <QStandardPaths>
#include <QToolButton>
#include <QUndoStack>
#include <QWheelEvent>
#include <QtTest/QtTest>

#include "app/gui/main_window.h"
#include "core/collision/collision_model.h"
#include "core/collision/queries.h"
#include "gui_helpers.h"
#include "render/picking.h"
#include "widgets/timeline.h"
#include "widgets/viewport.h"
#include "widgets/walk_plot.h"

namespace widgets = glissade::widgets;

using glissade::gui::MainWindow;
using gui_test::pixelOf;

class UsabilityTest : public QObject {
  Q_OBJECT
  std::unique_ptr<MainWindow> w_;

  QAction* action(const QString& name) { return w_->findChild<QAction*>(name); }
  // A goal set with the Set Goal tool, holding `mods`.
  void setGoal(const Eigen::Vector3d& at, Qt::KeyboardModifiers mods = {}) {
    w_->setTool(MainWindow::Tool::kGoal);
    gui_test::drag(*w_, pixelOf(*w_, at), pixelOf(*w_, at + Eigen::Vector3d(0.5, 0, 0)), mods);
  }

 private slots:
  void initTestCase() { QStandardPaths::setTestModeEnabled(true); }
  void init() {
    QVERIFY((w_ = gui_test::shownWindow()));
    action("plan Live")->setChecked(true);  // the default; a test may turn it off
  }
  void cleanup() { w_.reset(); }

  // Item 5: a tool falls back to Select after its one use; Shift keeps it.
  void aToolGoesBackToSelectAfterItsClick() {
    QVERIFY(gui_test::open(*w_, "chairs"));
    setGoal({-0.5, 0, 0});
    QCOMPARE(static_cast<int>(w_->tool()), static_cast<int>(MainWindow::Tool::kSelect));
    QVERIFY(action("tool Select")->isChecked());
    setGoal({-0.4, 0, 0}, Qt::ShiftModifier);
    QCOMPARE(static_cast<int>(w_->tool()), static_cast<int>(MainWindow::Tool::kGoal));
    // A stray click now selects, it does not move the goal.
    const double x = w_->document().scene().goal.base.x;
    w_->setTool(MainWindow::Tool::kSelect);
    QTest::mouseClick(&w_->viewport(), Qt::LeftButton, {}, pixelOf(*w_, {0.8, 0.2, 0}));
    QCOMPARE(w_->document().scene().goal.base.x, x);
  }

  // Item 3: a goal dropped outside the planner's bounds grows them to hold it, in the same undo
  // step, and says so; the planner panel shows the bounds, and the plan then goes there.
  void aGoalOutsideTheBoundsGrowsThem() {
    QVERIFY(gui_test::open(*w_, "chairs"));
    const auto& planner = w_->document().scene().planner;
    QVERIFY(planner.bounds_lo.y() > -0.5);  // the chairs' corridor
    const int steps = w_->document().undoStack()->count();
    setGoal({1.0, -0.8, 0});
    QVERIFY(std::abs(w_->document().scene().goal.base.y + 0.8) < 0.02);
    QVERIFY(planner.bounds_lo.y() <= -1.0);
    QVERIFY2(w_->statusText().contains("bounds grow"), qPrintable(w_->statusText()));
    QCOMPARE(w_->document().undoStack()->count(), steps + 1);
    w_->document().undoStack()->undo();
    QVERIFY(planner.bounds_lo.y() > -0.5);
  }

  // Item 4: Hand Target on the apartment's table stands the target off the top, where the hand
  // has room, and Plan then reaches it (on the top itself every configuration collided).
  void aHandTargetOnATablePlans() {
    QVERIFY(gui_test::open(*w_, "apartment"));
    w_->setTool(MainWindow::Tool::kHand);
    QTest::mouseClick(&w_->viewport(), Qt::LeftButton, {}, pixelOf(*w_, {1.8, 0.95, 0.75}));
    const auto& goal = w_->document().scene().goal;
    QCOMPARE(static_cast<int>(goal.kind), static_cast<int>(glissade::scene::Goal::Kind::kHand));
    QVERIFY(goal.position.z() > 0.8);
    QVERIFY2(w_->statusText().contains("z = "), qPrintable(w_->statusText()));
    QVERIFY(gui_test::planAndWait(*w_));
  }

  // Item 11: keys for the tools and the preset views over the viewport, Ctrl+Shift+S for Save
  // As, and Help > Keyboard Shortcuts listing them all.
  void toolsAndViewsHaveKeysAndHelpListsThem() {
    QVERIFY(gui_test::open(*w_, "chairs"));
    w_->activateWindow();
    QVERIFY(QTest::qWaitForWindowActive(w_.get()));
    w_->viewport().setFocus();
    QTest::keyClick(&w_->viewport(), Qt::Key_G);
    QCOMPARE(static_cast<int>(w_->tool()), static_cast<int>(MainWindow::Tool::kGoal));
    QTest::keyClick(&w_->viewport(), Qt::Key_S);
    QCOMPARE(static_cast<int>(w_->tool()), static_cast<int>(MainWindow::Tool::kSelect));
    QTest::keyClick(&w_->viewport(), Qt::Key_7);
    const auto& cam = w_->viewport().camera();
    QVERIFY((cam.eye - cam.target).normalized().z() > 0.9);  // looking down
    QTest::keyClick(&w_->viewport(), Qt::Key_1);
    QVERIFY(std::abs((cam.eye - cam.target).normalized().z()) < 0.5);
    const QString keys = w_->shortcutsText();
    QVERIFY2(keys.contains("Ctrl+Shift+S\tSave As"), qPrintable(keys));
    QVERIFY(keys.contains("G\tSet Goal") && keys.contains("7\ttop view"));
    bool help = false;
    for (QAction* a : w_->menuBar()->actions()) help = help || a->text() == "&Help";
    QVERIFY(help);
  }

  // Item 12: a new object is dropped near where the camera looks, but not inside what is there
  // (here a chair) nor on the robot's start or goal.
  void aNewObjectLandsOnFreeFloor() {
    QVERIFY(gui_test::open(*w_, "chairs"));
    const auto& sc = w_->document().scene();
    Eigen::Vector3d chair = Eigen::Vector3d::Zero();
    for (const auto& o : sc.obstacles)
      if (o.name.find("chair_left") != std::string::npos) chair = o.pose.translation();
    QVERIFY(chair.norm() > 0);
    glissade::render::Camera cam = w_->viewport().camera();
    cam.eye += Eigen::Vector3d(chair.x(), chair.y(), 0) - cam.target;
    cam.target = Eigen::Vector3d(chair.x(), chair.y(), 0);
    w_->viewport().setCamera(cam);
    const glissade::collision::CollisionModel cm(sc.robot, sc.obstacles);
    QVERIFY(glissade::collision::pointClearance(cm, cam.target + Eigen::Vector3d(0, 0, 0.15)) <
            0.26);  // the view's centre is in the chair
    const size_t before = sc.objects.size();
    w_->addPrimitive(glissade::model::Geometry::Shape::Box);
    QCOMPARE(sc.objects.size(), before + 1);
    const Eigen::Vector3d at = sc.objects.back().pose.translation();
    QVERIFY(glissade::collision::pointClearance(cm, at) > 0.26);  // its half diagonal
    QVERIFY((at.head<2>() - sc.start_configuration.head<2>()).norm() > 0.8);
    QVERIFY((at - cam.target).head<2>().norm() < 1.5);  // still near where the camera looks
  }

  // Items 6 and 8: the status bar tells the state of the plan on screen; exports need a plan.
  void theStatusBarAndTheExportsFollowThePlan() {
    QVERIFY(gui_test::open(*w_, "chairs"));
    QVERIFY(!w_->statusText().contains("set a goal"));  // the scene has one
    QVERIFY(!action("export Walk CSV...")->isEnabled());
    QVERIFY(!action("export Video...")->isEnabled());
    QVERIFY(!action("export Report JSON...")->isEnabled());
    QVERIFY(action("export Screenshot...")->isEnabled());
    setGoal({-0.5, 0, 0});
    QVERIFY(gui_test::planAndWait(*w_));
    QVERIFY(w_->statusText().startsWith("solved"));
    QVERIFY(action("export Walk CSV...")->isEnabled());
    QVERIFY(action("export Report JSON...")->isEnabled());
    // Live, an edit replans, and the bar says so; with Live off, the plan on screen is gone.
    setGoal({-0.45, 0, 0});
    QVERIFY(w_->statusText().startsWith("Replanning"));
    QTRY_VERIFY_WITH_TIMEOUT(w_->statusText().startsWith("solved"), 30000);
    action("plan Live")->setChecked(false);
    setGoal({-0.4, 0, 0});
    QVERIFY(w_->statusText().contains("scene changed"));
    QVERIFY(!action("export Walk CSV...")->isEnabled());
  }

  // Item 6: Esc cancels a plan, and that is not an error.
  void escCancelsAndIsNotAnError() {
    QVERIFY(gui_test::open(*w_, "cluttered"));
    QSignalSpy done(w_.get(), &MainWindow::planFinished);
    w_->plan();
    w_->activateWindow();
    QVERIFY(QTest::qWaitForWindowActive(w_.get()));
    QTest::keyClick(w_.get(), Qt::Key_Escape);
    QVERIFY(done.wait(1800000));
    QCOMPARE(done.takeFirst().at(0).toBool(), false);
    QVERIFY2(w_->statusText().startsWith("Cancelled"), qPrintable(w_->statusText()));
    QVERIFY(!w_->logText().contains("error:"));
  }

  // Item 6: a failure's message counts the samples as the progress did: every search of the
  // stage, not only the last one's (the bar had shown 10,987 and the message 9,299).
  void aFailureCountsTheSamplesTheProgressShowed() {
    QVERIFY(gui_test::open(*w_, "cluttered"));
    glissade::gui::SceneState st = w_->document().state();
    st.planner.max_samples = 60;  // too few for any search
    w_->document().edit(st, "test: starve the planner");
    QVERIFY(!gui_test::planAndWait(*w_));
    const QString text = w_->statusText();
    const QRegularExpression last("(\\d+) samples[:)]"), all("([\\d,.]+) samples in all");
    const auto l = last.match(text), a = all.match(text);
    QVERIFY2(l.hasMatch() && a.hasMatch(), qPrintable(text));
    const long total = QString(a.captured(1)).remove(',').remove('.').toLong();
    QVERIFY2(total > l.captured(1).toLong(), qPrintable(text));  // two searches ran
  }

  // Issue 38: a failure shows over the view why, and in it where: the robot red at the goal
  // that collides, the chair it hits red. The next edit takes it away.
  void aFailureShowsWhereInTheView() {
    QVERIFY(gui_test::open(*w_, "chairs"));
    action("plan Live")->setChecked(false);
    const auto& sc = w_->document().scene();
    const glissade::collision::CollisionModel cm(sc.robot, sc.obstacles);
    Eigen::Vector3d left, right;  // the chairs' centres
    for (size_t k = 0; k < sc.obstacles.size(); ++k)
      (sc.obstacles[k].name.find("chair_left") != std::string::npos ? left : right) =
          cm.obstacleBoxes()[k].center();
    setGoal({left.x(), left.y(), 0});
    QVERIFY(!gui_test::planAndWait(*w_));
    auto* banner = w_->viewport().findChild<QLabel*>("failure banner");
    QVERIFY(banner && banner->isVisible());
    QVERIFY2(banner->text().contains("chair_left") && banner->text().contains("in red"),
             qPrintable(banner->text()));
    widgets::Viewport& v = w_->viewport();
    QTest::qWait(50);
    const QImage f = v.grabFramebuffer();
    // Of the chair's pixels near its centre, the share drawn red.
    auto redShare = [&](const Eigen::Vector3d& c) {
      const QPoint at = pixelOf(*w_, c);
      int red = 0, n = 0;
      for (int dy = -12; dy <= 12; dy += 3)
        for (int dx = -12; dx <= 12; dx += 3)
          if (auto hit = v.pickAt(at + QPoint(dx, dy)); hit && hit->pick == 0) {
            const QColor px = f.pixelColor((at + QPoint(dx, dy)) * f.width() / v.width());
            ++n;
            red += px.red() > px.green() + 80 && px.red() > px.blue() + 80;
          }
      return n > 0 ? static_cast<double>(red) / n : -1.0;
    };
    QVERIFY2(redShare(left) > 0.5, qPrintable(QString::number(redShare(left))));
    QVERIFY2(redShare(right) >= 0 && redShare(right) < 0.2,
             qPrintable(QString::number(redShare(right))));
    setGoal({-0.5, 0, 0});
    QVERIFY(!banner->isVisible());
  }

  // Item 7: Home and End over the view go to the ends; the buttons say what they do; a click
  // on the slider's track jumps there.
  void theTimelineGoesWhereItSays() {
    QVERIFY(gui_test::open(*w_, "chairs"));
    setGoal({-0.5, 0, 0});
    QVERIFY(gui_test::planAndWait(*w_));
    widgets::Timeline* t = w_->timeline();
    w_->activateWindow();
    QVERIFY(QTest::qWaitForWindowActive(w_.get()));
    w_->viewport().setFocus();
    QTest::keyClick(&w_->viewport(), Qt::Key_End);
    QCOMPARE(t->time(), t->duration());
    QTest::keyClick(&w_->viewport(), Qt::Key_Home);
    QCOMPARE(t->time(), 0.0);
    QVERIFY(t->findChild<QToolButton*>("To the end (End)"));
    t->findChild<QToolButton*>("To the end (End)")->click();
    QCOMPARE(t->time(), t->duration());
    t->findChild<QToolButton*>("Back one frame (Left)")->click();
    QVERIFY(std::abs(t->time() - (t->duration() - 1.0 / 30)) < 1e-9);
    auto* slider = t->findChild<QSlider*>();
    QTest::mouseClick(slider, Qt::LeftButton, {},
                      QPoint(slider->width() / 4, slider->height() / 2));
    QVERIFY2(std::abs(t->time() / t->duration() - 0.25) < 0.05,
             qPrintable(QString::number(t->time() / t->duration())));
  }

  // Item 12: Delete with nothing deletable selected says so.
  void deleteWithoutAnObjectSaysWhy() {
    QVERIFY(gui_test::open(*w_, "chairs"));
    w_->selectObject(-1);
    const size_t objects = w_->document().scene().objects.size();
    w_->deleteSelected();
    QCOMPARE(w_->document().scene().objects.size(), objects);
    QVERIFY(w_->statusText().startsWith("Nothing to delete"));
  }

  // Item 9: a menu opened with the mouse and closed with Esc leaves Space to the timeline.
  void spaceAfterAMenuClosedWithEscPlays() {
    QVERIFY(gui_test::open(*w_, "chairs"));
    setGoal({-0.5, 0, 0});
    QVERIFY(gui_test::planAndWait(*w_));
    w_->activateWindow();
    QVERIFY(QTest::qWaitForWindowActive(w_.get()));
    w_->viewport().setFocus();
    QMenuBar* bar = w_->menuBar();
    QAction* planMenu = nullptr;
    for (QAction* a : bar->actions())
      if (a->text() == "&Plan") planMenu = a;
    QVERIFY(planMenu);
    QTest::mouseClick(bar, Qt::LeftButton, {}, bar->actionGeometry(planMenu).center());
    QTRY_VERIFY(QApplication::activePopupWidget());
    QTest::keyClick(QApplication::activePopupWidget(), Qt::Key_Escape);
    QTRY_VERIFY(!QApplication::activePopupWidget());
    QTest::qWait(50);
    QWidget* focus = QApplication::focusWidget();
    QVERIFY(focus);
    QTest::keyClick(focus, Qt::Key_Space);
    QTest::qWait(50);
    QVERIFY2(!QApplication::activePopupWidget(), "Space opened the menu again");
    QVERIFY(w_->timeline()->playing());
  }

  // Item 11: the wheel zooms toward what is under the cursor, which stays there; the view has
  // an axes triad in its corner.
  void theWheelZoomsTowardTheCursor() {
    QVERIFY(gui_test::open(*w_, "chairs"));
    widgets::Viewport& v = w_->viewport();
    const QPoint at(v.width() * 3 / 4, v.height() / 3);
    const auto hit = v.pickAt(at);
    Eigen::Vector3d p;
    QVERIFY(hit || glissade::render::hitPlane(v.rayAt(at), 0, p));
    if (hit) p = hit->point;
    const double before = (v.camera().eye - v.camera().target).norm();
    QWheelEvent wheel(at, v.mapToGlobal(at), {}, QPoint(0, 240), Qt::NoButton, {},
                      Qt::NoScrollPhase, false);
    QApplication::sendEvent(&v, &wheel);
    QVERIFY((v.camera().eye - v.camera().target).norm() < 0.9 * before);
    QVERIFY2((v.project(p) - QPointF(at)).manhattanLength() < 2,
             qPrintable(QString("moved to %1, %2").arg(v.project(p).x()).arg(v.project(p).y())));
    const QImage frame = v.grabFramebuffer();
    int red = 0;  // the triad's x axis, bottom left
    for (int y = frame.height() * 3 / 4; y < frame.height(); ++y)
      for (int x = 0; x < frame.width() / 4; ++x) {
        const QColor c = frame.pixelColor(x, y);
        red += c.red() > 150 && c.green() < 100 && c.blue() < 100;
      }
    QVERIFY(red > 10);
  }

  // Item 11: a click on a plot goes to that time, the wheel zooms its time axis about the
  // cursor, a double-click shows the whole walk again.
  void thePlotsSeekAndZoom() {
    QVERIFY(gui_test::open(*w_, "chairs"));
    setGoal({-0.5, 0, 0});
    QVERIFY(gui_test::planAndWait(*w_));
    widgets::WalkPlot* plot = w_->plot(0);
    const auto [lo, hi] = plot->timeRange();
    const QPoint at(static_cast<int>(plot->xOf(lo + 0.3 * (hi - lo))), plot->height() / 3);
    QTest::mouseClick(plot, Qt::LeftButton, {}, at);
    const double t0 = w_->outcome()->walk->trajectory.samples.front().t;
    QVERIFY2(std::abs(w_->timeline()->time() + t0 - plot->timeAt(at)) < 0.05,
             qPrintable(QString::number(w_->timeline()->time())));
    QVERIFY(std::abs(plot->cursorTime() - plot->timeAt(at)) < 0.05);
    const double under = plot->timeAt(at);
    QWheelEvent wheel(at, plot->mapToGlobal(at), {}, QPoint(0, 360), Qt::NoButton, {},
                      Qt::NoScrollPhase, false);
    QApplication::sendEvent(plot, &wheel);
    QTest::qWait(50);
    const auto [zlo, zhi] = plot->timeRange();
    QVERIFY(zhi - zlo < 0.6 * (hi - lo));
    QVERIFY(std::abs(plot->timeAt(at) - under) < 0.05);
    QTest::mouseDClick(plot, Qt::LeftButton, {}, at);
    QCOMPARE(plot->timeRange(), std::pair(lo, hi));
  }

  // Item 11: the selected object hidden (Ctrl+H) or see-through (X), clicks passing through
  // it to what is behind, and Ctrl+Shift+H shows all again.
  void anObjectCanBeHiddenOrSeenThrough() {
    QVERIFY(gui_test::open(*w_, "chairs"));
    widgets::Viewport& v = w_->viewport();
    QPoint at;  // a pixel of the chairs
    for (int y = 10; y < v.height() && at.isNull(); y += 6)
      for (int x = 10; x < v.width() && at.isNull(); x += 6)
        if (auto hit = v.pickAt(QPoint(x, y)); hit && hit->pick == 0) at = QPoint(x, y);
    QVERIFY(!at.isNull());
    auto pixel = [&] {
      QTest::qWait(50);
      const QImage f = v.grabFramebuffer();
      return f.pixelColor(at * f.width() / v.width());
    };
    const QColor shown = pixel();
    w_->selectObject(0);
    w_->activateWindow();
    QVERIFY(QTest::qWaitForWindowActive(w_.get()));
    v.setFocus();
    QTest::keyClick(&v, Qt::Key_H, Qt::ControlModifier);
    QVERIFY2(w_->statusText().contains("hidden"), qPrintable(w_->statusText()));
    const QColor hidden = pixel();
    QVERIFY(std::abs(hidden.lightness() - shown.lightness()) > 30);
    QVERIFY(!v.pickAt(at) || v.pickAt(at)->pick != 0);
    QTest::keyClick(&v, Qt::Key_H, Qt::ControlModifier | Qt::ShiftModifier);
    QCOMPARE(pixel(), shown);
    QTest::keyClick(&v, Qt::Key_X);
    const QColor through = pixel();
    QVERIFY(through != shown && through != hidden);
    QVERIFY(!v.pickAt(at) || v.pickAt(at)->pick != 0);
    w_->selectObject(-1);
    QTest::keyClick(&v, Qt::Key_X);
    QVERIFY(w_->statusText().startsWith("Select an object"));
  }

  // Item 1: after Plan > Simulate the status bar gives the verdict, not "Simulating: 98 %".
  void theSimulationsVerdictStaysInTheStatusBar() {
    QVERIFY(gui_test::open(*w_, "chairs"));
    setGoal({-0.5, 0, 0});
    QVERIFY(gui_test::planAndWait(*w_));
    QSignalSpy simulated(w_.get(), &MainWindow::simulationFinished);
    w_->simulate();
    QVERIFY(simulated.wait(600000));
    QVERIFY(simulated.takeFirst().at(0).toBool());
    QVERIFY2(!w_->statusText().contains("Simulating"), qPrintable(w_->statusText()));
    QVERIFY(w_->statusText().contains("stayed up"));
    QTest::qWait(300);  // a late progress report must not bring the old text back
    QVERIFY(!w_->statusText().contains("Simulating"));
  }
};

QTEST_MAIN(UsabilityTest)
#include "usability_test.moc"
