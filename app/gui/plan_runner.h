#pragma once
#include <QObject>
#include <QTimer>
#include <atomic>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <thread>

#include "core/planning/sliding_planner.h"
#include "core/walk/walk_planner.h"

namespace glissade::gui {

/// Both stages' results for the scene they were planned on.
struct PlanOutcome {
  scene::Scene scene;  ///< the copy the worker planned on
  planning::SlidingResult sliding;
  std::optional<walk::WalkPlan> walk;
  nlohmann::json report;
  int edit = 0;           ///< the document's edit it was planned for (MainWindow's count)
  double clearance = 0;   ///< what the sliding path keeps from the environment (ScenePlan's)
  bool live = false;      ///< a live replan: made from the plan before the edit
  bool repaired = false;  ///< that plan repaired, not planned whole
  /// The progress counter at the end: the samples of every search of the last stage run, as
  /// the status bar counted them (a failure's message gives its last search's alone).
  long samples = 0;
  bool ok() const { return walk && walk->ok; }
  bool slidingOk() const { return sliding.status == planning::Status::kSolved; }
  /// Cancel was pressed: not an error, only nothing to show.
  bool cancelled() const {
    return sliding.status == planning::Status::kCancelled ||
           (walk && walk->status == planning::Status::kCancelled);
  }
  /// "solved ..." or the failure's status and message.
  QString summary() const;
};

/// Runs stage 1 then stage 2 on a worker thread, on its own copy of the scene and its own
/// collision model; reports progress (polled from Progress counters) and can be cancelled.
class PlanRunner : public QObject {
  Q_OBJECT
 public:
  explicit PlanRunner(QObject* parent = nullptr);
  ~PlanRunner() override;

  bool running() const { return running_; }
  /// Starts planning a copy of the scene, for the document's edit `edit`; with `before` (a plan
  /// of the scene before that edit), by repairing it (walk::replanScene). False when a run is
  /// still going.
  bool start(const scene::Scene& s, int edit = 0,
             std::shared_ptr<const PlanOutcome> before = nullptr);
  void cancel();

 signals:
  /// stage 1 or 2, samples so far, cuts so far, seconds since start.
  void progress(int stage, long samples, int cuts, double seconds);
  void finished(std::shared_ptr<const PlanOutcome> outcome);

 private:
  void join();

  std::thread worker_;
  std::atomic<bool> cancel_{false};
  planning::Progress counters_;
  QTimer poll_;
  std::chrono::steady_clock::time_point started_;
  bool running_ = false;
};

}  // namespace glissade::gui
