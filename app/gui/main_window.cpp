// The main window's layout, menus and view; files, edits, planning and exports are in
// main_window_actions.cpp.
#include "app/gui/main_window.h"

#include <QActionGroup>
#include <QApplication>
#include <QCloseEvent>
#include <QComboBox>
#include <QDateTime>
#include <QDockWidget>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QFileDialog>
#include <QKeySequence>
#include <QLabel>
#include <QMenuBar>
#include <QMimeData>
#include <QPlainTextEdit>
#include <QPointer>
#include <QProgressBar>
#include <QSettings>
#include <QStatusBar>
#include <QTimer>
#include <QToolBar>
#include <QVBoxLayout>
#include <iostream>

#include "app/gui/scene_panel.h"
#include "render/image.h"
#include "render/picking.h"
#include "render/scene_draw.h"
#include "widgets/timeline.h"
#include "widgets/viewport.h"
#include "widgets/walk_plot.h"

namespace glissade::gui {

MainWindow::MainWindow(QWidget* parent) : QMainWindow(parent) {
  setWindowTitle("Glissade");
  auto* central = new QWidget;
  auto* column = new QVBoxLayout(central);
  column->setContentsMargins(0, 0, 0, 0);
  column->setSpacing(0);
  viewport_ = new widgets::Viewport;
  QSurfaceFormat format;
  format.setVersion(3, 3);
  format.setProfile(QSurfaceFormat::CoreProfile);
  format.setDepthBufferSize(24);
  viewport_->setFormat(format);
  viewport_->setTool(&select_tool_);
  timeline_ = new widgets::Timeline;
  column->addWidget(viewport_, 1);
  column->addWidget(timeline_);
  setCentralWidget(central);
  timeline_->sourceBox()->addItems({"Start", "Sliding path", "Walk"});
  connect(timeline_->sourceBox(), &QComboBox::activated, this,
          [this](int i) { setSource(static_cast<Source>(i)); });
  connect(timeline_, &widgets::Timeline::timeChanged, this, &MainWindow::timeChanged);
  // A failed plan says why over the view, where it draws what failed.
  banner_ = new QLabel(viewport_);
  banner_->setObjectName("failure banner");
  banner_->setWordWrap(true);
  banner_->setStyleSheet(
      "QLabel { background: rgba(255, 236, 232, 235); color: #8a1000; "
      "border: 1px solid #c03020; padding: 4px; }");
  banner_->hide();
  // The view frames the scene until the user moves the camera.
  connect(viewport_, &widgets::Viewport::resized, this, [this] {
    if (!viewport_->cameraMoved()) fitView();
    showFailure(std::move(failure_));  // placed again at the new width
  });

  status_ = new QLabel("Open a scene (File > Open).");
  fps_ = new QLabel;
  progress_ = new QProgressBar;
  progress_->setRange(0, 0);
  progress_->setMaximumWidth(160);
  progress_->hide();
  statusBar()->addWidget(status_, 1);
  statusBar()->addPermanentWidget(progress_);
  statusBar()->addPermanentWidget(fps_);

  buildDocks();
  buildMenus();

  connect(&doc_, &SceneDocument::changed, this, &MainWindow::sceneChanged);
  connect(&doc_, &SceneDocument::fileChanged, this, &MainWindow::updateTitle);
  connect(doc_.undoStack(), &QUndoStack::cleanChanged, this, &MainWindow::updateTitle);
  connect(&runner_, &PlanRunner::finished, this, &MainWindow::planDone);
  live_timer_.setSingleShot(true);
  live_timer_.setInterval(30);  // a drag's moves in between come as one edit
  connect(&live_timer_, &QTimer::timeout, this, &MainWindow::replanLive);
  connect(&runner_, &PlanRunner::progress, this,
          [this](int stage, long samples, int cuts, double seconds) {
            status_->setText(stage == 1 ? QString("Stage 1 (sliding path): %L1 samples, %2 s")
                                              .arg(samples)
                                              .arg(seconds, 0, 'f', 1)
                                        : QString("Stage 2 (walk): %L1 samples, %2 cuts, %3 s")
                                              .arg(samples)
                                              .arg(cuts)
                                              .arg(seconds, 0, 'f', 1));
          });
  connect(&sim_runner_, &SimRunner::finished, this, &MainWindow::simulationDone);
  connect(&sim_runner_, &SimRunner::progress, this, [this](double share) {
    if (sim_runner_.running())  // a report queued before the end does not outlive the verdict
      status_->setText(QString("Simulating: %1 %").arg(100 * share, 0, 'f', 0));
  });
  auto* fps_timer = new QTimer(this);
  connect(fps_timer, &QTimer::timeout, this, [this] {
    const widgets::FrameStats f = viewport_->frameStats();
    if (f.frames < 2) return;
    fps_->setText(QString("%1 fps (%2 ms a frame)")
                      .arg(f.fps(), 0, 'f', 0)
                      .arg(f.median_interval_ms, 0, 'f', 1));
    if (frame_log_ && timeline_->playing())
      log(QString("frames: %1 fps (median interval %2 ms, paint %3 ms) at %4x%5, %6 draws, %7 "
                  "triangles, %8 culled")
              .arg(f.fps(), 0, 'f', 1)
              .arg(f.median_interval_ms, 0, 'f', 1)
              .arg(f.median_paint_ms, 0, 'f', 1)
              .arg(viewport_->width())
              .arg(viewport_->height())
              .arg(f.last.draws)
              .arg(f.last.triangles)
              .arg(f.last.culled));
  });
  fps_timer->start(1000);
  resize(1280, 800);
  setAcceptDrops(true);
  // render/ warns (a texture it cannot read) from whichever thread builds a draw list.
  QPointer<MainWindow> self(this);
  render::setWarningHandler([self](const std::string& m) {
    const QString line = "warning: " + QString::fromStdString(m);
    QMetaObject::invokeMethod(
        qApp,
        [self, line] {
          if (self) self->log(line);
        },
        Qt::QueuedConnection);
  });
  updateTitle();
  refreshView();
}

MainWindow::~MainWindow() {
  render::setWarningHandler(nullptr);
}

void MainWindow::buildMenus() {
  buildFileMenu();
  buildEditMenu();
  std::vector<QAction*> view_keys;  // single keys for the view and the timeline
  QMenu* overlays = buildViewMenu(view_keys);
  buildPlanMenu(view_keys, overlays);
  addTimelineKeys(view_keys);
  // Over the viewport and the timeline only: the tree and the spin boxes keep their keys.
  // The tools' and the views' single keys too: typed in a spin box, they are the box's.
  for (QAction* a : view_keys) {
    a->setShortcutContext(Qt::WidgetWithChildrenShortcut);
    centralWidget()->addAction(a);
  }
  buildHelpMenu();
}

void MainWindow::buildFileMenu() {
  QMenu* file = menuBar()->addMenu("&File");
  file->addAction("&Open...", QKeySequence::Open, this, [this] {
    if (!maybeSave()) return;
    const QString f =
        QFileDialog::getOpenFileName(this, "Open scene", lastFolder(), "Scenes (*.yaml *.yml)");
    if (f.isEmpty()) return;
    rememberFolder(f);
    openScene(f);
  });
  recent_menu_ = file->addMenu("Open &Recent");
  connect(recent_menu_, &QMenu::aboutToShow, this, [this] {
    recent_menu_->clear();
    for (const QString& f : QSettings().value("recentFiles").toStringList())
      recent_menu_->addAction(f, this, [this, f] {
        if (maybeSave()) openScene(f);
      });
  });
  file->addAction("&Save", QKeySequence::Save, this, [this] {
    if (doc_.isOpen()) saveScene(doc_.file());
  });
  // Spelled out: QKeySequence::SaveAs is empty on some desktops.
  file->addAction("Save &As...", QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_S), this, [this] {
    const QString f =
        QFileDialog::getSaveFileName(this, "Save scene as", doc_.file(), "Scenes (*.yaml)");
    if (f.isEmpty()) return;
    rememberFolder(f);
    saveScene(QFileInfo(f).suffix().isEmpty() ? f + ".yaml" : f);
  });
  file->addAction("Open Robot &Profile...", this, [this] {
    const QString f =
        QFileDialog::getOpenFileName(this, "Open robot profile", lastFolder(), "Profiles (*.yaml)");
    if (!f.isEmpty()) openRobotProfile(f);
  });
  file->addSeparator();
  QMenu* exp = file->addMenu("&Export");
  // Each export starts where the user last saved, and a name typed without its extension gets it.
  auto exportAction = [&](const QString& name, const QString& suffix, auto fn) {
    QAction* a = exp->addAction(name, this, [this, name, suffix, fn] {
      QString f = QFileDialog::getSaveFileName(this, name, lastFolder(),
                                               suffix.toUpper() + " (*." + suffix + ")");
      if (f.isEmpty()) return;
      if (QFileInfo(f).suffix().isEmpty()) f += "." + suffix;
      rememberFolder(f);
      (this->*fn)(f);
    });
    a->setObjectName("export " + name);
    return a;
  };
  export_walk_ = exportAction("Walk CSV...", "csv", &MainWindow::exportWalkCsv);
  export_report_ = exportAction("Report JSON...", "json", &MainWindow::exportReport);
  exportAction("Screenshot...", "png", &MainWindow::exportScreenshot);
  export_video_ = exportAction("Video...", "mp4", &MainWindow::exportVideo);
  updateExports();
  file->addSeparator();
  file->addAction("&Quit", QKeySequence::Quit, this, &QWidget::close);
}

