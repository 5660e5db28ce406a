#pragma once
#include <QObject>
#include <QTimer>
#include <atomic>
#include <memory>
#include <nlohmann/json.hpp>
#include <thread>

#include "app/gui/plan_runner.h"
#include "core/sim/simulation.h"
#include "render/draw_list.h"

namespace glissade::gui {

/// A walk replayed in MuJoCo, for the plan it replays.
struct SimOutcome {
  std::shared_ptr<const PlanOutcome> plan;
  sim::SimResult result;
  nlohmann::json json;  ///< simulation.json's content
  std::string error;    ///< the simulator's message when it could not run
  bool stopped = false;
  render::Replay replay() const;
};

/// Runs sim::simulateWalk on a worker thread; reports the simulated share and can be cancelled.
class SimRunner : public QObject {
  Q_OBJECT
 public:
  explicit SimRunner(QObject* parent = nullptr);
  ~SimRunner() override;

  bool running() const { return running_; }
  /// Starts replaying the plan's walk; false when a run is still going or there is no walk.
  bool start(std::shared_ptr<const PlanOutcome> plan, const sim::SimOptions& options = {});
  void cancel() { cancel_ = true; }

 signals:
  void progress(double share);
  void finished(std::shared_ptr<const SimOutcome> outcome);

 private:
  std::thread worker_;
  std::atomic<bool> cancel_{false};
  std::atomic<double> share_{0};
  QTimer poll_;
  bool running_ = false;
};

}  // namespace glissade::gui
