// The desktop app under a real X server (xvfb-run), a real GL context and real planning:
// open, edit with simulated mouse input, plan, scrub, undo/redo, save and reload.
#include <QDoubleSpinBox>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QMimeData>
#include <QProcess>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QUndoStack>
#include <QtTest/QtTest>

#include "app/gui/main_window.h"
#include "core/model/kinematics.h"
#include "core/planning/reach.h"
#include "core/scene/scene_writer.h"
#include "gui_helpers.h"
#include "render/picking.h"
#include "widgets/timeline.h"
#include "widgets/viewport.h"
#include "widgets/walk_plot.h"

using glissade::gui::MainWindow;
namespace render = glissade::render;
namespace scene = glissade::scene;

namespace {

using gui_test::pixelOf;
using gui_test::scenePath;

// Pixels of the image that differ from the viewport's background.
int nonBackground(const QImage& im) {
  const QColor bg = QColor::fromRgbF(0.93f, 0.94f, 0.96f);
  int n = 0;
  for (int y = 0; y < im.height(); y += 4)
    for (int x = 0; x < im.width(); x += 4) {
      const QColor c = im.pixelColor(x, y);
      if (std::abs(c.red() - bg.red()) + std::abs(c.green() - bg.green()) +
              std::abs(c.blue() - bg.blue()) >
          30)
        ++n;
    }
  return n;
}

int colorDistance(const QColor& a, const QColor& b) {
  return std::abs(a.red() - b.red()) + std::abs(a.green() - b.green()) +
         std::abs(a.blue() - b.blue());
}

}  // namespace

class MainWindowTest : public QObject {
  Q_OBJECT
 private:
  std::unique_ptr<MainWindow> w_;

  void open(const char* name) { QVERIFY(gui_test::open(*w_, name)); }
  void drag(const QPoint& a, const QPoint& b) { gui_test::drag(*w_, a, b); }
  bool planAndWait() { return gui_test::planAndWait(*w_); }

 private slots:
  void initTestCase() { QStandardPaths::setTestModeEnabled(true); }  // recent files apart

  void init() { QVERIFY((w_ = gui_test::shownWindow())); }
  void cleanup() { w_.reset(); }

  void opensEachSceneAndDrawsIt() {
    for (const char* name : {"chairs", "cluttered", "apartment", "building", "kestrel_apartment"}) {
      open(name);
      QCOMPARE(w_->document().scene().name, std::string(name));
      const QImage im = w_->viewport().grabFramebuffer();
      QVERIFY(nonBackground(im) > 500);
      // The robot is drawn where the camera projects its waist.
      const Eigen::VectorXd& q = w_->document().scene().start_configuration;
      const QPoint waist = pixelOf(*w_, q.head<3>());
      const auto hit = w_->viewport().pickAt(waist);
      QVERIFY(hit && hit->pick == render::kPickRobot);
      QVERIFY(colorDistance(im.pixelColor(waist), QColor::fromRgbF(0.93f, 0.94f, 0.96f)) > 20);
      // A still view is redrawn multisampled: the same picture, edges smoothed.
      w_->viewport().smoothNextFrame();
      const QImage smooth = w_->viewport().grabFramebuffer();
      int changed = 0;
      for (int y = 0; y < im.height(); ++y)
        for (int x = 0; x < im.width(); ++x)
          changed += colorDistance(im.pixelColor(x, y), smooth.pixelColor(x, y)) > 24;
      QVERIFY(changed > 100);
      QVERIFY(changed < im.width() * im.height() / 10);
    }
  }

  void droppedSceneFileOpens() {
    open("cluttered");
    QMimeData mime;
    mime.setUrls({QUrl::fromLocalFile(scenePath("apartment"))});
    QDragEnterEvent enter(QPoint(400, 300), Qt::CopyAction, &mime, Qt::LeftButton, Qt::NoModifier);
    QApplication::sendEvent(w_.get(), &enter);
    QVERIFY(enter.isAccepted());
    QDropEvent drop(QPointF(400, 300), Qt::CopyAction, &mime, Qt::LeftButton, Qt::NoModifier);
    QApplication::sendEvent(w_.get(), &drop);
    QCOMPARE(w_->document().scene().name, std::string("apartment"));
  }

