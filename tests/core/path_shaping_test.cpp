#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <random>

#include "core/constraints/stability.h"
#include "core/model/configuration.h"
#include "core/model/robot_loader.h"
#include "core/planning/face_travel.h"
#include "core/planning/path_check.h"
#include "core/planning/path_shaping.h"
#include "core/planning/raise_clearance.h"
#include "core/planning/shortcut.h"
#include "core/planning/walk_time.h"
#include "core/planning/yaw_profile.h"
#include "test_util.h"

namespace glissade::planning {
namespace {

// hrp2c crossing `length` of floor along x with base yaw `yaw`, its base at y = lateral(x), its
// configurations 5 cm apart and projected onto the stability manifold; `extra` adds obstacles.
struct Strip {
  Strip(const std::string& name, double length, double yaw,
        const std::function<double(double)>& lateral, const std::string& extra = "") {
    const std::string end = std::to_string(length), turn = std::to_string(yaw);
    const std::string dir = test::tempDir(name);
    scene = scene::loadScene(test::writeFile(
        dir + "/floor.yaml", "robot: " + test::robotProfile() + "\nstart: {base: [0, " +
                                 std::to_string(lateral(0)) + ", " + turn + "]}\ngoal: {base: [" +
                                 end + ", " + std::to_string(lateral(length)) + ", " + turn +
                                 "]}\nplanner: {bounds: [-0.5, -1, " +
                                 std::to_string(length + 0.5) + ", 1]}\n" + extra));
    cm = std::make_unique<collision::CollisionModel>(scene.robot, scene.obstacles);
    const model::RobotModel& m = *scene.robot;
    mf = std::make_unique<Manifold>(
        *cm, std::vector<constraints::Level>{
                 {constraints::staticStability(m, scene.start_configuration), true}});
    const int n = static_cast<int>(std::lround(length / 0.05));
    for (int i = 0; i <= n; ++i) {
      Eigen::VectorXd q = m.halfSittingAt(0.05 * i, lateral(0.05 * i), yaw);
      EXPECT_TRUE(mf->project(q));
      path.configurations.push_back(q);
    }
    path.configurations.front() = scene.start_configuration;
    path.configurations.back() = m.halfSittingAt(length, lateral(length), yaw);
    EXPECT_TRUE(mf->project(path.configurations.back()));
  }
  double yawAt(double x) const {  // of the configuration nearest x
    return model::baseYaw(path.configurations[static_cast<size_t>(std::lround(x / 0.05))]);
  }
  // Largest yaw change between neighbours over the base's travel between them (rad/m).
  double largestTurnRate() const {
    double rate = 0;
    for (size_t k = 1; k < path.size(); ++k) {
      const auto &a = path.configurations[k - 1], &b = path.configurations[k];
      const double turn = std::remainder(model::baseYaw(b) - model::baseYaw(a), 2 * M_PI);
      rate = std::max(rate, std::abs(turn) / (b.head<2>() - a.head<2>()).norm());
    }
    return rate;
  }
  double baseLength() const {
    return model::baseArc(path.configurations, 0, static_cast<int>(path.size()) - 1).back();
  }
  PathCheck check() {
    computeParameter(*scene.robot, path);
    return checkSlidingPath(scene, *cm, path);
  }
  // Stable (residuals within 1e-4) and collision-free under the independent check.
  void expectSound() {
    const PathCheck c = check();
    EXPECT_TRUE(c.ok) << c.violation;
    EXPECT_LE(c.max_residual, 1e-4);
  }
  scene::Scene scene;
  std::unique_ptr<collision::CollisionModel> cm;
  std::unique_ptr<Manifold> mf;
  SlidingPath path;
};

// Sideways: yaw pi/2 on the line y = 0.
struct Sideways : Strip {
  Sideways(const std::string& name, double length, const std::string& extra = "")
      : Strip(
            name, length, M_PI / 2, [](double) { return 0.0; }, extra) {}
};

// On an open floor the middle turns to face +x; the ends stay; the path stays stable and
// collision-free under the independent check; the quarter turn at each end ramps in at no more
// than turn_rate over the base's way (1.05 m of it).
TEST(FaceTravel, TurnsASidewaysPathToFaceItsWay) {
  Sideways p("face_open", 3.2);
  const auto before = p.path.configurations;
  ASSERT_TRUE(p.check().ok);
  const int turned = faceTravel(*p.mf, p.path.configurations, {}, Termination(INFINITY));
  EXPECT_GT(turned, 50);
  EXPECT_EQ(p.path.configurations.front(), before.front());
  EXPECT_EQ(p.path.configurations.back(), before.back());
  for (double x : {1.2, 1.6, 2.0}) EXPECT_NEAR(p.yawAt(x), 0.0, 0.02) << "x " << x;
  EXPECT_GT(p.yawAt(0.5), 0.5);  // still ramping in
  EXPECT_LE(p.largestTurnRate(), FaceTravelOptions{}.turn_rate + 1e-6);
  p.expectSound();
  for (size_t k = 1; k < p.path.size(); ++k) {  // nothing but the yaw changes
    EXPECT_NEAR(p.path.configurations[k][0], before[k][0], 1e-12);
    EXPECT_EQ(p.path.configurations[k].tail(p.scene.robot->nq - 7),
              before[k].tail(p.scene.robot->nq - 7));
  }
}

// A post at shoulder height beside the middle of the way: turned to face +x there, the robot's
// shoulders (0.59 m across) would reach it, so the robot stays sideways beside it and comes no
// closer to it than it was or than room; away from it, it turns.
TEST(FaceTravel, StaysSidewaysWhereTurningWouldApproachAnObstacle) {
  Sideways p(
      "face_post", 4.8,
      "environment:\n  - {name: post, box: [0.2, 0.1, 1.8], pose: {xyz: [2.4, 0.32, 0.9]}}\n");
  const double before = test::obstacleClearance(*p.cm, p.path.configurations);
  ASSERT_GT(before, 0.08);
  ASSERT_TRUE(p.check().ok);
  faceTravel(*p.mf, p.path.configurations, {}, Termination(INFINITY));
  EXPECT_GT(p.yawAt(2.4), 1.2);
  auto least = [&](double from, double to) {
    double y = INFINITY;
    for (double x = from; x <= to; x += 0.05) y = std::min(y, std::abs(p.yawAt(x)));
    return y;
  };
  EXPECT_LT(least(0.6, 1.6), 0.3);
  EXPECT_LT(least(3.2, 4.2), 0.3);
  EXPECT_LE(p.largestTurnRate(), FaceTravelOptions{}.turn_rate + 1e-6);
  EXPECT_GE(test::obstacleClearance(*p.cm, p.path.configurations),
            std::min(FaceTravelOptions{}.room, before) - 1e-9);
  const PathCheck c = p.check();
  EXPECT_TRUE(c.ok) << c.violation;
}

// Disabled, or a path too short to have a middle: unchanged.
TEST(FaceTravel, LeavesThePathAloneWhenDisabled) {
  Sideways p("face_off", 1.0);
  const auto before = p.path.configurations;
  FaceTravelOptions o;
  o.enabled = false;
  EXPECT_EQ(faceTravel(*p.mf, p.path.configurations, o, Termination(INFINITY)), 0);
  EXPECT_EQ(p.path.configurations, before);
  std::vector<Eigen::VectorXd> two(before.begin(), before.begin() + 2);
  EXPECT_EQ(faceTravel(*p.mf, two, {}, Termination(INFINITY)), 0);
}

// The walk time of the path by the gait's rates.
double walkSeconds(const Strip& p) {
  return walkTime(walkRates(p.scene.walk), p.path.configurations);
}

// On an open floor the middle of a sideways path turns to face +x, for a walk several times
// quicker by the gait's rates; the ends, positions and joints stay; the path stays sound; the same
// path comes out again.
TEST(YawProfile, TurnsASidewaysPathToFaceItsWay) {
  std::vector<Eigen::VectorXd> first;
  for (int run = 0; run < 2; ++run) {
    Sideways p("yaw_open", 3.2);
    const auto before = p.path.configurations;
    const double seconds = walkSeconds(p);
    const int turned = profileYaws(*p.mf, p.path.configurations, walkRates(p.scene.walk), {},
                                   Termination(INFINITY));
    EXPECT_GT(turned, 50);
    EXPECT_LT(walkSeconds(p), 0.5 * seconds);
    EXPECT_EQ(p.path.configurations.front(), before.front());
    EXPECT_EQ(p.path.configurations.back(), before.back());
    // Within a candidate's 0.2 rad: a step askew within the gait's bounds advances as far, and
    // the turn at each end, at the yaw rate, is the walk's slowest part.
    for (double x : {1.2, 1.6, 2.0}) EXPECT_NEAR(p.yawAt(x), 0.0, 0.2) << "x " << x;
    for (size_t k = 1; k < p.path.size(); ++k) {
      EXPECT_EQ(p.path.configurations[k].head<3>(), before[k].head<3>());
      EXPECT_EQ(p.path.configurations[k].tail(p.scene.robot->nq - 7),
                before[k].tail(p.scene.robot->nq - 7));
    }
    p.expectSound();
    if (run == 0)
      first = p.path.configurations;
    else
      EXPECT_EQ(p.path.configurations, first);
  }
}

// Walls 0.56 m apart over 0.8 m of a 4.8 m sideways way: the robot's shoulders (0.59 m) do not
// fit between them facing +x, so it sidesteps between them and turns to face its way on the
// open floor either side, where that is quicker; it keeps min(room, its clearance) from the walls.
TEST(YawProfile, SidestepsOnlyWhereTheWayIsTooNarrowToTurn) {
  const std::string walls =
      "environment:\n"
      "  - {name: left, box: [0.8, 0.1, 1.8], pose: {xyz: [2.4, 0.33, 0.9]}}\n"
      "  - {name: right, box: [0.8, 0.1, 1.8], pose: {xyz: [2.4, -0.33, 0.9]}}\n";
  Sideways p("yaw_walls", 4.8, walls);
  const double clearance = test::obstacleClearance(*p.cm, p.path.configurations);
  ASSERT_GT(clearance, 0.05);
  const double seconds = walkSeconds(p);
  profileYaws(*p.mf, p.path.configurations, walkRates(p.scene.walk), {}, Termination(INFINITY));
  EXPECT_LT(walkSeconds(p), seconds);
  for (double x : {2.2, 2.4, 2.6}) EXPECT_NEAR(p.yawAt(x), M_PI / 2, 0.25) << "x " << x;
  for (double x : {0.9, 3.9}) EXPECT_NEAR(p.yawAt(x), 0.0, 0.25) << "x " << x;
  EXPECT_GE(test::obstacleClearance(*p.cm, p.path.configurations),
            std::min(YawProfileOptions{}.room, clearance) - 1e-9);
  p.expectSound();
}

// Disabled, or a path too short to have a middle: unchanged.
TEST(YawProfile, LeavesThePathAloneWhenDisabled) {
  Sideways p("yaw_off", 1.0);
  const auto before = p.path.configurations;
  YawProfileOptions o;
  o.enabled = false;
  const WalkRates r = walkRates(p.scene.walk);
  EXPECT_EQ(profileYaws(*p.mf, p.path.configurations, r, o, Termination(INFINITY)), 0);
  EXPECT_EQ(p.path.configurations, before);
  std::vector<Eigen::VectorXd> two(before.begin(), before.begin() + 2);
  EXPECT_EQ(profileYaws(*p.mf, two, r, {}, Termination(INFINITY)), 0);
}

// A base weaving +-0.3 m across an open floor, facing +x: the first try joins the ends, so every
// base comes onto the line between them; yaw and joints stay, and the path stays stable and
// collision-free under the independent check.
TEST(StraightenBase, PutsAWeavingBaseOnAStraightLine) {
  Strip p("straighten_open", 3.2, 0, [](double x) { return 0.3 * std::sin(2 * M_PI * x / 1.6); });
  const auto before = p.path.configurations;
  const double length = p.baseLength();
  ASSERT_GT(length, 3.8);
  std::mt19937_64 rng(1);
  EXPECT_GE(straightenBase(*p.mf, p.path.configurations, 10, 0.08, rng, Termination(INFINITY)), 1);
  EXPECT_NEAR(p.baseLength(), 3.2, 1e-6);
  for (size_t k = 0; k < p.path.size(); ++k) {
    EXPECT_NEAR(p.path.configurations[k][1], 0.0, 1e-6) << k;
    EXPECT_NEAR(model::baseYaw(p.path.configurations[k]), 0.0, 1e-9) << k;
    EXPECT_EQ(p.path.configurations[k].tail(p.scene.robot->nq - 7),
              before[k].tail(p.scene.robot->nq - 7));
  }
  p.expectSound();
}

// The base detours 0.6 m round a post standing on the line between its ends (0.8 m ramps, 0.8 m
// level beside the post): the chord is blocked, so only the detour's corners are cut. The way
// gets shorter, it still goes round the post, and no configuration comes closer to it than
// min(room, its clearance before).
TEST(StraightenBase, ShortensOnlyWhatTheObstaclesAllow) {
  auto detour = [](double x) {
    return 0.6 * std::clamp((1.6 - std::abs(x - 1.6)) / 0.8, 0.0, 1.0);
  };
  Strip p("straighten_post", 3.2, 0, detour,
          "environment:\n  - {name: post, box: [0.2, 0.2, 1.8], pose: {xyz: [1.6, 0, 0.9]}}\n");
  const double before = test::obstacleClearance(*p.cm, p.path.configurations);
  const double length = p.baseLength();
  ASSERT_TRUE(p.check().ok);
  std::mt19937_64 rng(1);
  EXPECT_GE(straightenBase(*p.mf, p.path.configurations, 60, 0.08, rng, Termination(INFINITY)), 1);
  EXPECT_LT(p.baseLength(), length - 0.05);
  EXPECT_GT(p.path.configurations[p.path.size() / 2][1], 0.3);  // still round the post
  EXPECT_GE(test::obstacleClearance(*p.cm, p.path.configurations), std::min(0.08, before) - 1e-9);
  const PathCheck c = p.check();
  EXPECT_TRUE(c.ok) << c.violation;
}

// The same detour shortened whole: keeping room for the walk, no shortcut comes nearer the post
// than min(room, what the detour kept); keeping none, they do.
TEST(ShortcutPath, KeepsTheRoomItsStretchKept) {
  auto detour = [](double x) {
    return 0.6 * std::clamp((1.6 - std::abs(x - 1.6)) / 0.8, 0.0, 1.0);
  };
  const std::string post =
      "environment:\n  - {name: post, box: [0.2, 0.2, 1.8], pose: {xyz: [1.6, 0, 0.9]}}\n";
  for (const double room : {0.0, 0.1}) {
    Strip p("shortcut_post", 3.2, 0, detour, post);
    const double before = test::obstacleClearance(*p.cm, p.path.configurations);
    ASSERT_GT(before, 0.1);
    computeParameter(*p.scene.robot, p.path);
    const double s_before = p.path.length();
    std::mt19937_64 rng(1);
    EXPECT_GE(shortcutPath(*p.mf, p.path.configurations, 300, room, rng, Termination(INFINITY)), 1);
    computeParameter(*p.scene.robot, p.path);
    EXPECT_LT(p.path.length(), s_before - 0.1);
    const double after = test::obstacleClearance(*p.cm, p.path.configurations);
    if (room > 0)
      EXPECT_GE(after, room - 1e-9);
    else
      EXPECT_LT(after, 0.1);
    const PathCheck c = p.check();
    EXPECT_TRUE(c.ok) << c.violation;
  }
}

// hrp2c's limbs: the chest, the head and each arm, a group each, named alike; no leg joint, and
// not the hands, which the profile locks.
TEST(StraightenLimbs, GroupsTheUpperBodyByLimb) {
  const model::RobotModelPtr m = model::loadRobot(test::robotProfile());
  const auto groups = limbGroups(*m);
  ASSERT_EQ(groups.size(), 4u);
  std::vector<size_t> sizes;
  for (const auto& g : groups) {
    sizes.push_back(g.size());
    const std::string limb = m->q_names[g[0]].substr(0, m->q_names[g[0]].find('_'));
    for (int i : g) {
      EXPECT_EQ(m->q_names[i].substr(0, limb.size()), limb) << m->q_names[i];
      EXPECT_EQ(m->q_names[i].find("LEG"), std::string::npos) << m->q_names[i];
    }
  }
  std::sort(sizes.begin(), sizes.end());
  EXPECT_EQ(sizes, (std::vector<size_t>{2, 2, 6, 6}));
}

// Walking forward on an open floor, the right arm swings up 0.6 rad and back down: the first
// try for its group joins the path's ends, so the arm holds still; the base barely moves (the
// projection only makes up for the arm's mass), and the path stays stable and collision-free.
TEST(StraightenLimbs, PutsAWanderingArmOnAStraightLine) {
  Strip p("limbs_open", 1.6, 0, [](double) { return 0.0; });
  const model::RobotModel& m = *p.scene.robot;
  const int shoulder = static_cast<int>(
      std::find(m.q_names.begin(), m.q_names.end(), "RARM_JOINT0") - m.q_names.begin());
  ASSERT_LT(shoulder, m.nq);
  auto& path = p.path.configurations;
  for (size_t k = 1; k + 1 < path.size(); ++k) {
    path[k][shoulder] -= 0.6 * std::sin(M_PI * static_cast<double>(k) / (path.size() - 1));
    ASSERT_TRUE(p.mf->project(path[k]));
  }
  ASSERT_TRUE(p.check().ok);
  const auto before = path;
  std::mt19937_64 rng(1);
  EXPECT_GE(straightenLimbs(*p.mf, path, 4, 0.08, rng, Termination(INFINITY)), 1);
  for (size_t k = 0; k < path.size(); ++k) {
    EXPECT_NEAR(path[k][shoulder], path[0][shoulder], 5e-3) << k;  // projection's share: 1.4e-3
    EXPECT_LT((path[k].head<2>() - before[k].head<2>()).norm(), 0.02) << k;
  }
  p.expectSound();
}

// Facing +x past a post just beside its left arm: the bases near the post move to the right
// on the floor until the robot keeps room from it, the shifts fading out along the way; yaw and
// joints stay, the ends stay, and the path stays stable and collision-free.
TEST(RaiseClearance, MovesThePathAwayFromAPostBesideIt) {
  Strip p(
      "clear_post", 3.2, 0, [](double) { return 0.0; },
      "environment:\n  - {name: post, box: [0.2, 0.1, 1.8], pose: {xyz: [1.6, 0.435, 0.9]}}\n");
  const auto before = p.path.configurations;
  const double near = test::obstacleClearance(*p.cm, before);
  ASSERT_GT(near, 0.005);
  ASSERT_LT(near, 0.015);
  ASSERT_TRUE(p.check().ok);
  const RaiseClearanceOptions o;
  EXPECT_GT(raiseClearance(*p.mf, p.path.configurations, o, Termination(INFINITY)), 0);
  // Averaged with their neighbours' smaller shifts, those nearest the post fall a little short.
  EXPECT_GT(test::obstacleClearance(*p.cm, p.path.configurations), near + 0.015);
  EXPECT_EQ(p.path.configurations.front(), before.front());
  EXPECT_EQ(p.path.configurations.back(), before.back());
  for (size_t k = 0; k < p.path.size(); ++k) {
    const Eigen::VectorXd& q = p.path.configurations[k];
    EXPECT_LE(q[1], 1e-12) << k;  // away from the post, never toward it
    EXPECT_NEAR(model::baseYaw(q), 0.0, 1e-9) << k;
    EXPECT_EQ(q.tail(p.scene.robot->nq - 7), before[k].tail(p.scene.robot->nq - 7)) << k;
  }
  p.expectSound();
}

// A bar across the way just over the head: a shift on the floor gains nothing there, so nothing
// moves; nor does anything on an open floor.
TEST(RaiseClearance, LeavesAlonePathsAShiftCannotHelp) {
  Strip bar(
      "clear_bar", 2.0, 0, [](double) { return 0.0; },
      "environment:\n  - {name: bar, box: [0.06, 1.6, 0.06], pose: {xyz: [1.0, 0, 1.54]}}\n");
  ASSERT_LT(test::obstacleClearance(*bar.cm, bar.path.configurations),
            RaiseClearanceOptions{}.room);
  const auto before = bar.path.configurations;
  EXPECT_EQ(raiseClearance(*bar.mf, bar.path.configurations, {}, Termination(INFINITY)), 0);
  EXPECT_EQ(bar.path.configurations, before);
  Strip open("clear_open", 1.0, 0, [](double) { return 0.0; });
  const auto free = open.path.configurations;
  EXPECT_EQ(raiseClearance(*open.mf, open.path.configurations, {}, Termination(INFINITY)), 0);
  EXPECT_EQ(open.path.configurations, free);
}

// The passes together, on a base that weaves sideways round a post: the shaped path keeps its
// ends, gets shorter, turns toward its way where the post leaves room, keeps the room the detour
// kept from the post and is sound under the independent check; each pass says what it did, and the
// same seed shapes it the same way again.
TEST(ShapePath, ShortensTurnsAndKeepsThePathSound) {
  auto detour = [](double x) {
    return 0.6 * std::clamp((1.6 - std::abs(x - 1.6)) / 0.8, 0.0, 1.0);
  };
  const std::string post =
      "environment:\n  - {name: post, box: [0.2, 0.2, 1.8], pose: {xyz: [1.6, 0, 0.9]}}\n";
  std::vector<Eigen::VectorXd> first;
  for (int run = 0; run < 2; ++run) {
    Strip p("shape_path", 3.2, M_PI / 2, detour, post);
    const auto before = p.path.configurations;
    const double length = p.baseLength();
    const double room = std::min(0.08, test::obstacleClearance(*p.cm, before));
    std::mt19937_64 rng(1);
    SlidingStats stats;
    shapePath(*p.mf, p.path.configurations, {}, walkRates(p.scene.walk), rng, Termination(INFINITY),
              stats);
    EXPECT_EQ(p.path.configurations.front(), before.front());
    EXPECT_EQ(p.path.configurations.back(), before.back());
    EXPECT_LT(p.baseLength(), length - 0.05);
    EXPECT_GE(stats.shortcuts + stats.base_shortcuts, 1);
    EXPECT_GE(stats.turned, 1);
    double least = M_PI;  // the yaw off its way, +x, where it faces its way most
    for (const auto& q : p.path.configurations)
      least = std::min(least, std::abs(model::baseYaw(q)));
    EXPECT_LT(least, M_PI / 4);
    EXPECT_GE(test::obstacleClearance(*p.cm, p.path.configurations), room - 1e-9);
    p.expectSound();
    if (run == 0)
      first = p.path.configurations;
    else
      EXPECT_EQ(p.path.configurations, first);
  }
}

}  // namespace
}  // namespace glissade::planning
