#include "core/walk/scene_planner.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <exception>
#include <thread>

#include "core/planning/report.h"
#include "core/walk/walk_report.h"

namespace glissade::walk {

bool ScenePlan::ok(bool walk_too) const {
  return sliding.status == planning::Status::kSolved && (!walk_too || (walk && walk->ok));
}

nlohmann::json ScenePlan::report(unsigned seed) const {
  nlohmann::json j = planning::slidingReport(sliding, seed);
  if (walk) addWalkReport(j, *walk);
  j["replans"] = replans;
  j["planner"] = planning::searchName(search);
  j["method"] = method;
  j["stage1_clearance"] = clearance;
  j["stage1_seconds_total"] = stage1_seconds;
  j["stage2_seconds_total"] = stage2_seconds;
  return j;
}

WalkPlanOptions sceneWalkOptions(const scene::Scene& scene, const collision::CollisionModel& cm) {
  WalkPlanOptions o;
  o.algorithm.animation.step_overs = stepOvers(cm, &scene.step_over);
  return o;
}

ScenePlan planScene(const scene::Scene& scene, const collision::CollisionModel& cm, bool walk_too,
                    const planning::Termination& stop, const planning::SlidingOptions& options) {
  if (planning::Progress* p = stop.progress()) {
    p->samples = 0;
    p->stage = 1;
  }
  // Stage 1 lets the lower legs pass through what the feet step over; the walk is certified
  // against everything.
  const std::unique_ptr<collision::CollisionModel> stepping = cm.steppingOver();
  const collision::CollisionModel& sliding_cm = stepping ? *stepping : cm;
  const WalkPlanOptions walk_options = sceneWalkOptions(scene, cm);
  double seconds1 = 0, seconds2 = 0;  // of the attempts before
  // Stage 2 on a sliding path that took `seconds` (of the clock) to find.
  auto walkOn = [&](const scene::Scene& sc, const planning::SlidingOptions& o,
                    planning::SlidingResult sliding, double seconds) {
    ScenePlan p;
    p.search = o.search;
    p.clearance = sc.planner.clearance;
    p.sliding = std::move(sliding);
    seconds1 += seconds;
    if (p.sliding.status == planning::Status::kSolved && walk_too) {
      p.walk = planWalk(cm, p.sliding.path, p.sliding.start, sc.walk, walk_options, stop);
      seconds2 += p.walk->seconds;
    }
    p.stage1_seconds = seconds1;
    p.stage2_seconds = seconds2;
    return p;
  };
  auto attempt = [&](const scene::Scene& sc, const planning::SlidingOptions& o) {
    planning::SlidingResult r = planning::planSliding(sc, sliding_cm, o, stop);
    const double seconds = r.seconds;
    return walkOn(sc, o, std::move(r), seconds);
  };
  // Without the walk's room (below), yaws are drawn uniformly: facing its way, the robot may not
  // fit (drawn around the way, corridor seeds 1-8 walked 485 s against 433 s). The path is still
  // turned toward its way where it can be (seeds 1-16: 881 -> 852 s).
  planning::SlidingOptions tight = options;
  tight.heading_share = 0;
  tight.passage_samples = 0;
  std::optional<planning::SlidingResult> found_beside;
  // Room for the walk's sway first, within a sample budget: a path that keeps it is walked with
  // fewer cuts. Beside it on another core runs the same room's search rooted in the straight
  // way's passages (the corridor's boxes, which the plain search does not pass), taken only where
  // the plain one finds nothing (apartment seeds 1-12 walked 354 s rooted, 309 s plain); where
  // neither finds a path (a passage narrower), the scene's clearance is planned. Each search is
  // the search it is alone, so a seed still gives one path. Without passages the scene's
  // clearance is what runs beside.
  if (options.search == planning::Search::kGlissade && options.room > scene.planner.clearance) {
    auto budgeted = [&](long samples) {
      scene::Scene s = scene;
      s.planner.clearance = options.room;
      s.planner.max_samples =
          scene.planner.max_samples > 0 ? std::min(scene.planner.max_samples, samples) : samples;
      return s;
    };
    const scene::Scene roomy = budgeted(options.room_samples);
    const bool rooted = options.passage_samples > 0;
    const scene::Scene beside_scene = rooted ? budgeted(options.passage_room_samples) : scene;
    planning::SlidingOptions plain = options;
    plain.passage_samples = 0;
    const planning::SlidingOptions& beside_options = rooted ? options : tight;
    const auto t0 = std::chrono::steady_clock::now();
    std::atomic<bool> dropped{false};
    std::optional<planning::SlidingResult> beside;
    std::exception_ptr beside_error;  // thrown where it would have been, had it run after
    std::thread worker;
    if (options.search_beside && std::thread::hardware_concurrency() > 1)
      worker = std::thread([&] {
        try {
          beside = planning::planSliding(beside_scene, sliding_cm, beside_options,
                                         stop.orDropped(&dropped));
        } catch (...) {
          beside_error = std::current_exception();
        }
      });
    struct Join {  // also when the roomy search throws
      std::thread& worker;
      std::atomic<bool>& dropped;
      ~Join() {
        if (!worker.joinable()) return;
        dropped = true;
        worker.join();
      }
    } join{worker, dropped};
    planning::SlidingResult r = planning::planSliding(roomy, sliding_cm, plain, stop);
    dropped = r.status == planning::Status::kSolved;
    if (worker.joinable()) {
      worker.join();
      if (!dropped && beside_error) std::rethrow_exception(beside_error);
    } else if (!dropped && rooted && !stop()) {
      beside = planning::planSliding(beside_scene, sliding_cm, beside_options, stop);  // one core
    }
    if (!dropped && beside) {
      if (!rooted)
        found_beside = std::move(beside);
      else if (beside->status == planning::Status::kSolved || stop())
        r = std::move(*beside);
    }
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    ScenePlan p = walkOn(roomy, options, std::move(r), seconds);
    if (p.ok(walk_too) || stop()) return p;
  }
  scene::Scene sc = scene;
  ScenePlan first;
  for (int n = 0;; ++n) {
    ScenePlan p = n == 0 && found_beside ? walkOn(sc, tight, std::move(*found_beside), 0)
                                         : attempt(sc, tight);
    p.replans = n;
    if (p.ok(walk_too)) return p;
    if (n == 0) {
      first = p;
    } else {
      first.replans = n;  // the first outcome, with the attempts made after it
      first.stage1_seconds = p.stage1_seconds;
      first.stage2_seconds = p.stage2_seconds;
    }
    // Only a walk that failed on a found path asks for more room; a timeout or a Cancel stops.
    const bool walk_failed = p.walk && p.walk->status == planning::Status::kFailed;
    if (n == kReplans || stop() || !walk_failed) return first;
    sc.planner.clearance = std::max(2 * sc.planner.clearance, 0.005);
  }
}

}  // namespace glissade::walk