  void badSceneIsReportedAndTheWindowKeepsWorking() {
    open("chairs");
    QTemporaryDir dir;
    const QString bad = dir.filePath("bad.yaml");
    QFile f(bad);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write("robot: nowhere.yaml\nstart: {base: [0, 0, 0]}\ngoal: {base: [1, 0, 0]}\n");
    f.close();
    QVERIFY(!w_->openScene(bad));
    QVERIFY(w_->logText().contains("bad.yaml"));
    QVERIFY(w_->logText().contains("nowhere.yaml"));
    QCOMPARE(w_->document().scene().name, std::string("chairs"));  // still open
    // A mesh that does not load is named and nothing is added.
    const size_t n = w_->document().scene().objects.size();
    QVERIFY(!w_->addMesh(dir.filePath("nope.obj")));
    QVERIFY(w_->logText().contains("nope.obj"));
    QCOMPARE(w_->document().scene().objects.size(), n);
    QVERIFY(!w_->document().modified());
  }

  void unreadableTextureIsLoggedAndItsMeshDrawn() {
    QTemporaryDir dir;
    auto write = [&](const QString& name, const QByteArray& text) {
      QFile f(dir.filePath(name));
      QVERIFY(f.open(QIODevice::WriteOnly));
      f.write(text);
    };
    write("crate.mtl", "newmtl m\nKd 0.1 0.6 0.1\nmap_Kd crate_texture.jpg\n");
    write("crate_texture.jpg", "not a JPEG");
    write("crate.obj",
          "mtllib crate.mtl\nv -0.4 -0.4 0\nv 0.4 -0.4 0\nv 0.4 0.4 0\nv -0.4 0.4 0\n"
          "v -0.4 -0.4 0.8\nv 0.4 -0.4 0.8\nv 0.4 0.4 0.8\nv -0.4 0.4 0.8\nvt 0 0\nvt 1 1\n"
          "usemtl m\nf 1/1 3/2 2/1\nf 1/1 4/2 3/2\nf 5/1 6/2 7/1\nf 5/1 7/1 8/2\nf 1/1 2/2 6/1\n"
          "f 1/1 6/1 5/2\nf 2/1 3/2 7/1\nf 2/1 7/1 6/2\nf 3/1 4/2 8/1\nf 3/1 8/1 7/2\n"
          "f 4/1 1/2 5/1\nf 4/1 5/1 8/2\n");
    write("s.yaml", QByteArray("robot: ") + GLISSADE_SOURCE_DIR +
                        "/resources/robots/hrp2c/hrp2c.yaml\nenvironment:\n  - {name: crate, "
                        "mesh: crate.obj, pose: {xyz: [1.5, 0, 0]}}\nstart: {base: [0, 0, 0]}\n"
                        "goal: {base: [0.5, 0, 0]}\n");
    QVERIFY(w_->openScene(dir.filePath("s.yaml")));
    QTRY_VERIFY(w_->logText().contains("warning: " + dir.filePath("crate_texture.jpg") +
                                       ": cannot read as an image"));
    // The crate is drawn in its material's green where the camera projects it.
    const QImage im = w_->viewport().grabFramebuffer();
    const QColor c = im.pixelColor(pixelOf(*w_, {1.5, -0.2, 0.4}));
    QVERIFY2(c.green() > c.red() + 40 && c.green() > c.blue() + 40,
             qPrintable(QString("crate pixel %1").arg(c.name())));
  }

