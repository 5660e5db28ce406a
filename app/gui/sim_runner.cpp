#include "app/gui/sim_runner.h"

#include "core/sim/sim_report.h"

namespace glissade::gui {

render::Replay SimOutcome::replay() const {
  render::Replay r;
  for (const auto& s : result.samples) {
    r.t.push_back(s.t);
    r.q.push_back(s.q);
    r.cop.push_back(s.cop);
  }
  return r;
}

SimRunner::SimRunner(QObject* parent) : QObject(parent) {
  poll_.setInterval(100);
  connect(&poll_, &QTimer::timeout, this, [this] { emit progress(share_); });
}

SimRunner::~SimRunner() {
  cancel_ = true;
  if (worker_.joinable()) worker_.join();
}

bool SimRunner::start(std::shared_ptr<const PlanOutcome> plan, const sim::SimOptions& options) {
  if (running_ || !plan || !plan->ok()) return false;
  if (worker_.joinable()) worker_.join();
  running_ = true;
  cancel_ = false;
  share_ = 0;
  poll_.start();
  auto out = std::make_shared<SimOutcome>();
  out->plan = std::move(plan);
  worker_ = std::thread([this, out, options] {
    const scene::Scene& s = out->plan->scene;
    try {
      out->result = sim::simulateWalk(*s.robot, s.obstacles, out->plan->walk->trajectory, options,
                                      [this](double share) {
                                        share_ = share;
                                        return !cancel_;
                                      });
      out->json = sim::simulationJson(out->result, options);
      out->stopped = cancel_;
    } catch (const std::exception& e) {  // reported, never past the thread
      out->error = e.what();
    }
    QMetaObject::invokeMethod(
        this,
        [this, out] {
          if (worker_.joinable()) worker_.join();
          poll_.stop();
          running_ = false;
          emit finished(out);
        },
        Qt::QueuedConnection);
  });
  return true;
}

}  // namespace glissade::gui