void MainWindow::buildEditMenu() {
  QMenu* edit = menuBar()->addMenu("&Edit");
  QAction* undo = doc_.undoStack()->createUndoAction(this, "&Undo");
  undo->setShortcut(QKeySequence::Undo);
  QAction* redo = doc_.undoStack()->createRedoAction(this, "&Redo");
  redo->setShortcut(QKeySequence::Redo);
  edit->addActions({undo, redo});
  edit->addSeparator();
  edit->addAction("Add &Box", this, [this] { addPrimitive(model::Geometry::Shape::Box); });
  edit->addAction("Add &Cylinder", this,
                  [this] { addPrimitive(model::Geometry::Shape::Cylinder); });
  edit->addAction("Add &Mesh...", this, [this] {
    const QString f = QFileDialog::getOpenFileName(this, "Add mesh", lastFolder(),
                                                   "Meshes (*.obj *.stl *.dae *.ply *.gltf *.glb)");
    if (!f.isEmpty()) addMesh(f);
  });
  edit->addAction("&Duplicate", QKeySequence(Qt::CTRL | Qt::Key_D), this,
                  &MainWindow::duplicateSelected);
  edit->addAction("De&lete", QKeySequence::Delete, this, &MainWindow::deleteSelected);
}

void MainWindow::buildPlanMenu(std::vector<QAction*>& view_keys, QMenu* overlays) {
  QToolBar* bar = addToolBar("Main");
  bar->setObjectName("Main");
  QMenu* planm = menuBar()->addMenu("&Plan");
  tools_ = new QActionGroup(this);
  struct ToolEntry {
    const char* name;
    Tool tool;
    const char* tip;
    Qt::Key key;
  };
  for (const ToolEntry& t :
       {ToolEntry{"Select", Tool::kSelect, "Select and move objects (drag the gizmo)", Qt::Key_S},
        {"Set Start", Tool::kStart,
         "Press on the floor for the start, drag for its heading (Shift: keep the tool)",
         Qt::Key_T},
        {"Set Goal", Tool::kGoal,
         "Press on the floor for the goal, drag for its heading (Shift: keep the tool)", Qt::Key_G},
        {"Hand Target", Tool::kHand,
         "Click a surface for the hand target; drag it in 3D (Shift: keep the tool)", Qt::Key_H}}) {
    QAction* a = tools_->addAction(t.name);
    a->setShortcut(t.key);
    view_keys.push_back(a);
    a->setCheckable(true);
    a->setChecked(t.tool == Tool::kSelect);
    a->setToolTip(t.tip);
    a->setObjectName(QString("tool ") + t.name);
    connect(a, &QAction::triggered, this, [this, tool = t.tool] { setTool(tool); });
    planm->addAction(a);
    bar->addAction(a);
  }
  planm->addSeparator();
  bar->addSeparator();
  plan_action_ =
      planm->addAction("&Plan", QKeySequence(Qt::CTRL | Qt::Key_R), this, &MainWindow::plan);
  cancel_action_ =
      planm->addAction("&Cancel", QKeySequence(Qt::Key_Escape), this, &MainWindow::cancelPlan);
  cancel_action_->setEnabled(false);
  simulate_action_ = planm->addAction("Si&mulate", QKeySequence(Qt::CTRL | Qt::Key_M), this,
                                      &MainWindow::simulate);
  live_action_ = planm->addAction("&Live");
  live_action_->setObjectName("plan Live");
  live_action_->setCheckable(true);
  live_action_->setChecked(QSettings().value("plan/live", true).toBool());
  live_action_->setToolTip(
      "Live: once a plan is on screen, every edit replans it, repairing what the edit broke");
  connect(live_action_, &QAction::toggled, this,
          [](bool on) { QSettings().setValue("plan/live", on); });
  bar->addActions({plan_action_, cancel_action_, live_action_});
  bar->addSeparator();
  bar->addActions(overlays->actions());
}

