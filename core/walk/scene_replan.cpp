#include "core/walk/scene_replan.h"

#include <algorithm>
#include <chrono>
#include <optional>

#include "core/collision/segment_check.h"
#include "core/model/kinematics.h"
#include "core/planning/path_repair.h"

namespace glissade::walk {

namespace {

constexpr double kRepairShare = 0.25;

double since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

bool samePath(const planning::SlidingPath& a, const planning::SlidingPath& b) {
  if (a.size() != b.size()) return false;
  for (size_t i = 0; i < a.size(); ++i)
    if ((a.configurations[i] - b.configurations[i]).squaredNorm() != 0) return false;
  return true;
}

// The walk before kept as it is where the edit left its path as it was and the walk is still
// certified in the edited scene, as Algorithm 1 certifies a walk: the walk is the path's, only
// the room around it changed.
std::optional<WalkPlan> keptWalk(const collision::CollisionModel& cm, const WalkPlan& before,
                                 double margin) {
  std::vector<Eigen::VectorXd> qs;
  qs.reserve(before.trajectory.samples.size());
  for (const WalkSample& w : before.trajectory.samples) qs.push_back(w.q);
  model::RobotData rd(cm.robot());
  collision::CollisionData cd(cm);
  collision::SegmentCheckOptions so;
  so.margin = margin;
  const collision::SegmentCheckResult c = collision::checkTrajectory(cm, rd, cd, qs, so);
  if (!c.free) return std::nullopt;
  WalkPlan kept = before;
  kept.min_clearance = c.closest;
  kept.warm = false;  // kept, not walked
  return kept;
}

}  // namespace

std::vector<StrideSpan> mapProfile(const std::vector<StrideSpan>& profile,
                                   const planning::SlidingPath& before,
                                   const planning::SlidingPath& after) {
  const size_t nb = before.size(), na = after.size();
  auto same = [&](size_t i, size_t j) {
    return (before.configurations[i] - after.configurations[j]).squaredNorm() == 0;
  };
  size_t head = 0;  // configurations shared from the start
  while (head < nb && head < na && same(head, head)) ++head;
  size_t tail = 0;  // and to the end, not overlapping those
  while (tail < nb - head && tail < na - head && same(nb - 1 - tail, na - 1 - tail)) ++tail;
  if (profile.empty() || (head == 0 && tail == 0)) return {};
  const double kept = head > 0 ? before.s[head - 1] : 0.0;
  const double moved_from = tail > 0 ? before.s[nb - tail] : before.length();
  const double shift = (tail > 0 ? after.s[na - tail] : after.length()) - moved_from;
  constexpr double kEps = 1e-9;
  std::vector<StrideSpan> out, after_middle;
  std::optional<StrideSpan> middle;
  for (const StrideSpan& p : profile) {
    if (p.b <= kept + kEps) {
      out.push_back(p);
    } else if (p.a >= moved_from - kEps) {
      after_middle.push_back({p.a + shift, p.b + shift, p.scale});
    } else if (!middle) {
      middle = p;
    } else {
      middle->b = p.b;
      middle->scale = std::min(middle->scale, p.scale);
    }
  }
  if (middle) {
    middle->b = after_middle.empty() ? after.length() : after_middle.front().a;
    out.push_back(*middle);
  }
  out.insert(out.end(), after_middle.begin(), after_middle.end());
  return out;
}

Replan replanScene(const scene::Scene& edited, const collision::CollisionModel& cm,
                   const ScenePlan& before, const planning::Termination& stop,
                   const planning::SlidingOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  Replan out;
  if (before.sliding.status == planning::Status::kSolved && before.method == "glissade") {
    const std::unique_ptr<collision::CollisionModel> stepping = cm.steppingOver();
    scene::Scene sc = edited;
    sc.planner.clearance = std::max(edited.planner.clearance, before.clearance);
    ScenePlan& p = out.plan;
    p.search = before.search;
    p.clearance = sc.planner.clearance;
    // The repair gets a share of the time: where the edit closed the stretch's way, the whole
    // scene may still have another.
    p.sliding =
        planning::repairSliding(sc, stepping ? *stepping : cm, before.sliding.path, options,
                                stop.within(kRepairShare * edited.planner.timeout), &out.replanned);
    out.path_seconds = since(t0);
    p.stage1_seconds = out.path_seconds;
    const bool walked = before.walk && before.walk->ok;
    WalkPlanOptions wo = sceneWalkOptions(edited, cm);
    if (p.sliding.status == planning::Status::kSolved && walked &&
        samePath(before.sliding.path, p.sliding.path)) {
      const auto t1 = std::chrono::steady_clock::now();
      if (std::optional<WalkPlan> kept = keptWalk(cm, *before.walk, wo.algorithm.margin)) {
        p.walk = std::move(kept);
        p.walk->seconds = since(t1);
        p.stage2_seconds = p.walk->seconds;
        out.repaired = out.walk_kept = true;
        out.walk_seconds = since(t0);
        return out;
      }
    }
    if (p.sliding.status == planning::Status::kSolved) {
      // The strides of the walk before, where the path is the same, tried first.
      if (walked)
        wo.algorithm.warm = mapProfile(before.walk->profile, before.sliding.path, p.sliding.path);
      p.walk = planWalk(cm, p.sliding.path, p.sliding.start, sc.walk, wo, stop);
      p.stage2_seconds = p.walk->seconds;
      if (p.walk->ok) {
        out.repaired = true;
        out.walk_seconds = since(t0);
        return out;
      }
    }
    if (stop()) return out;
  }
  out.plan = planScene(edited, cm, true, stop, options);
  out.path_seconds = since(t0) - out.plan.stage2_seconds;
  out.walk_seconds = since(t0);
  out.replanned = 0;
  return out;
}

}  // namespace glissade::walk
