// The main window's actions: files, edits, planning and exports.
#include <QAction>
#include <QDir>
#include <QFileInfo>
#include <QLabel>
#include <QProgressBar>
#include <QProgressDialog>
#include <QSaveFile>
#include <QSettings>
#include <QTimer>
#include <filesystem>
#include <thread>

#include "app/gui/main_window.h"
#include "core/collision/collision_model.h"
#include "core/collision/queries.h"
#include "core/constraints/stance.h"
#include "core/io/atomic_file.h"
#include "core/model/robot_loader.h"
#include "core/sim/sim_report.h"
#include "core/walk/walk_csv.h"
#include "render/video_writer.h"
#include "widgets/timeline.h"
#include "widgets/viewport.h"
#include "widgets/walk_plot.h"

namespace glissade::gui {

namespace fs = std::filesystem;

namespace {

std::string uniqueName(const scene::Scene& s, const std::string& base) {
  for (int k = 1;; ++k) {
    const std::string name = base + std::to_string(k);
    if (std::none_of(s.objects.begin(), s.objects.end(),
                     [&](const scene::ObjectSpec& o) { return o.name == name; }))
      return name;
  }
}

}  // namespace

bool MainWindow::openScene(const QString& path) {
  try {
    loading_ = true;  // another scene: nothing to repair
    doc_.load(path);
    loading_ = false;
  } catch (const std::exception& e) {
    loading_ = false;
    reportError(QString::fromStdString(e.what()));
    return false;
  }
  selected_ = -1;
  object_alpha_.clear();  // another scene's objects, though some may share their names
  fit_pending_ = true;
  addRecent(QFileInfo(path).absoluteFilePath());
  log("opened " + path);
  status_->setText("Opened " + QFileInfo(path).fileName() +
                   ": press Plan (Ctrl+R), or move the goal first (Plan > Set Goal).");
  updateExports();
  refreshView();
  return true;
}

bool MainWindow::saveScene(const QString& path) {
  try {
    doc_.save(path);
  } catch (const std::exception& e) {
    reportError("cannot save " + path + ": " + QString::fromStdString(e.what()));
    return false;
  }
  addRecent(QFileInfo(path).absoluteFilePath());
  log("saved " + path);
  return true;
}

bool MainWindow::openRobotProfile(const QString& path) {
  if (!doc_.isOpen()) {
    reportError("open a scene before its robot profile");
    return false;
  }
  SceneState s = doc_.state();
  try {
    s.robot = constraints::loadRobotOnStance(path.toStdString());
  } catch (const std::exception& e) {
    reportError(QString::fromStdString(e.what()));
    return false;
  }
  s.robot_profile =
      scene::relativePath(path.toStdString(), fs::path(doc_.scene().path).parent_path().string());
  // Another robot walks with its own gait: the steps and timing of the previous one no longer fit.
  static_cast<model::Gait&>(s.walk) = s.robot->gait;
  if (s.goal.kind == scene::Goal::Kind::kHand && s.robot->handIndex(s.goal.hand) < 0) {
    if (s.robot->hands.empty()) {
      reportError(path + ": the robot has no hands; the goal needs hand '" +
                  QString::fromStdString(s.goal.hand) + "'");
      return false;
    }
    s.goal.hand = s.robot->hands.front().name;
  }
  s.start.kind = scene::Goal::Kind::kBase;  // a configuration of another robot does not fit
  if (s.goal.kind == scene::Goal::Kind::kConfiguration) s.goal.kind = scene::Goal::Kind::kBase;
  editScene(s, "Change robot");
  return true;
}

void MainWindow::editScene(const SceneState& s, const QString& text) {
  try {
    doc_.edit(s, text);
  } catch (const std::exception& e) {
    reportError(QString::fromStdString(e.what()));
  }
}

Eigen::Vector3d MainWindow::freeFloorSpot(const Eigen::Vector3d& near, double radius,
                                          double centre) const {
  // Outward from where the camera looks, on rings 10 cm apart, the first floor point whose
  // nearest obstacle is farther than the new object's bounding sphere and which leaves the
  // robot's start and goal a stride of room; where the camera looks when none is within 3 m.
  const scene::Scene& sc = doc_.scene();
  const collision::CollisionModel cm(sc.robot, sc.obstacles);
  const Eigen::Vector2d start = sc.start_configuration.head<2>();
  const Eigen::Vector2d goal(sc.goal.base.x, sc.goal.base.y);
  const bool base_goal = sc.goal.kind == scene::Goal::Kind::kBase;
  for (int ring = 0; ring <= 30; ++ring) {
    const int around = std::max(1, 6 * ring);
    for (int k = 0; k < around; ++k) {
      const double a = 2 * M_PI * k / around, r = 0.1 * ring;
      const Eigen::Vector3d p(near.x() + r * std::cos(a), near.y() + r * std::sin(a), centre);
      const double room = radius + 0.6;
      if ((p.head<2>() - start).norm() < room || (base_goal && (p.head<2>() - goal).norm() < room))
        continue;
      if (collision::pointClearance(cm, p) > radius + 0.02) return {p.x(), p.y(), 0};
    }
  }
  return {near.x(), near.y(), 0};
}

void MainWindow::addPrimitive(model::Geometry::Shape shape) {
  if (!doc_.isOpen()) return;
  SceneState s = doc_.state();
  scene::ObjectSpec o;
  o.geometry.shape = shape;
  o.geometry.size = shape == model::Geometry::Shape::Box ? Eigen::Vector3d(0.3, 0.3, 0.3)
                                                         : Eigen::Vector3d(0.15, 0.5, 0);
  const double height = shape == model::Geometry::Shape::Box ? 0.3 : 0.5;
  o.name = uniqueName(doc_.scene(), shape == model::Geometry::Shape::Box ? "box" : "cylinder");
  o.pose.translation() = freeFloorSpot(viewport_->camera().target,
                                       0.5 * o.geometry.localBox().sizes().norm(), 0.5 * height) +
                         Eigen::Vector3d(0, 0, 0.5 * height);
  s.objects.push_back(o);
  editScene(s, "Add " + QString::fromStdString(o.name));
  selectObject(static_cast<int>(doc_.scene().objects.size()) - 1);
}

bool MainWindow::addMesh(const QString& path) {
  if (!doc_.isOpen()) return false;
  SceneState s = doc_.state();
  scene::ObjectSpec o;
  o.geometry.shape = model::Geometry::Shape::Mesh;
  o.geometry.uri =
      scene::relativePath(path.toStdString(), fs::path(doc_.scene().path).parent_path().string());
  o.name = uniqueName(doc_.scene(), QFileInfo(path).baseName().toStdString());
  const Eigen::Vector3d at = viewport_->camera().target;
  o.pose.translation() = Eigen::Vector3d(at.x(), at.y(), 0);
  s.objects.push_back(o);
  const size_t before = doc_.scene().objects.size();
  editScene(s, "Add " + QString::fromStdString(o.name));
  if (doc_.scene().objects.size() == before) return false;  // the mesh did not load
  selectObject(static_cast<int>(before));
  return true;
}

void MainWindow::duplicateSelected() {
  if (selected_ < 0) return;
  SceneState s = doc_.state();
  scene::ObjectSpec o = s.objects[selected_];
  o.name = uniqueName(doc_.scene(), o.name + "_copy");
  o.pose.translation().x() += 0.3;
  s.objects.push_back(o);
  editScene(s, "Duplicate " + QString::fromStdString(s.objects[selected_].name));
  selectObject(static_cast<int>(doc_.scene().objects.size()) - 1);
}

void MainWindow::deleteSelected() {
  if (selected_ < 0) {
    status_->setText(
        "Nothing to delete: select an object (the robot, its start and its goal stay).");
    return;
  }
  SceneState s = doc_.state();
  const QString name = QString::fromStdString(s.objects[selected_].name);
  s.objects.erase(s.objects.begin() + selected_);
  selectObject(-1);
  editScene(s, "Delete " + name);
}

void MainWindow::plan() {
  if (!doc_.isOpen()) return;
  live_timer_.stop();
  if (runner_.running()) {  // a live replan: it stops, and this plan starts after it
    plan_queued_ = true;
    runner_.cancel();
    return;
  }
  timeline_->pause();
  // The new plan replaces the old whatever its outcome: let the old go now, not at the peak of
  // the new one (a walk and its plot series are some 10 MB).
  if (outcome_) {
    clearSimulation();
    outcome_.reset();
    for (auto* p : plots_) p->clear();
    setSource(Source::kStart);
  }
  stale_ = false;
  runner_.start(doc_.scene(), edit_);
  plan_action_->setEnabled(false);
  cancel_action_->setEnabled(true);
  progress_->show();
  log(QString("planning %1 (seed %2)")
          .arg(QString::fromStdString(doc_.scene().name))
          .arg(doc_.scene().planner.seed));
}

void MainWindow::cancelPlan() {
  if (!runner_.running()) return;
  runner_.cancel();
  log("cancelling...");
}

void MainWindow::planDone(std::shared_ptr<const PlanOutcome> out) {
  plan_action_->setEnabled(true);
  cancel_action_->setEnabled(false);
  progress_->hide();
  if (plan_queued_) {
    plan_queued_ = false;
    plan();
    return;
  }
  // Never shown for a scene other than the one on screen: a newer edit's replan follows.
  if (out->edit != edit_) return;
  stale_ = false;
  showFailure(failureView(*out));
  const QString summary = out->summary();
  last_report_ = out->report;  // failures are reported too
  if (out->ok()) base_ = out;
  if (out->cancelled()) {
    outcome_.reset();
    setSource(Source::kStart);
    log("cancelled");
    status_->setText("Cancelled: no plan on screen. Press Plan (Ctrl+R) to plan again.");
  } else if (out->ok()) {
    outcome_ = out;
    const widgets::WalkSeries series =
        widgets::walkSeries(out->walk->trajectory, *out->scene.robot);
    for (auto* p : plots_) p->setSeries(series);
    setSource(Source::kWalk);
    log(summary);
    status_->setText(summary);
  } else {
    // A sliding path without its walk is still worth watching.
    outcome_ = out->slidingOk() ? out : nullptr;
    if (!outcome_)
      for (auto* p : plots_) p->clear();
    setSource(outcome_ ? Source::kPath : Source::kStart);
    if (out->live) {  // no dialog at every step of a drag: the status bar and the log say it
      log("error: " + summary);
      status_->setText("Live replan failed: " + summary);
    } else {
      reportError(summary);
    }
  }
  updateExports();
  emit planFinished(out->ok());
}

void MainWindow::simulate() {
  if (!outcome_ || !outcome_->ok()) {
    reportError("no walk to simulate: plan first");
    return;
  }
  if (sim_runner_.running()) return;
  clearSimulation();
  sim_runner_.start(outcome_);
  simulate_action_->setEnabled(false);
  progress_->show();
  log("simulating the walk in MuJoCo...");
}

void MainWindow::clearSimulation() {
  sim_runner_.cancel();
  simulation_.reset();
  replay_.reset();
}

void MainWindow::simulationDone(std::shared_ptr<const SimOutcome> out) {
  simulate_action_->setEnabled(true);
  if (!runner_.running()) progress_->hide();
  if (out->plan != outcome_ || out->stopped) {  // replanned or edited meanwhile
    log("simulation stopped");
    if (!runner_.running()) status_->setText("Simulation stopped: the plan it replayed is gone.");
    emit simulationFinished(false);
    return;
  }
  if (!out->error.empty()) {
    reportError(QString::fromStdString(out->error));
    emit simulationFinished(false);
    return;
  }
  simulation_ = out;
  replay_ = std::make_unique<render::Replay>(out->replay());
  widgets::WalkSeries series =
      widgets::walkSeries(out->plan->walk->trajectory, *out->plan->scene.robot);
  for (const auto& s : out->result.samples) {
    series.cop_t.push_back(s.t);
    series.cop_x.push_back(s.cop.x());
    series.cop_y.push_back(s.cop.y());
  }
  for (auto* p : plots_) p->setSeries(series);
  for (const QString& line : QString::fromStdString(sim::simulationSummary(out->json)).split('\n'))
    if (!line.isEmpty()) log("simulation: " + line.trimmed());
  if (!out->result.ok())
    reportError("in simulation, " + QString::fromStdString(sim::simulationFailure(out->json)));
  else
    status_->setText("Simulated in MuJoCo: " +
                     QString::fromStdString(sim::simulationSummary(out->json)).section('\n', 0, 0) +
                     ", " + outcome_->summary());
  refreshView();
  emit simulationFinished(out->result.ok());
}

bool MainWindow::exportWalkCsv(const QString& path) {
  if (!outcome_ || !outcome_->ok()) {
    reportError("no walk to export: plan first");
    return false;
  }
  try {
    const walk::WalkTrajectory& w = outcome_->walk->trajectory;
    io::writeFileAtomic(path.toStdString(), walk::walkCsv(*outcome_->scene.robot, w));
    const QFileInfo f(path);
    const QString steps = f.dir().filePath(f.completeBaseName() + "_footsteps.csv");
    io::writeFileAtomic(steps.toStdString(), walk::footstepsCsv(w));
    log("wrote " + path + " and " + steps);
  } catch (const std::exception& e) {
    reportError(QString::fromStdString(e.what()));
    return false;
  }
  return true;
}

bool MainWindow::exportReport(const QString& path) {
  if (last_report_.is_null()) {
    reportError("no plan to report: plan first");
    return false;
  }
  try {
    io::writeFileAtomic(path.toStdString(), last_report_.dump(2) + "\n");
    log("wrote " + path);
  } catch (const std::exception& e) {
    reportError(QString::fromStdString(e.what()));
    return false;
  }
  return true;
}

bool MainWindow::exportScreenshot(const QString& path) {
  QSaveFile file(path);  // a temporary file, renamed on commit
  viewport_->smoothNextFrame();
  if (!file.open(QIODevice::WriteOnly) || !viewport_->grabFramebuffer().save(&file, "PNG") ||
      !file.commit()) {
    reportError("cannot write " + path + ": " + file.errorString());
    return false;
  }
  log("wrote " + path);
  return true;
}

bool MainWindow::exportVideo(const QString& path) {
  if (!outcome_ || !outcome_->ok()) {
    reportError("no walk to film: plan first");
    return false;
  }
  struct Job {
    std::atomic<int> frame{0}, frames{1};
    std::atomic<bool> stop{false}, done{false};
    std::string error;
  };
  auto job = std::make_shared<Job>();
  video_stop_ = std::shared_ptr<std::atomic<bool>>(job, &job->stop);  // closing stops it
  render::VideoOptions o;
  o.camera = viewport_->camera();
  o.overlays = overlays_;
  const std::string out = path.toStdString();
  // OSMesa renders on its own thread; the window's GL context stays untouched.
  std::thread([job, o, out, plan = outcome_] {
    try {
      render::writeWalkVideo(plan->scene, plan->walk->trajectory, o, out, [&](int f, int n) {
        job->frame = f;
        job->frames = n;
        return !job->stop;
      });
    } catch (const std::exception& e) {
      job->error = e.what();
    }
    job->done = true;
  }).detach();
  auto* dialog = new QProgressDialog("Writing " + path, "Cancel", 0, 100, this);
  dialog->setAttribute(Qt::WA_DeleteOnClose);
  dialog->setMinimumDuration(300);
  auto* poll = new QTimer(dialog);
  connect(dialog, &QProgressDialog::canceled, this, [job] { job->stop = true; });
  connect(poll, &QTimer::timeout, this, [this, job, dialog, path] {
    dialog->setValue(100 * job->frame / std::max(1, job->frames.load()));
    if (!job->done) return;
    if (job->error.empty())
      log("wrote " + path);
    else
      reportError(QString::fromStdString(job->error));
    dialog->close();
  });
  poll->start(100);
  return true;
}

bool MainWindow::maybeSave() {
  if (!doc_.isOpen() || !doc_.modified() || !interactive_) return true;
  const QMessageBox::StandardButton b =
      ask_unsaved
          ? ask_unsaved()
          : QMessageBox::question(this, "Glissade", "The scene has unsaved changes. Save them?",
                                  QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel);
  if (b == QMessageBox::Save) return saveScene(doc_.file());
  return b == QMessageBox::Discard;
}

void MainWindow::addRecent(const QString& path) {
  QSettings settings;
  QStringList files = settings.value("recentFiles").toStringList();
  files.removeAll(path);
  files.prepend(path);
  while (files.size() > 8) files.removeLast();
  settings.setValue("recentFiles", files);
}

}  // namespace glissade::gui