void MainWindow::addTimelineKeys(std::vector<QAction*>& view_keys) {
  auto* play = new QAction("Play/Pause", this);
  play->setShortcut(Qt::Key_Space);
  connect(play, &QAction::triggered, timeline_, &widgets::Timeline::togglePlay);
  auto* back = new QAction("Frame Back", this);
  back->setShortcut(Qt::Key_Left);
  connect(back, &QAction::triggered, timeline_, [this] { timeline_->stepFrames(-1); });
  auto* forward = new QAction("Frame Forward", this);
  forward->setShortcut(Qt::Key_Right);
  connect(forward, &QAction::triggered, timeline_, [this] { timeline_->stepFrames(1); });
  auto* home = new QAction("To the Start", this);
  home->setShortcut(Qt::Key_Home);
  connect(home, &QAction::triggered, timeline_, [this] { timeline_->setTime(0); });
  auto* end = new QAction("To the End", this);
  end->setShortcut(Qt::Key_End);
  connect(end, &QAction::triggered, timeline_,
          [this] { timeline_->setTime(timeline_->duration()); });
  for (QAction* a : {play, back, forward, home, end}) view_keys.push_back(a);
}

void MainWindow::buildHelpMenu() {
  QMenu* help = menuBar()->addMenu("&Help");
  help->addAction("&Keyboard Shortcuts", QKeySequence::HelpContents, this, [this] {
    auto* box = new QMessageBox(QMessageBox::Information, "Keyboard shortcuts", shortcutsText(),
                                QMessageBox::Ok, this);
    box->setAttribute(Qt::WA_DeleteOnClose);
    box->open();
  });
  // A menu closed with Esc leaves the menu bar holding the keys, and Space would open the menu
  // again: give them back to the view.
  for (QAction* a : menuBar()->actions())
    if (QMenu* m = a->menu())
      connect(m, &QMenu::aboutToHide, this, [this] {
        QTimer::singleShot(0, this, [this] {
          if (menuBar()->hasFocus()) viewport_->setFocus();
        });
      });
}

