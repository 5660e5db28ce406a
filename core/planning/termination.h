#pragma once
#include <atomic>
#include <chrono>

namespace glissade::planning {

/// When planning must stop: a deadline, a cancel flag (the GUI's Cancel), or both. The same
/// object stops `--timeout` and Cancel, so both end a run the same way.
class Termination {
 public:
  using Clock = std::chrono::steady_clock;
  Termination() = default;
  Termination(double timeout_seconds, const std::atomic<bool>* cancel = nullptr)
      : deadline_(Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                     std::chrono::duration<double>(timeout_seconds))),
        cancel_(cancel) {}
  bool cancelled() const { return cancel_ && cancel_->load(std::memory_order_relaxed); }
  bool timedOut() const { return Clock::now() >= deadline_; }
  bool operator()() const { return cancelled() || timedOut(); }

 private:
  Clock::time_point deadline_ = Clock::time_point::max();
  const std::atomic<bool>* cancel_ = nullptr;
};

}  // namespace glissade::planning
