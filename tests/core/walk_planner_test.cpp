// Stage 2 as planWalk and planScene run it on the shipped scenes: cuts, joins, replans, progress
// and Cancel.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <random>
#include <thread>

#include "core/planning/sliding_planner.h"
#include "core/scene/scene.h"
#include "core/walk/multibody_zmp.h"
#include "core/walk/scene_planner.h"
#include "core/walk/walk_check.h"
#include "core/walk/walk_planner.h"
#include "walk_fixtures.h"

namespace glissade::walk {
namespace {

// planWalk in free space: the walk ends where the path does, its ZMP margin is its samples'
// smallest, and the progress counters follow the run (the GUI's progress bar reads them).
// Between the chairs Algorithm 1 cuts the path (seed 2: seven times), and each piece would
// start and end standing; walked again as one with each piece's strides, the robot keeps
// walking, and the walk is as sound as the pieces were. Strides shortened over a whole piece
// then get back where the collision was not (first outside a window about it, then by halves):
// a shorter walk, still sound.
TEST(WalkPlanner, CutPiecesJoinIntoOneWalkWithoutStopsAndLongerStrides) {
  scene::Scene sc = scene::loadScene(test::sourcePath("scenes/chairs.yaml"));
  sc.planner.seed = 4;  // a path with cuts (most seeds' walks have none since whole-range draws)
  sc.planner.max_samples = 50000;
  const collision::CollisionModel cm(sc.robot, sc.obstacles);
  planning::Progress progress;
  const planning::Termination stop(INFINITY, nullptr, &progress);
  planning::SlidingOptions tight;  // as planScene plans where the walk's room is not found
  tight.heading_share = 0;
  const planning::SlidingResult r = planning::planSliding(sc, cm, tight, stop);
  ASSERT_EQ(r.status, planning::Status::kSolved) << r.message;
  const WalkPlan w = planWalk(cm, r.path, r.start, sc.walk, {}, stop);
  ASSERT_TRUE(w.ok) << w.message;
  EXPECT_GT(w.cuts, 0);
  EXPECT_EQ(w.pieces, 1);
  // Progress counts the pieces' samples and then the joined walk's: it never goes back.
  EXPECT_GT(progress.samples, static_cast<long>(w.trajectory.samples.size()));
  EXPECT_EQ(w.quality.stops, 0);
  const WalkCheck c = checkWalk(sc, cm, w.trajectory);
  EXPECT_TRUE(c.ok) << c.violation;
  WalkPlanOptions unrelaxed;
  unrelaxed.algorithm.relax_attempts = 0;
  const WalkPlan u = planWalk(cm, r.path, r.start, sc.walk, unrelaxed, stop);
  ASSERT_TRUE(u.ok) << u.message;
  EXPECT_EQ(u.relaxed, 0);
  EXPECT_GT(w.relaxed, 0);
  EXPECT_LT(w.trajectory.duration(), u.trajectory.duration() - 1.0);
  EXPECT_EQ(w.cuts, u.cuts);
}

// Kestrel under a beam at its right shoulder, a corpus problem: the walk is cut once, and the
// half with the collision walks quarter strides. Given back first outside a window about the
// collision, in one walk, rather than by halves only, the strides stay short over less of the
// path, and the walk is shorter; both are sound.
TEST(WalkPlanner, ShortenedStridesComeBackOutsideAWindowAboutTheCollision) {
  const std::string dir = test::tempDir("window_relax");
  const scene::Scene sc = scene::loadScene(
      test::writeFile(dir + "/beam.yaml",
                      "robot: " + test::sourcePath("resources/robots/kestrel/kestrel.yaml") + R"(
environment:
  - { name: wall_1, box: [4.9437, 0.1, 2.2], pose: { xyz: [0.0, -0.7402, 1.1] } }
  - { name: wall_2, box: [4.9437, 0.1, 2.2], pose: { xyz: [0.0, 0.7402, 1.1] } }
  - { name: wall_3, box: [0.1, 1.3804, 2.2], pose: { xyz: [-2.4219, 0.0, 1.1] } }
  - { name: wall_4, box: [0.1, 1.3804, 2.2], pose: { xyz: [2.4219, 0.0, 1.1] } }
  - { name: box_1, box: [0.3, 0.2862, 0.3], pose: { xyz: [-0.5713, -0.5471, 0.9794] } }
  - { name: box_2, box: [0.3, 0.4483, 0.3], pose: { xyz: [-0.5713, 0.466, 0.9794] } }
  - { name: beam_1, box: [0.08, 0.3295, 0.08], pose: { xyz: [0.7091, -0.5254, 1.1234] } }
start: { base: [-1.7719, 0.0308, -0.006] }
goal: { base: [1.7719, -0.0297, 0.1873] }
planner: { seed: 1, clearance: 0.003, timeout: 20, bounds: [-2.3719, -0.6902, 2.3719, 0.6902] }
)"));
  const collision::CollisionModel cm(sc.robot, sc.obstacles);
  const planning::Termination stop(INFINITY);
  const ScenePlan p = planScene(sc, cm, false, stop);
  ASSERT_TRUE(p.ok(false)) << p.sliding.message;
  const WalkPlan w = planWalk(cm, p.sliding.path, p.sliding.start, sc.walk, {}, stop);
  WalkPlanOptions halves;
  halves.algorithm.relax_window = 0;
  const WalkPlan h = planWalk(cm, p.sliding.path, p.sliding.start, sc.walk, halves, stop);
  ASSERT_TRUE(w.ok) << w.message;
  ASSERT_TRUE(h.ok) << h.message;
  EXPECT_GT(h.cuts, 0);
  auto shortened = [](const WalkPlan& plan) {
    double s = 0;
    for (const StrideSpan& span : plan.profile) s += span.scale < 1 ? span.b - span.a : 0;
    return s;
  };
  EXPECT_LT(shortened(w), shortened(h));
  EXPECT_LT(w.trajectory.duration(), h.trajectory.duration() - 1.0);
  EXPECT_TRUE(checkWalk(sc, cm, w.trajectory).ok);
  EXPECT_TRUE(checkWalk(sc, cm, h.trajectory).ok);
}

// A bar across the way 21 cm below the head, lower than the chest alone ducks: stage 1 bends
// the knees under it and stage 2 walks that, the CoM following the path's height smoothly
// (its vertical acceleration a small share of g) and back up past the bar. The walk is sound.
TEST(ScenePlanner, WalksUnderALowBarWithBentKnees) {
  const std::string dir = test::tempDir("low_bar");
  scene::Scene sc = scene::loadScene(
      test::writeFile(dir + "/bar.yaml",
                      "robot: " + test::robotProfile() +
                          "\nstart: {base: [0, 0, 0]}\ngoal: {base: [2.5, 0, 0]}\n"
                          "planner: {seed: 1, max_samples: 50000, bounds: [-0.5, -0.75, 3, 0.75]}\n"
                          "environment:\n  - {name: bar, box: [0.06, 1.6, 0.06], "
                          "pose: {xyz: [1.2, 0, 1.31]}}\n"));
  const collision::CollisionModel cm(sc.robot, sc.obstacles);
  const ScenePlan p = planScene(sc, cm, true, planning::Termination(INFINITY), {});
  ASSERT_TRUE(p.ok(true)) << (p.walk ? p.walk->message : p.sliding.message);
  const WalkTrajectory& w = p.walk->trajectory;
  const WalkCheck c = checkWalk(sc, cm, w);
  EXPECT_TRUE(c.ok) << c.violation;
  const double z0 = w.samples.front().com.z();
  double lowest = z0, under = INFINITY, jerkless = 0;
  for (size_t k = 1; k + 1 < w.samples.size(); ++k) {
    const double z = w.samples[k].com.z();
    lowest = std::min(lowest, z);
    if (std::abs(w.samples[k].q[0] - 1.2) < 0.05) under = std::min(under, z0 - z);
    const double a = (w.samples[k + 1].com.z() - 2 * z + w.samples[k - 1].com.z()) / (w.dt * w.dt);
    jerkless = std::max(jerkless, std::abs(a));
  }
  EXPECT_GT(under, 0.02);
  EXPECT_GE(lowest, z0 - sc.walk.duck - 1e-6);
  EXPECT_LT(jerkless, 0.02 * 9.81);
  EXPECT_NEAR(w.samples.back().com.z(), z0, 1e-4);
}

// A user's own building: 122 links, doors opened through joints: (a double door's second
// leaf following the first by <mimic>), the walk from one room through two doors to another.
TEST(WalkPlanner, WalksThroughAGeneratedBuildingOfOverAHundredLinks) {
  scene::Scene sc = scene::loadScene(test::sourcePath("scenes/building.yaml"));
  ASSERT_GT(sc.obstacles.size(), 100u);
  sc.planner.seed = 3;
  sc.planner.max_samples = 50000;
  const collision::CollisionModel cm(sc.robot, sc.obstacles);
  const planning::Termination stop(INFINITY);
  const planning::SlidingResult r = planning::planSliding(sc, cm, {}, stop);
  ASSERT_EQ(r.status, planning::Status::kSolved) << r.message;
  const WalkPlan w = planWalk(cm, r.path, r.start, sc.walk, {}, stop);
  ASSERT_TRUE(w.ok) << w.message;
  EXPECT_GT(w.quality.straight_distance, 5.5);  // (2, 2) to (6, 6)
  const WalkCheck c = checkWalk(sc, cm, w.trajectory);
  EXPECT_TRUE(c.ok) << c.violation;
}

// The cluttered corridor, seed 11, planned with no clearance: the sliding path hugs an edge and
// the walk's sway meets it even at the shortest strides. Stage 1 is planned again keeping 5 mm, and
// that walk is sound. (Another seed may be needed here if the planner's draws change.) The path is
// left hugging the edge here; raiseClearance moves it off, and then the first walk is sound.
TEST(ScenePlanner, PlansStageOneAgainWithMoreRoomWhenTheWalkCollides) {
  scene::Scene sc = scene::loadScene(test::sourcePath("scenes/cluttered.yaml"));
  sc.planner.seed = 11;
  sc.planner.max_samples = 50000;
  sc.planner.clearance = 0;
  const collision::CollisionModel cm(sc.robot, sc.obstacles);
  const planning::Termination stop(INFINITY);
  planning::SlidingOptions o;  // the scene's clearance first, as where no roomy path is found
  o.room = 0;
  o.clearance.enabled = false;
  const ScenePlan p = planScene(sc, cm, true, stop, o);
  ASSERT_TRUE(p.ok(true)) << p.walk->message;
  EXPECT_EQ(p.replans, 1);
  EXPECT_DOUBLE_EQ(p.clearance, 0.005);
  EXPECT_GE(test::obstacleClearance(cm, p.sliding.path.configurations), 0.005 - 1e-9);
  EXPECT_GT(p.stage1_seconds, p.sliding.seconds);  // both attempts counted
  const WalkCheck c = checkWalk(sc, cm, p.walk->trajectory);
  EXPECT_TRUE(c.ok) << c.violation;
  EXPECT_EQ(p.report(11)["replans"], 1);
  o.clearance.enabled = true;
  const ScenePlan q = planScene(sc, cm, true, stop, o);
  ASSERT_TRUE(q.ok(true)) << q.walk->message;
  EXPECT_GT(q.sliding.stats.cleared, 0);
  EXPECT_EQ(q.replans, 0);
  EXPECT_TRUE(checkWalk(sc, cm, q.walk->trajectory).ok);
}

// The apartment as a user plans it (seed 13): stage 1 first looks for a path keeping room for the
// walk's sway (4 cm), finds one through the 0.9 m doorway, straightens its base and turns it
// toward its way. That walk is sound, needs no cut, and is faster than the one on the path kept
// 3 mm from the doorway's edge with the yaws it was found with.
TEST(ScenePlanner, KeepsRoomForTheWalkWhereThePassagesAllowIt) {
  scene::Scene sc = scene::loadScene(test::sourcePath("scenes/apartment.yaml"));
  sc.planner.seed = 13;
  sc.planner.max_samples = 50000;
  const collision::CollisionModel cm(sc.robot, sc.obstacles);
  const planning::Termination stop(INFINITY);
  const planning::SlidingOptions o;
  const ScenePlan p = planScene(sc, cm, true, stop, o);
  ASSERT_TRUE(p.ok(true)) << p.walk->message;
  EXPECT_DOUBLE_EQ(p.clearance, o.room);
  EXPECT_GT(p.sliding.stats.base_shortcuts, 0);
  EXPECT_GT(p.sliding.stats.turned, 0);
  EXPECT_GE(test::obstacleClearance(cm, p.sliding.path.configurations), o.room - 1e-9);
  EXPECT_EQ(p.replans, 0);
  EXPECT_EQ(p.walk->cuts, 0);
  const WalkCheck c = checkWalk(sc, cm, p.walk->trajectory);
  EXPECT_TRUE(c.ok) << c.violation;
  planning::SlidingOptions tight;
  tight.room = 0;
  tight.heading_share = 0;
  tight.face.enabled = false;
  tight.yaw_profile.enabled = false;
  const ScenePlan t = planScene(sc, cm, true, stop, tight);
  ASSERT_TRUE(t.ok(true)) << t.walk->message;
  EXPECT_LT(p.walk->trajectory.duration(), t.walk->trajectory.duration());
}

// Between the boxes of the cluttered corridor no path keeps 4 cm within the room budget when the
// search is not rooted in passages: stage 1 then takes the path at the scene's clearance,
// searched beside the roomy one on another core; it is the path that search finds alone, after
// it. That path too is turned toward its way where the obstacles allow.
TEST(ScenePlanner, PlansWithTheScenesClearanceWhereNoRoomyPathIsFound) {
  scene::Scene sc = scene::loadScene(test::sourcePath("scenes/cluttered.yaml"));
  sc.planner.max_samples = 50000;
  const collision::CollisionModel cm(sc.robot, sc.obstacles);
  planning::SlidingOptions o;
  o.room_samples = 300;
  o.passage_samples = 0;
  planning::Progress progress;
  const ScenePlan p =
      planScene(sc, cm, false, planning::Termination(INFINITY, nullptr, &progress), o);
  ASSERT_TRUE(p.ok(false)) << p.sliding.message;
  EXPECT_DOUBLE_EQ(p.clearance, sc.planner.clearance);
  // The progress counts both searches: it does not restart when the first gives up (polled, it
  // may miss the last few samples of each).
  EXPECT_GT(progress.samples, p.sliding.stats.work.samples);
  EXPECT_GE(progress.samples, o.room_samples);
  EXPECT_GT(p.sliding.stats.turned, 0);
  EXPECT_GE(p.stage1_seconds, p.sliding.seconds);
  EXPECT_GE(test::obstacleClearance(cm, p.sliding.path.configurations),
            sc.planner.clearance - 1e-9);
  o.search_beside = false;
  planning::Progress after;
  const ScenePlan alone =
      planScene(sc, cm, false, planning::Termination(INFINITY, nullptr, &after), o);
  ASSERT_TRUE(alone.ok(false)) << alone.sliding.message;
  EXPECT_TRUE(alone.sliding.path.configurations == p.sliding.path.configurations);
  EXPECT_EQ(alone.sliding.stats.work.samples, p.sliding.stats.work.samples);
  EXPECT_GT(after.samples, alone.sliding.stats.work.samples);
  EXPECT_GT(alone.stage1_seconds, alone.sliding.seconds);  // both searches, one after the other
}

// Rooted in the straight way's passages, the corridor's roomy search goes between the boxes where
// the plain one finds nothing: the path keeps the room; run beside the plain one or after it on
// one core, it is the same path.
TEST(ScenePlanner, TakesTheSearchRootedInPassagesWhereThePlainOneFindsNothing) {
  scene::Scene sc = scene::loadScene(test::sourcePath("scenes/cluttered.yaml"));
  const collision::CollisionModel cm(sc.robot, sc.obstacles);
  planning::SlidingOptions o;
  const ScenePlan p = planScene(sc, cm, false, planning::Termination(INFINITY), o);
  ASSERT_TRUE(p.ok(false)) << p.sliding.message;
  EXPECT_DOUBLE_EQ(p.clearance, o.room);
  EXPECT_GT(p.sliding.stats.passages_joined, 0);
  EXPECT_GE(test::obstacleClearance(cm, p.sliding.path.configurations), o.room - 1e-9);
  o.search_beside = false;
  const ScenePlan alone = planScene(sc, cm, false, planning::Termination(INFINITY), o);
  ASSERT_TRUE(alone.ok(false)) << alone.sliding.message;
  EXPECT_TRUE(alone.sliding.path.configurations == p.sliding.path.configurations);
}

TEST(WalkPlanner, ReportsProgressAndTheSmallestZmpMargin) {
  test::StraightPath sp(16);
  ASSERT_TRUE(sp.ok);
  const collision::CollisionModel cm(sp.m, {});
  planning::Progress progress;
  const planning::Termination stop(INFINITY, nullptr, &progress);
  const WalkPlan w =
      planWalk(cm, sp.path, sp.path.configurations.front(), scene::walkParameters(*sp.m), {}, stop);
  ASSERT_TRUE(w.ok) << w.message;
  EXPECT_EQ(progress.stage, 2);
  // Progress counts the samples made: one piece's, of which the walk ends before the last of
  // its settling time (trimStandingEnd).
  const long made = static_cast<long>(w.trajectory.samples.size());
  EXPECT_GE(progress.samples, made);
  EXPECT_LE(progress.samples,
            made + static_cast<long>(AnimationOptions().settle / w.trajectory.dt));
  EXPECT_EQ(progress.cuts, w.cuts);
  EXPECT_NEAR(w.trajectory.samples.back().q[0], 0.8, 1e-3);
  double smallest = INFINITY;
  for (const WalkSample& s : w.trajectory.samples)
    smallest = std::min(smallest, polygonMargin(supportPolygon(s, sp.m->feet[0].sole_size), s.zmp));
  EXPECT_NEAR(w.min_zmp_margin, smallest, 1e-12);
  EXPECT_GT(w.min_zmp_margin, 0);
}

}  // namespace
}  // namespace glissade::walk

namespace glissade::walk {
namespace {

// Cancel pressed from another thread (the app's GUI thread) at random moments of a plan, as the
// app plans (stage 1's two searches side by side, then the walk): both stages stop as cancelled,
// or the plan had already finished; never another status, never a half-made walk. The moments are
// seeded, so the run is repeatable; under a sanitizer, fewer.
TEST(WalkPlanner, CancelFromAnotherThreadStopsEitherStage) {
  scene::Scene sc = scene::loadScene(test::sourcePath("scenes/apartment.yaml"));
  sc.planner.max_samples = 50000;
  const collision::CollisionModel cm(sc.robot, sc.obstacles);
#ifdef GLISSADE_SANITIZED
  const int trials = 4;
#else
  const int trials = 12;
#endif
  std::mt19937_64 rng(7);
  std::uniform_int_distribution<int> moment_ms(0, 1500);
  int stopped = 0;
  for (int k = 0; k < trials; ++k) {
    std::atomic<bool> cancel{k == 0};  // the first before it starts: stopped on any machine
    planning::Progress progress;
    ScenePlan p;
    std::thread worker(
        [&] { p = planScene(sc, cm, true, planning::Termination(INFINITY, &cancel, &progress)); });
    std::this_thread::sleep_for(std::chrono::milliseconds(moment_ms(rng)));
    const int stage_seen = progress.stage;  // read while it runs, as the progress bar does
    cancel = true;
    worker.join();
    EXPECT_TRUE(stage_seen >= 0 && stage_seen <= 2);
    const planning::SlidingResult& r = p.sliding;
    const std::optional<WalkPlan>& w = p.walk;
    if (r.status == planning::Status::kCancelled) {
      ++stopped;
      EXPECT_FALSE(w.has_value());
      continue;
    }
    ASSERT_EQ(r.status, planning::Status::kSolved) << r.message;
    ASSERT_TRUE(w.has_value());
    if (w->status == planning::Status::kCancelled) {
      ++stopped;
      EXPECT_FALSE(w->ok);
    } else {
      EXPECT_TRUE(w->ok) << w->message;
    }
  }
  EXPECT_GT(stopped, 0);
}

}  // namespace
}  // namespace glissade::walk