QString MainWindow::shortcutsText() const {
  QStringList lines;
  for (const QAction* a : findChildren<QAction*>()) {
    if (a->shortcut().isEmpty() || a->text().isEmpty()) continue;
    const QString line = a->shortcut().toString(QKeySequence::NativeText) + "\t" +
                         QString(a->text()).remove('&').remove("...");
    if (!lines.contains(line)) lines << line;
  }
  lines.sort();
  return lines.join("\n");
}

void MainWindow::setFrameLog(bool on) {
  frame_log_action_->setChecked(on);
}

void MainWindow::setTool(Tool t) {
  tool_ = t;
  widgets::ViewportTool* tools[] = {&select_tool_, &start_tool_, &goal_tool_, &hand_tool_};
  viewport_->setTool(tools[static_cast<int>(t)]);
  tools_->actions()[static_cast<int>(t)]->setChecked(true);
  refreshView();
}

QString MainWindow::statusText() const {
  return status_->text();
}

QString MainWindow::lastFolder() const {
  const QString f = QSettings().value("lastFolder").toString();
  return !f.isEmpty() ? f : doc_.isOpen() ? QFileInfo(doc_.file()).absolutePath() : QString();
}

void MainWindow::rememberFolder(const QString& file) {
  QSettings().setValue("lastFolder", QFileInfo(file).absolutePath());
}

