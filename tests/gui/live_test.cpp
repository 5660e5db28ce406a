// Live mode (issue 38), driven by real mouse events under a real X server: the walk follows a
// chair dragged across the robot's way without Plan being pressed, the view keeps drawing while
// the worker plans, and a plan is never shown for a scene other than the one on screen.
#include <QAction>
#include <QElapsedTimer>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QUndoStack>
#include <QtTest/QtTest>

#include "app/gui/main_window.h"
#include "core/collision/collision_model.h"
#include "core/walk/walk_check.h"
#include "gui_helpers.h"
#include "widgets/viewport.h"

using glissade::gui::MainWindow;
using gui_test::pixelOf;

class LiveTest : public QObject {
  Q_OBJECT
  std::unique_ptr<MainWindow> w_;

  // The walk on screen, checked against the scene on screen.
  bool walkHoldsOnScreen() {
    const auto out = w_->outcome();
    if (!out || !out->ok() || w_->stale() || out->edit != w_->editCount()) return false;
    const auto& sc = w_->document().scene();
    const glissade::collision::CollisionModel cm(sc.robot, sc.obstacles);
    const auto check = glissade::walk::checkWalk(sc, cm, out->walk->trajectory);
    if (!check.ok) qWarning("%s", check.violation.c_str());
    return check.ok;
  }
  int objectIndex(const std::string& name) {
    const auto& objects = w_->document().scene().objects;
    for (size_t i = 0; i < objects.size(); ++i)
      if (objects[i].name == name) return static_cast<int>(i);
    return -1;
  }

 private slots:
  void initTestCase() { QStandardPaths::setTestModeEnabled(true); }
  void init() {
    QVERIFY((w_ = gui_test::shownWindow()));
    w_->findChild<QAction*>("plan Live")->setChecked(true);
  }
  void cleanup() { w_.reset(); }

  // A chair dragged 12 cm into the way by its gizmo, a mouse move every 30 ms for about a
  // second: the view keeps drawing while replans start and stop (frames are painted between
  // two moves with a plan running across both), and after the release the walk on screen is
  // the edited scene's, sound in it, repaired from the one before. How fast it draws and
  // follows is printed, not asserted: a loaded machine is slower, not wrong (`glissade --play`
  // measures frame rates).
  void theWalkFollowsAChairDraggedAcrossTheWay() {
    QVERIFY(gui_test::open(*w_, "chairs"));
    // The repair gets a share of the scene's timeout by the clock: loaded or sanitized, 30 s
    // left it too little, and the edit was planned whole.
    glissade::gui::SceneState st = w_->document().state();
    st.planner.timeout = 3600;
    w_->document().edit(st, "timeout");
    QVERIFY(gui_test::planAndWait(*w_));
    const int chairs = objectIndex("chairs");
    QVERIFY(chairs >= 0);
    w_->setTool(MainWindow::Tool::kSelect);
    w_->selectObject(chairs);
    const auto g = w_->gizmo();
    QVERIFY(g.has_value());
    const Eigen::Vector3d dir = Eigen::Vector3d::UnitY();
    const Eigen::Vector3d handle = g->centre + 0.8 * g->size * dir;
    const QPoint a = pixelOf(*w_, handle), b = pixelOf(*w_, handle - 0.12 * dir);
    QWidget* v = &w_->viewport();
    QTest::mousePress(v, Qt::LeftButton, {}, a);
    w_->viewport().resetFrameStats();
    int painted_while_planning = 0;
    for (int k = 1; k <= 30; ++k) {
      QTest::mouseMove(v, a + (b - a) * k / 30);
      const bool before = w_->planning();
      const int frames = w_->viewport().frameStats().frames;
      QTest::qWait(30);
      if (before && w_->planning())
        painted_while_planning += w_->viewport().frameStats().frames - frames;
    }
    const glissade::widgets::FrameStats fs = w_->viewport().frameStats();
    QTest::mouseRelease(v, Qt::LeftButton, {}, b);
    QVERIFY2(painted_while_planning > 0,
             qPrintable(QString("%1 frames in the drag, none while a plan ran").arg(fs.frames)));
    QElapsedTimer follow;
    follow.start();
    QTRY_VERIFY_WITH_TIMEOUT(walkHoldsOnScreen(), 120000);
    qInfo("drag: %d frames at %.1f fps, %d while planning; followed %lld ms after the release",
          fs.frames, fs.fps(), painted_while_planning, static_cast<long long>(follow.elapsed()));
    QVERIFY(w_->outcome()->repaired);
    QVERIFY2(w_->statusText().startsWith("solved"), qPrintable(w_->statusText()));
    // Undo replans the same way: the walk on screen is again the scene's on screen.
    w_->document().undoStack()->undo();
    QVERIFY(w_->stale() || w_->planning());
    QTRY_VERIFY_WITH_TIMEOUT(walkHoldsOnScreen(), 120000);
  }

  // Without a plan on screen, an edit plans nothing; with Live off, an edit clears the plan.
  void liveWaitsForAPlanAndCanBeTurnedOff() {
    QVERIFY(gui_test::open(*w_, "chairs"));
    glissade::gui::SceneState st = w_->document().state();
    st.goal.base.x -= 0.1;
    w_->document().edit(st, "goal");
    QVERIFY(!w_->planning());
    QVERIFY(gui_test::planAndWait(*w_));
    w_->findChild<QAction*>("plan Live")->setChecked(false);
    st.goal.base.x -= 0.1;
    w_->document().edit(st, "goal again");
    QVERIFY(!w_->planning());
    QVERIFY(!w_->outcome());
    w_->findChild<QAction*>("plan Live")->setChecked(true);
  }
};

QTEST_MAIN(LiveTest)
#include "live_test.moc"