  void goalIsSetByDraggingOnTheFloor() {
    open("cluttered");
    w_->setTool(MainWindow::Tool::kGoal);
    const int steps = w_->document().undoStack()->count();
    const Eigen::Vector3d at(0.8, 0.3, 0);
    drag(pixelOf(*w_, at), pixelOf(*w_, at + Eigen::Vector3d(0, 0.5, 0)));  // facing +y
    const scene::Goal& g = w_->document().scene().goal;
    QCOMPARE(static_cast<int>(g.kind), static_cast<int>(scene::Goal::Kind::kBase));
    QVERIFY(std::abs(g.base.x - 0.8) < 0.01 && std::abs(g.base.y - 0.3) < 0.01);
    QVERIFY(std::abs(g.base.yaw - M_PI / 2) < 0.03);
    QCOMPARE(w_->document().undoStack()->count(), steps + 1);  // one drag, one step
  }

  void handTargetIsPlacedOnASurface() {
    open("apartment");
    w_->setTool(MainWindow::Tool::kHand);
    const Eigen::Vector3d table(1.8, 0.95, 0.75);  // on the table, beside the cup
    const QPoint px = pixelOf(*w_, table);
    const auto hit = w_->viewport().pickAt(px);
    QVERIFY(hit && hit->pick >= 0);
    QTest::mouseClick(&w_->viewport(), Qt::LeftButton, {}, px);
    const scene::Goal& g = w_->document().scene().goal;
    QCOMPARE(static_cast<int>(g.kind), static_cast<int>(scene::Goal::Kind::kHand));
    // Off the table's top by how far the hand reaches from its point, and the bar says so.
    const double off = glissade::planning::handExtent(
        *w_->document().scene().robot, w_->document().scene().robot->handIndex(g.hand));
    QVERIFY(off > 0.03 && off < 0.3);
    QVERIFY((g.position - (hit->point + off * hit->normal)).norm() < 1e-9);
    QVERIFY(std::abs(hit->normal.z() - 1) < 1e-6);  // the table's top
    QVERIFY2(w_->statusText().contains("off 'table'"), qPrintable(w_->statusText()));
    // Pressing on the target drags it in the plane through it that faces the camera.
    const Eigen::Vector3d p0 = g.position;
    const QPoint ball = pixelOf(*w_, p0);
    const auto on = w_->viewport().pickAt(ball);
    QVERIFY(on && on->pick == render::kPickHandTarget);
    w_->setTool(MainWindow::Tool::kHand);  // the click's tool went back to Select
    drag(ball, ball + QPoint(0, -40));
    const Eigen::Vector3d moved = w_->document().scene().goal.position - p0;
    QVERIFY(moved.norm() > 0.1);
    const Eigen::Vector3d view = (w_->viewport().camera().eye - p0).normalized();
    QVERIFY(std::abs(moved.dot(view)) < 0.01 * moved.norm());  // up to the pixel rounding
    QVERIFY(moved.z() > 0);                                    // up the screen
  }

