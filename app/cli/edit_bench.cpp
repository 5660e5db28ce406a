#include "app/cli/edit_bench.h"

#include <chrono>
#include <random>

#include "app/cli/cli_util.h"
#include "core/collision/queries.h"
#include "core/model/configuration.h"
#include "core/model/kinematics.h"
#include "core/walk/scene_replan.h"
#include "core/walk/walk_check.h"

namespace glissade::cli {

namespace {

using Clock = std::chrono::steady_clock;

double since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

// One small edit of the kinds a drag makes, drawn from rng; returns what it did.
std::string edit(scene::Scene& s, const collision::CollisionModel& cm, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0, 1);
  const double turn = 2 * M_PI * u(rng);
  const Eigen::Vector3d along(std::cos(turn), std::sin(turn), 0);
  const bool hand = s.goal.kind == scene::Goal::Kind::kHand;
  if (s.obstacles.empty() || u(rng) < 1.0 / 3) {
    if (hand) {
      const double z = 2 * u(rng) - 1;
      const Eigen::Vector3d dir(std::sqrt(1 - z * z) * along.x(), std::sqrt(1 - z * z) * along.y(),
                                z);
      s.goal.position += (0.02 + 0.03 * u(rng)) * dir;
      return "hand target moved";
    }
    // A goal dragged out of the planner's bounds is refused where it is dropped: drawn again.
    for (int attempt = 0; attempt < 20; ++attempt) {
      const double by = 0.05 + 0.15 * u(rng), a = 2 * M_PI * u(rng);
      const Eigen::Vector2d g(s.goal.base.x + by * std::cos(a), s.goal.base.y + by * std::sin(a));
      if ((g.array() < s.planner.bounds_lo.array()).any() ||
          (g.array() > s.planner.bounds_hi.array()).any())
        continue;
      s.goal.base.x = g.x();
      s.goal.base.y = g.y();
      return "goal moved";
    }
    return "goal kept: no move within the bounds";
  }
  const size_t k = std::uniform_int_distribution<size_t>(0, s.obstacles.size() - 1)(rng);
  Eigen::Isometry3d& pose = s.obstacles[k].pose;
  if (u(rng) < 0.5) {
    pose.pretranslate((0.02 + 0.08 * u(rng)) * along);
    return s.obstacles[k].name + " moved";
  }
  const Eigen::Vector3d c = cm.obstacleBoxes()[k].center();
  const double angle = (2 * u(rng) - 1) * 5 * M_PI / 180;
  pose = Eigen::Translation3d(c) * Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitZ()) *
         Eigen::Translation3d(-c) * pose;
  return s.obstacles[k].name + " turned";
}

// False when the scene's start, or its goal pose, is in collision: an edit a user sees at once
// (the robot drawn in the wall), drawn again here, since no planner can follow it.
bool startAndGoalFree(const scene::Scene& s, const collision::CollisionModel& cm) {
  model::RobotData d(*s.robot);
  collision::CollisionData cd(cm);
  auto free = [&](const Eigen::VectorXd& q) {
    model::forwardKinematics(*s.robot, d, q);
    collision::updatePlacements(cm, d, cd);
    return !collision::inCollision(cm, cd);
  };
  if (!free(s.start_configuration)) return false;
  if (s.goal.kind != scene::Goal::Kind::kBase) return true;
  return free(
      model::withBasePose(s.start_configuration, s.goal.base.x, s.goal.base.y, s.goal.base.yaw));
}

}  // namespace

nlohmann::json editLatency(const std::string& scene_path, int edits) {
  scene::Scene s = scene::loadScene(scene_path);
  const std::atomic<bool>* interrupted = catchInterrupts();
  auto cm = std::make_unique<collision::CollisionModel>(s.robot, s.obstacles);
  walk::ScenePlan last =
      walk::planScene(s, *cm, true, planning::Termination(s.planner.timeout, interrupted));
  if (!last.ok(true))
    throw std::runtime_error(scene_path + ": the unedited scene does not plan: " +
                             (last.walk ? last.walk->message : last.sliding.message));
  std::mt19937_64 rng(s.planner.seed);
  std::vector<double> path_s, walk_s, model_s;
  int repaired = 0, held = 0, kept = 0, warm = 0, fell_back = 0, failed = 0, unsound = 0;
  std::string last_failure;
  int redrawn = 0;
  for (int e = 0; e < edits; ++e) {
    scene::Scene edited = s;
    std::string what = edit(edited, *cm, rng);
    auto t0 = Clock::now();
    auto next = std::make_unique<collision::CollisionModel>(edited.robot, edited.obstacles);
    for (int attempt = 0; attempt < 20 && !startAndGoalFree(edited, *next); ++attempt, ++redrawn) {
      edited = s;
      what = edit(edited, *cm, rng);
      t0 = Clock::now();
      next = std::make_unique<collision::CollisionModel>(edited.robot, edited.obstacles);
    }
    const double built = since(t0);
    const walk::Replan r = walk::replanScene(
        edited, *next, last, planning::Termination(edited.planner.timeout, interrupted));
    if (interrupted->load()) throw std::runtime_error("bench --edits interrupted");
    if (!r.plan.ok(true)) {  // undone, as a user undoes a drag that broke the plan
      ++failed;
      last_failure = "edit " + std::to_string(e + 1) + " (" + what +
                     "): " + (r.plan.walk ? r.plan.walk->message : r.plan.sliding.message);
      continue;
    }
    s = std::move(edited);
    cm = std::move(next);
    model_s.push_back(built);
    path_s.push_back(built + r.path_seconds);
    walk_s.push_back(built + r.walk_seconds);
    repaired += r.repaired;
    fell_back += !r.repaired;
    held += r.repaired && r.replanned == 0;
    kept += r.walk_kept;
    warm += r.plan.walk->warm;
    if (!walk::checkWalk(s, *cm, r.plan.walk->trajectory).ok) ++unsound;
    last = r.plan;
  }
  return {{"scene", s.name},
          {"edits", edits},
          {"edit_path_seconds_median", percentile(path_s, 50)},
          {"edit_path_seconds_p95", percentile(path_s, 95)},
          {"edit_walk_seconds_median", percentile(walk_s, 50)},
          {"edit_walk_seconds_p95", percentile(walk_s, 95)},
          {"collision_model_seconds_median", percentile(model_s, 50)},
          {"repaired", repaired},
          {"held", held},
          {"kept", kept},
          {"warm", warm},
          {"fell_back", fell_back},
          {"failed", failed},
          {"unsound", unsound},
          {"redrawn", redrawn},
          {"last_failure", last_failure}};
}

}  // namespace glissade::cli
