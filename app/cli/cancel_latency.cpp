#include "app/cli/cancel_latency.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <random>
#include <thread>

#include "core/planning/sliding_planner.h"
#include "core/walk/walk_planner.h"

namespace glissade::cli {

namespace {

using Clock = std::chrono::steady_clock;

struct Outcome {
  int stage = 0;  ///< where it stopped: 1 or 2, 0 if it finished
  Clock::time_point end;
};

Outcome planBoth(const scene::Scene& s, const collision::CollisionModel& cm,
                 const std::atomic<bool>* cancel) {
  const planning::Termination stop(s.planner.timeout, cancel);
  Outcome o;
  const auto r = planning::planSliding(s, cm, {}, stop);
  if (r.status == planning::Status::kCancelled)
    o.stage = 1;
  else if (r.status == planning::Status::kSolved &&
           walk::planWalk(cm, r.path, r.start, s.walk, {}, stop).status ==
               planning::Status::kCancelled)
    o.stage = 2;
  o.end = Clock::now();
  return o;
}

}  // namespace

nlohmann::json cancelLatency(const std::string& scene_path, int cancels) {
  const scene::Scene s = scene::loadScene(scene_path);
  const collision::CollisionModel cm(s.robot, s.obstacles);
  const auto t0 = Clock::now();
  planBoth(s, cm, nullptr);
  const double whole = std::chrono::duration<double>(Clock::now() - t0).count();
  std::mt19937_64 rng(s.planner.seed);
  std::uniform_real_distribution<double> moment(0, whole);
  std::vector<double> stops;
  int stage1 = 0, stage2 = 0, finished = 0;
  for (int k = 0; k < cancels; ++k) {
    std::atomic<bool> cancel{false};
    Outcome o;
    std::thread worker([&] { o = planBoth(s, cm, &cancel); });
    std::this_thread::sleep_for(std::chrono::duration<double>(moment(rng)));
    const auto pressed = Clock::now();
    cancel = true;
    worker.join();
    if (o.stage == 0) {
      ++finished;
      continue;
    }
    (o.stage == 1 ? stage1 : stage2)++;
    stops.push_back(std::chrono::duration<double>(o.end - pressed).count());
  }
  std::sort(stops.begin(), stops.end());
  return {{"scene", s.name},
          {"cancels", cancels},
          {"plan_seconds", whole},
          {"stopped_stage1", stage1},
          {"stopped_stage2", stage2},
          {"finished_first", finished},
          {"median_stop_seconds", stops.empty() ? 0.0 : stops[stops.size() / 2]},
          {"max_stop_seconds", stops.empty() ? 0.0 : stops.back()}};
}

}  // namespace glissade::cli
