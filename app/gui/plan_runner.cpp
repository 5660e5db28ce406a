#include "app/gui/plan_runner.h"

#include "core/planning/report.h"
#include "core/walk/scene_planner.h"
#include "core/walk/scene_replan.h"

namespace glissade::gui {

QString PlanOutcome::summary() const {
  if (ok())
    return QString("solved%1: %2 (stage 1 %3 s, stage 2 %4 s)")
        .arg(repaired ? " (repaired after the edit)" : "")
        .arg(QString::fromStdString(walk->message))
        .arg(sliding.seconds, 0, 'f', 2)
        .arg(walk->seconds, 0, 'f', 2);
  const bool stage2 = walk.has_value();
  const planning::Status st = stage2 ? walk->status : sliding.status;
  const std::string& msg = stage2 ? walk->message : sliding.message;
  QString text = QString("%1 %2: %3")
                     .arg(stage2 ? "stage 2" : "stage 1", planning::statusName(st),
                          QString::fromStdString(msg));
  if (!stage2 && samples > 0) text += QString("; %L1 samples in all its searches").arg(samples);
  return text;
}

PlanRunner::PlanRunner(QObject* parent) : QObject(parent) {
  poll_.setInterval(100);
  connect(&poll_, &QTimer::timeout, this, [this] {
    emit progress(
        counters_.stage, counters_.samples, counters_.cuts,
        std::chrono::duration<double>(std::chrono::steady_clock::now() - started_).count());
  });
}

PlanRunner::~PlanRunner() {
  cancel_ = true;
  join();
}

void PlanRunner::join() {
  if (worker_.joinable()) worker_.join();
}

bool PlanRunner::start(const scene::Scene& s, int edit, std::shared_ptr<const PlanOutcome> before) {
  if (running_) return false;
  join();
  running_ = true;
  cancel_ = false;
  counters_.stage = 1;
  counters_.samples = 0;
  counters_.cuts = 0;
  started_ = std::chrono::steady_clock::now();
  poll_.start();
  auto out = std::make_shared<PlanOutcome>();
  out->scene = s;
  out->edit = edit;
  out->live = before != nullptr;
  worker_ = std::thread([this, out, before] {
    const scene::Scene& sc = out->scene;
    try {
      const collision::CollisionModel cm(sc.robot, sc.obstacles);
      const planning::Termination stop(sc.planner.timeout, &cancel_, &counters_);
      walk::ScenePlan plan;
      if (before && before->slidingOk()) {
        walk::ScenePlan was;
        was.sliding = before->sliding;
        was.walk = before->walk;
        was.clearance = before->clearance;
        walk::Replan r = walk::replanScene(sc, cm, was, stop);
        plan = std::move(r.plan);
        out->repaired = r.repaired;
      } else {
        plan = walk::planScene(sc, cm, true, stop);
      }
      out->clearance = plan.clearance;
      out->report = plan.report(sc.planner.seed);
      out->sliding = std::move(plan.sliding);
      out->walk = std::move(plan.walk);
    } catch (const std::exception& e) {  // reported like any failure, never past the thread
      out->sliding.status = planning::Status::kFailed;
      out->sliding.message = e.what();
      out->walk.reset();
    }
    QMetaObject::invokeMethod(
        this,
        [this, out] {
          join();
          poll_.stop();
          out->samples = counters_.samples;
          running_ = false;
          emit finished(out);
        },
        Qt::QueuedConnection);
  });
  return true;
}

void PlanRunner::cancel() {
  cancel_ = true;
}

}  // namespace glissade::gui