  void plansScrubsAndTheRobotMoves() {
    open("chairs");
    w_->setTool(MainWindow::Tool::kGoal);
    const Eigen::Vector3d at(-0.5, 0, 0);  // before the chairs: a quick plan
    drag(pixelOf(*w_, at), pixelOf(*w_, at + Eigen::Vector3d(0.5, 0, 0)));
    QVERIFY(planAndWait());
    QCOMPARE(static_cast<int>(w_->source()), static_cast<int>(MainWindow::Source::kWalk));
    const auto& walk = w_->outcome()->walk->trajectory;
    QVERIFY(w_->timeline()->duration() > 1);
    w_->timeline()->setTime(0);
    const QImage start = w_->viewport().grabFramebuffer();
    w_->timeline()->setTime(0.5 * w_->timeline()->duration());
    const QImage mid = w_->viewport().grabFramebuffer();
    const Eigen::VectorXd& q0 = walk.samples.front().q;
    const Eigen::VectorXd& qm = walk.samples[walk.samples.size() / 2].q;
    QVERIFY((qm.head<2>() - q0.head<2>()).norm() > 0.2);
    // Where the waist is half-way the robot is drawn now and was not at the start.
    const QPoint waist = pixelOf(*w_, qm.head<3>());
    const auto hit = w_->viewport().pickAt(waist);
    QVERIFY(hit && hit->pick == render::kPickRobot);
    QVERIFY(colorDistance(start.pixelColor(waist), mid.pixelColor(waist)) > 30);
    QVERIFY(std::abs(w_->plot(0)->cursorTime() -
                     (walk.samples.front().t + 0.5 * w_->timeline()->duration())) < 1e-9);
    // Frame steps move by a thirtieth of a second.
    const double t = w_->timeline()->time();
    w_->timeline()->stepFrames(3);
    QVERIFY(std::abs(w_->timeline()->time() - (t + 0.1)) < 1e-9);
    // and so does the Right key over the viewport; Space plays.
    w_->activateWindow();
    QVERIFY(QTest::qWaitForWindowActive(w_.get()));
    w_->viewport().setFocus();
    QTest::keyClick(&w_->viewport(), Qt::Key_Right);
    QVERIFY(std::abs(w_->timeline()->time() - (t + 0.1 + 1.0 / 30)) < 1e-9);
    QTest::keyClick(&w_->viewport(), Qt::Key_Space);
    QVERIFY(w_->timeline()->playing());
    w_->timeline()->pause();
    // Plan > Simulate: MuJoCo replays the walk off the GUI thread; the simulated robot is drawn
    // translucent orange over the planned one (it shows where it is in front of it: within a
    // millimetre here, half its surface) and its measured CoP joins the plots.
    w_->timeline()->setTime(0.5 * w_->timeline()->duration());
    const QImage plain = w_->viewport().grabFramebuffer();
    QSignalSpy simulated(w_.get(), &MainWindow::simulationFinished);
    w_->simulate();
    QVERIFY(w_->simulating());
    QVERIFY(simulated.wait(600000));
    QVERIFY(simulated.takeFirst().at(0).toBool());
    QVERIFY(w_->simulation() && !w_->simulation()->result.fell);
    QVERIFY(w_->logText().contains("simulation: stayed up"));
    const QImage tinted = w_->viewport().grabFramebuffer();
    int orange = 0;
    for (int y = 0; y < plain.height(); ++y)
      for (int x = 0; x < plain.width(); ++x) {
        const QColor a = plain.pixelColor(x, y), b = tinted.pixelColor(x, y);
        orange += b.red() - b.blue() > a.red() - a.blue() + 20;
      }
    QVERIFY(orange > 500);  // where the simulated body is in front of the planned one
    QCOMPARE(tinted.pixelColor(2, 2), plain.pixelColor(2, 2));
    bool cop = false;
    for (const auto& item : w_->plot(1)->legend()) cop |= item.name.contains("measured CoP");
    QVERIFY(cop);
    QTemporaryDir dir;
    QVERIFY(w_->exportWalkCsv(dir.filePath("walk.csv")));
    QVERIFY(w_->exportReport(dir.filePath("report.json")));
    QVERIFY(w_->exportScreenshot(dir.filePath("shot.png")));
    QVERIFY(QFile::exists(dir.filePath("walk_footsteps.csv")));
    QCOMPARE(QImage(dir.filePath("shot.png")).size(), w_->viewport().size());
    // The video is written on a worker thread, under a temporary name until complete.
    const QString video = dir.filePath("walk.mp4");
    QVERIFY(w_->exportVideo(video));
    QTRY_VERIFY_WITH_TIMEOUT(w_->logText().contains("wrote " + video), 240000);
    QFile mp4(video);
    QVERIFY(mp4.open(QIODevice::ReadOnly));
    QVERIFY(mp4.read(12).mid(4, 4) == "ftyp");
    QVERIFY(!QFile::exists(video + ".part.mp4"));
  }