void MainWindow::updateExports() {
  if (!export_walk_) return;
  const bool walk = outcome_ && outcome_->ok();
  export_walk_->setEnabled(walk);
  export_video_->setEnabled(walk);
  export_report_->setEnabled(!last_report_.is_null());
}

void MainWindow::toolUsed(Qt::KeyboardModifiers modifiers) {
  if (!(modifiers & Qt::ShiftModifier)) setTool(Tool::kSelect);
}

void MainWindow::selectObject(int index) {
  selected_ = index;
  panel_->showObject(index);
  refreshView();
}

std::optional<render::Gizmo> MainWindow::gizmo() const {
  if (tool_ != Tool::kSelect || selected_ < 0) return std::nullopt;
  const Eigen::AlignedBox3d box = render::pickBounds(viewport_->drawList(), selected_);
  if (box.isEmpty()) return std::nullopt;
  return render::gizmoFor(box);
}

void MainWindow::setActiveHandle(render::GizmoHandle h) {
  active_handle_ = h;
  refreshView();
}

Eigen::VectorXd MainWindow::currentConfiguration() const {
  const double t = timeline_->time();
  if (outcome_ && source_ == Source::kWalk && outcome_->ok()) {
    const walk::WalkTrajectory& w = outcome_->walk->trajectory;
    return w.samples[render::sampleAt(w, w.samples.front().t + t)].q;
  }
  if (outcome_ && source_ == Source::kPath && outcome_->slidingOk())
    return outcome_->sliding.path.at(*doc_.scene().robot, t);
  return doc_.scene().start_configuration;
}

void MainWindow::refreshView() {
  try {
    drawScene();
    draw_error_.clear();
  } catch (const std::exception& e) {
    // Reported once, not at every frame of a playback.
    const QString what = QString::fromStdString(e.what());
    if (what != draw_error_) reportError("cannot draw the scene: " + what);
    draw_error_ = what;
  }
}

void MainWindow::drawScene() {
  if (!doc_.isOpen()) {
    viewport_->setDrawList({});
    return;
  }
  render::SceneContent content;
  content.stale = stale_;
  content.object_alpha = objectAlpha();
  content.failed_q = failure_.q ? &*failure_.q : nullptr;
  content.failed_obstacles = failure_.obstacles;
  if (outcome_ && outcome_->slidingOk()) content.path = &outcome_->sliding.path;
  if (outcome_ && outcome_->ok() && source_ == Source::kWalk) {
    content.walk = &outcome_->walk->trajectory;
    content.t = content.walk->samples.front().t + timeline_->time();
    content.replay = replay_.get();
  }
  render::DrawList list =
      render::sceneDrawList(doc_.scene(), currentConfiguration(), content, overlays_, &scene_box_);
  // Fit View frames the goal too.
  const scene::Goal& goal = doc_.scene().goal;
  if (goal.kind == scene::Goal::Kind::kHand)
    scene_box_.extend(goal.position);
  else if (goal.kind == scene::Goal::Kind::kBase)
    scene_box_.extend(Eigen::Vector3d(goal.base.x, goal.base.y, 0));
  if (selected_ >= 0) {
    const Eigen::AlignedBox3d box = render::pickBounds(list, selected_);
    if (!box.isEmpty()) {
      render::addBoxOutline(list, box, Eigen::Vector4f(1.f, 0.85f, 0.1f, 1.f));
      if (tool_ == Tool::kSelect) render::addGizmo(list, render::gizmoFor(box), active_handle_);
    }
  }
  viewport_->setDrawList(std::move(list));
  if (fit_pending_) {
    fit_pending_ = false;
    fitView();
  }
}

