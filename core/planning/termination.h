#pragma once
#include <algorithm>
#include <atomic>
#include <chrono>

namespace glissade::planning {

/// What a run has done so far, written by the planning thread and read by another (the GUI's
/// progress bar polls it).
struct Progress {
  std::atomic<int> stage{0};     ///< 1: sliding path, 2: walk
  std::atomic<long> samples{0};  ///< stage 1: configurations sampled; stage 2: walk samples made
  std::atomic<int> cuts{0};      ///< stage 2: pieces Algorithm 1 has cut
};

/// When planning must stop: a deadline, a cancel flag (the GUI's Cancel), or both. The same
/// object stops `--timeout` and Cancel, so both end a run the same way.
class Termination {
 public:
  using Clock = std::chrono::steady_clock;
  Termination() = default;
  /// timeout_seconds may be infinite (no deadline).
  Termination(double timeout_seconds, const std::atomic<bool>* cancel = nullptr,
              Progress* progress = nullptr)
      : deadline_(deadlineAfter(timeout_seconds)), cancel_(cancel), progress_(progress) {}
  bool cancelled() const {
    return (cancel_ && cancel_->load(std::memory_order_relaxed)) ||
           (dropped_ && dropped_->load(std::memory_order_relaxed));
  }
  bool timedOut() const { return Clock::now() >= deadline_; }
  bool operator()() const { return cancelled() || timedOut(); }
  /// Where the run reports its progress, or null.
  Progress* progress() const { return progress_; }
  /// This one, with its deadline no later than `seconds` from now: a part of a run given part
  /// of its time.
  Termination within(double seconds) const {
    Termination t = *this;
    t.deadline_ = std::min(deadline_, deadlineAfter(seconds));
    return t;
  }
  /// This one, also stopped by `dropped`: for a search run beside another, dropped once that
  /// other one's result is taken.
  Termination orDropped(const std::atomic<bool>* dropped) const {
    Termination t = *this;
    t.dropped_ = dropped;
    return t;
  }

 private:
  // Past a century the clock's range would overflow into the past: no deadline instead.
  static Clock::time_point deadlineAfter(double seconds) {
    if (!(seconds < 3e9)) return Clock::time_point::max();
    return Clock::now() +
           std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(seconds));
  }
  Clock::time_point deadline_ = Clock::time_point::max();
  const std::atomic<bool>* cancel_ = nullptr;
  const std::atomic<bool>* dropped_ = nullptr;
  Progress* progress_ = nullptr;
};

}  // namespace glissade::planning