  // The new user, on each scene: open, move an obstacle with the gizmo, set a goal on
  // the floor, plan, watch the walk with its overlays and plots, export.
  void newUserSessionOnEachScene_data() {
    QTest::addColumn<QString>("name");
    QTest::addColumn<QString>("object");
    QTest::addColumn<int>("axis");
    QTest::addColumn<double>("gx");
    QTest::addColumn<double>("gy");
#ifndef GLISSADE_SANITIZED  // sanitized, one scene: ten times slower, the same checks
    QTest::newRow("chairs") << "chairs"
                            << "chairs" << 0 << 1.2 << 0.0;
    QTest::newRow("cluttered") << "cluttered"
                               << "wall_left" << 1 << 2.0 << 0.0;
#endif
    QTest::newRow("apartment") << "apartment"
                               << "sofa" << 1 << 1.0 << -1.0;
  }
  void newUserSessionOnEachScene() {
    QFETCH(QString, name);
    QFETCH(QString, object);
    QFETCH(int, axis);
    QFETCH(double, gx);
    QFETCH(double, gy);
    open(name.toUtf8().constData());
    const auto& objects = w_->document().scene().objects;
    const int i = static_cast<int>(
        std::find_if(objects.begin(), objects.end(),
                     [&](const scene::ObjectSpec& o) { return o.name == object.toStdString(); }) -
        objects.begin());
    QVERIFY(i < static_cast<int>(objects.size()));
    w_->setTool(MainWindow::Tool::kSelect);
    w_->selectObject(i);
    const auto g = w_->gizmo();
    QVERIFY(g.has_value());
    const Eigen::Vector3d dir = Eigen::Vector3d::Unit(axis);
    const Eigen::Vector3d before = objects[i].pose.translation();
    const Eigen::Vector3d handle = g->centre + 0.8 * g->size * dir;
    // 20 cm outward (to within the pixels' rounding)
    drag(pixelOf(*w_, handle), pixelOf(*w_, handle + 0.2 * dir));
    QVERIFY(std::abs((objects[i].pose.translation() - before).dot(dir) - 0.2) < 0.02);

    w_->setTool(MainWindow::Tool::kGoal);
    const Eigen::Vector3d goal(gx, gy, 0);
    drag(pixelOf(*w_, goal), pixelOf(*w_, goal + Eigen::Vector3d(0.5, 0, 0)));
    QVERIFY(std::abs(w_->document().scene().goal.base.x - gx) < 0.01);
    QVERIFY(std::abs(w_->document().scene().goal.base.yaw) < 0.03);
    QVERIFY(planAndWait());

    // Play a second: the time runs, the plots have their curves and cursor.
    w_->timeline()->play();
    QTest::qWait(1000);
    w_->timeline()->pause();
    QVERIFY(w_->timeline()->time() > 0.3);
    QVERIFY(w_->plot(0)->hasSeries() && w_->plot(1)->hasSeries());
    // Overlays come off and on.
    w_->timeline()->setTime(0.5 * w_->timeline()->duration());
    const QImage with = w_->viewport().grabFramebuffer();
    w_->overlays() = render::Overlays{false, false, false, false, false, false, false};
    w_->refreshView();
    const QImage without = w_->viewport().grabFramebuffer();
    QVERIFY(with != without);
    QTemporaryDir out;
    QVERIFY(w_->exportWalkCsv(out.filePath("walk.csv")));
    QVERIFY(w_->exportReport(out.filePath("report.json")));
    QFile report(out.filePath("report.json"));
    QVERIFY(report.open(QIODevice::ReadOnly));
    QVERIFY(report.readAll().contains("\"solved\""));
  }