void MainWindow::fitView() {
  viewport_->setView("default", scene_box_);
}

void MainWindow::setSource(Source s) {
  if (s == Source::kWalk && !(outcome_ && outcome_->ok())) s = Source::kStart;
  if (s == Source::kPath && !(outcome_ && outcome_->slidingOk())) s = Source::kStart;
  source_ = s;
  timeline_->sourceBox()->setCurrentIndex(static_cast<int>(s));
  if (s == Source::kWalk)
    timeline_->setRange(outcome_->walk->trajectory.duration(), 1.0 / 30, "s");
  else if (s == Source::kPath)
    timeline_->setRange(outcome_->sliding.path.length(), outcome_->sliding.path.length() / 200,
                        "(path)");
  else
    timeline_->setRange(0, 0.04, "s");
  refreshView();
}

void MainWindow::timeChanged(double t) {
  refreshView();
  if (source_ != Source::kWalk) return;
  // The charts repaint slowly: during playback their cursor moves ten times a second.
  const qint64 now = QDateTime::currentMSecsSinceEpoch();
  if (timeline_->playing() && now - last_plot_update_ < 100) return;
  last_plot_update_ = now;
  for (auto* p : plots_) p->setCursor(outcome_->walk->trajectory.samples.front().t + t);
}

void MainWindow::log(const QString& line) {
  const QString stamped = QTime::currentTime().toString("HH:mm:ss ") + line;
  log_->appendPlainText(stamped);
  if (frame_log_ || !interactive_) std::cout << stamped.toStdString() << std::endl;
}

QString MainWindow::logText() const {
  return log_->toPlainText();
}

void MainWindow::reportError(const QString& what) {
  log("error: " + what);
  status_->setText("Error: " + what);
  if (!interactive_) return;
  auto* box = new QMessageBox(QMessageBox::Critical, "Glissade", what, QMessageBox::Ok, this);
  box->setAttribute(Qt::WA_DeleteOnClose);
  box->open();  // not modal to the app: the window keeps working
}

void MainWindow::note(const QString& what) {
  log(what);
  status_->setText(what);
}

// A scene file dropped on the window opens.
void MainWindow::dragEnterEvent(QDragEnterEvent* e) {
  if (e->mimeData()->hasUrls()) e->acceptProposedAction();
}

void MainWindow::dropEvent(QDropEvent* e) {
  const QList<QUrl> urls = e->mimeData()->urls();
  if (urls.isEmpty() || !urls.front().isLocalFile() || !maybeSave()) return;
  openScene(urls.front().toLocalFile());
}

void MainWindow::updateTitle() {
  const QString name = doc_.isOpen() ? QFileInfo(doc_.file()).fileName() : QString("no scene");
  setWindowTitle(name + (doc_.modified() ? " *" : "") + " - Glissade");
}

void MainWindow::closeEvent(QCloseEvent* e) {
  if (!maybeSave()) {
    e->ignore();
    return;
  }
  if (interactive_) saveLayout();
  runner_.cancel();
  sim_runner_.cancel();
  if (video_stop_) *video_stop_ = true;
  e->accept();
}

}  // namespace glissade::gui