  void goalInCollisionNamesThePairAndCancelStops() {
    open("chairs");
    scene::Scene s = w_->document().scene();
    glissade::gui::SceneState st = w_->document().state();
    st.planner.bounds_hi.y() = 1.0;   // the chair stands outside the scene's bounds
    st.goal.base = {0.0, 0.55, 0.0};  // inside the left chair
    w_->document().edit(st, "goal in a chair");
    QVERIFY(!planAndWait());
    QVERIFY(w_->logText().contains("invalid_goal"));
    QVERIFY(w_->logText().contains("chairs/"));  // names the chair's link
    // The default goal takes a while: cancel it.
    w_->document().undoStack()->undo();
    QSignalSpy done(w_.get(), &MainWindow::planFinished);
    w_->plan();
    QVERIFY(w_->planning());
    // Cancelled while it runs, by events, not after a time: under TSan the window's own thread
    // may get no turn for many seconds while both cores plan.
    QTRY_VERIFY(w_->logText().contains("planning chairs"));
    w_->cancelPlan();
    QVERIFY(done.wait(30000));
    QVERIFY(!done.takeFirst().at(0).toBool());
    QVERIFY(w_->logText().contains("cancelled"));
  }

  void gizmoEditsUndoAndRedo() {
    open("cluttered");
    w_->setTool(MainWindow::Tool::kSelect);
    const int n = static_cast<int>(w_->document().scene().objects.size());
    w_->addPrimitive(glissade::model::Geometry::Shape::Box);
    QCOMPARE(static_cast<int>(w_->document().scene().objects.size()), n + 1);
    // Click elsewhere deselects, a click on the box selects it.
    const Eigen::Vector3d centre = w_->document().scene().objects[n].pose.translation();
    w_->selectObject(-1);
    QTest::mouseClick(&w_->viewport(), Qt::LeftButton, {}, pixelOf(*w_, centre));
    QCOMPARE(w_->selectedObject(), n);
    const auto g = w_->gizmo();
    QVERIFY(g.has_value());
    const Eigen::Vector3d on_x = g->centre + 0.7 * g->size * Eigen::Vector3d::UnitX();
    drag(pixelOf(*w_, on_x), pixelOf(*w_, on_x + Eigen::Vector3d(0.4, 0, 0)));
    const double x1 = w_->document().scene().objects[n].pose.translation().x();
    QVERIFY(std::abs(x1 - (centre.x() + 0.4)) < 0.01);
    // The property panel's spin boxes follow the drag, and edit too.
    auto* x_spin = w_->findChild<QDoubleSpinBox*>("x (m)");
    auto* yaw_spin = w_->findChild<QDoubleSpinBox*>("yaw (deg)");
    QVERIFY(x_spin && yaw_spin);
    QVERIFY(std::abs(x_spin->value() - x1) < 1e-3);
    yaw_spin->setValue(30);
    const Eigen::Matrix3d r = w_->document().scene().objects[n].pose.linear();
    QVERIFY(std::abs(std::atan2(r(1, 0), r(0, 0)) - M_PI / 6) < 1e-9);
    QVERIFY(std::abs(w_->document().scene().objects[n].pose.translation().x() - x1) < 1e-12);
    w_->document().undoStack()->undo();  // the turn
    QVERIFY(std::abs(yaw_spin->value()) < 1e-9);
    QCOMPARE(w_->document().scene().obstacles.back().pose.translation().x(), x1);
    QUndoStack* undo = w_->document().undoStack();
    undo->undo();
    QCOMPARE(w_->document().scene().objects[n].pose.translation().x(), centre.x());
    undo->redo();
    QCOMPARE(w_->document().scene().objects[n].pose.translation().x(), x1);
    w_->duplicateSelected();
    QCOMPARE(static_cast<int>(w_->document().scene().objects.size()), n + 2);
    w_->deleteSelected();
    w_->deleteSelected();  // nothing selected any more: no change
    QCOMPARE(static_cast<int>(w_->document().scene().objects.size()), n + 1);
    undo->undo();  // the delete
    undo->undo();  // the duplicate
    undo->undo();  // the move
    undo->undo();  // the add
    QCOMPARE(static_cast<int>(w_->document().scene().objects.size()), n);
    QVERIFY(!w_->document().modified());
  }

  void savesAndReloadsTheSameScene() {
    open("apartment");
    glissade::gui::SceneState st = w_->document().state();
    st.objects[5].pose.translation().y() -= 0.2;  // the table
    w_->document().edit(st, "move table");
    QVERIFY(w_->document().modified());
    QTemporaryDir dir;
    const QString file = dir.filePath("apartment.yaml");
    QVERIFY(w_->saveScene(file));
    QVERIFY(!w_->document().modified());
    const scene::Scene saved = w_->document().scene();
    QVERIFY(w_->openScene(file));
    const scene::Scene& back = w_->document().scene();
    QCOMPARE(scene::sceneYaml(back, file.toStdString()),
             scene::sceneYaml(saved, file.toStdString()));
    QCOMPARE(back.obstacles.size(), saved.obstacles.size());
    for (size_t i = 0; i < back.obstacles.size(); ++i)
      QVERIFY(back.obstacles[i].pose.isApprox(saved.obstacles[i].pose, 1e-12));
    QVERIFY(std::abs(back.objects[5].pose.translation().y() - 0.6) < 1e-12);
    QVERIFY(!QFile::exists(file + ".tmp"));
  }

  void robotProfileIsOpenedUndoablyOrNamed() {
    open("apartment");
    const auto before = w_->document().scene().robot;
    QVERIFY(!w_->openRobotProfile(QString(GLISSADE_SOURCE_DIR) + "/scenes/apartment.yaml"));
    QVERIFY(w_->logText().contains("apartment.yaml"));
    QVERIFY(!w_->document().modified());
    const QString profile = QString(GLISSADE_SOURCE_DIR) + "/resources/robots/hrp2c/hrp2c.yaml";
    glissade::gui::SceneState st = w_->document().state();
    st.walk.step_x = Eigen::Vector2d(-0.05, 0.05);  // the previous robot's short steps
    w_->document().edit(st, "test: short steps");
    QVERIFY(w_->openRobotProfile(profile));
    QVERIFY(w_->document().modified());
    // The new robot walks with its own gait.
    QVERIFY(w_->document().state().walk.step_x == w_->document().scene().robot->gait.step_x);
    QCOMPARE(w_->document().scene().robot_profile,
             std::string("../resources/robots/hrp2c/hrp2c.yaml"));
    QVERIFY(w_->document().scene().robot != before);  // loaded afresh
    w_->document().undoStack()->undo();
    w_->document().undoStack()->undo();
    QVERIFY(w_->document().scene().robot == before);
  }

  void unsavedChangesAskBeforeClosing() {
    open("cluttered");
    w_->addPrimitive(glissade::model::Geometry::Shape::Cylinder);
    QVERIFY(w_->document().modified());
    QVERIFY(w_->windowTitle().contains("*"));
    w_->setInteractive(true);
    int asked = 0;
    w_->ask_unsaved = [&] {
      ++asked;
      return asked == 1 ? QMessageBox::Cancel : QMessageBox::Discard;
    };
    QVERIFY(!w_->close());  // cancelled: the window and the edit stay
    QVERIFY(w_->isVisible());
    QVERIFY(w_->document().modified());
    QVERIFY(w_->close());  // discarded
    QCOMPARE(asked, 2);
  }

  void screenshotCommandGrabsTheWindow() {
    QTemporaryDir dir;
    const QString png = dir.filePath("window.png");
    QProcess p;
    p.start(GLISSADE_APP, {"--screenshot", png, scenePath("cluttered")});
    QVERIFY(p.waitForFinished(120000));
    QCOMPARE(p.exitCode(), 0);
    const QImage im(png);
    QCOMPARE(im.size(), QSize(1280, 800));
    QVERIFY(nonBackground(im) > 1000);
    p.start(GLISSADE_APP, {"--screenshot", png, dir.filePath("missing.yaml")});
    QVERIFY(p.waitForFinished(60000));
    QCOMPARE(p.exitCode(), 1);
    QVERIFY(p.readAllStandardOutput().contains("missing.yaml"));
  }
};

QTEST_MAIN(MainWindowTest)
#include "main_window_test.moc"
