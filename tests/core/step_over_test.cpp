// Stepping over what lies on the floor: what the legs can cross (model/step_over.h), which
// obstacles are steppable, stage 1 letting the lower legs through them, square crossings,
// footsteps kept off them, swings over them, the certified walk, and the early error where the
// feet can pass nothing.
#include <gtest/gtest.h>

#include <cmath>

#include "core/collision/floor_outline.h"
#include "core/collision/queries.h"
#include "core/model/kinematics.h"
#include "core/model/polygon.h"
#include "core/model/step_over.h"
#include "core/scene/scene.h"
#include "core/scene/scene_writer.h"
#include "core/walk/scene_planner.h"
#include "core/walk/step_overs.h"
#include "core/walk/swing_foot.h"
#include "core/walk/walk_check.h"
#include "test_util.h"

namespace glissade::walk {
namespace {

model::Polygon square(double x, double y, double half) {
  return {{x - half, y - half}, {x + half, y - half}, {x + half, y + half}, {x - half, y + half}};
}

TEST(Polygon, DistanceOverlapAndNarrowestWidth) {
  EXPECT_NEAR(model::polygonDistance(square(0, 0, 0.5), square(1.3, 0, 0.5)), 0.3, 1e-12);
  EXPECT_NEAR(model::polygonDistance(square(0, 0, 0.5), square(1.3, 1.4, 0.5)),
              std::hypot(0.3, 0.4), 1e-12);
  EXPECT_EQ(model::polygonDistance(square(0, 0, 0.5), square(0.9, 0.2, 0.5)), 0);
  EXPECT_EQ(model::polygonDistance(square(0, 0, 0.5), square(0, 0, 0.1)), 0);  // inside
  // A 0.1 by 1 strip turned by 0.3 rad: its narrowest width is 0.1 whatever its turn.
  std::vector<Eigen::Vector2d> strip;
  for (const auto& p : square(0, 0, 0.5))
    strip.push_back(Eigen::Rotation2Dd(0.3) * Eigen::Vector2d(0.1 * p.x(), p.y()));
  EXPECT_NEAR(model::minimumWidth(model::convexHull2d(strip)), 0.1, 1e-12);
}

TEST(StepOver, TheLegsCrossLowAndShallowThingsAndLessAsTheyRise) {
  const scene::Scene sc = scene::loadScene(test::sourcePath("scenes/doorstep.yaml"));
  const model::StepOver& so = sc.step_over;
  const double sole = sc.robot->feet[0].sole_size.x();
  EXPECT_GT(so.lift, 0.1);
  EXPECT_GT(so.height, 0.03);
  EXPECT_LE(so.height, 0.6 * so.lift + 1e-12);
  // A crossing lands a sole and more ahead, never farther than two legs span.
  EXPECT_GT(so.reach(0.05), sole + 2 * so.margin);
  EXPECT_LT(so.reach(0.02), 2 * model::legLength(*sc.robot));
  for (size_t i = 1; i < so.lifts.size(); ++i) EXPECT_LE(so.reaches[i], so.reaches[i - 1] + 1e-12);
  EXPECT_NEAR(so.depth(0.04), so.reach(0.04 + so.clearance) - sole - 2 * so.margin, 1e-12);
  EXPECT_EQ(so.reach(so.lifts.back() + 0.01), 0);
}

TEST(Steppable, BySizeUnlessTheSceneSays) {
  const std::string dir = test::tempDir("steppable");
  const std::string robot = test::robotProfile();
  const std::string path = test::writeFile(dir + "/floor.yaml", "robot: " + robot + R"(
environment:
  - { name: sill, box: [0.08, 0.9, 0.03], pose: { xyz: [0.5, 0, 0.015] } }
  - { name: crate, box: [0.3, 0.4, 0.3], pose: { xyz: [1.5, 0, 0.15] } }
  - { name: mat, box: [0.8, 0.9, 0.02], pose: { xyz: [2.5, 0, 0.01] } }
  - { name: kept, box: [0.08, 0.9, 0.03], pose: { xyz: [3.5, 0, 0.015] }, steppable: false }
  - { name: pipe, cylinder: { radius: 0.3, length: 0.05 }, pose: { xyz: [4.5, 0, 0.4] }, steppable: true }
start: { base: [0, 0, 0] }
goal: { base: [5, 0, 0] }
)");
  scene::Scene sc = scene::loadScene(path);
  std::map<std::string, bool> steppable;
  for (const auto& o : sc.obstacles) steppable[o.name] = o.steppable;
  EXPECT_TRUE(steppable["sill"]);
  EXPECT_FALSE(steppable["crate"]);  // too high
  EXPECT_FALSE(steppable["mat"]);    // too deep to cross in a step
  EXPECT_FALSE(steppable["kept"]);   // the scene says so
  EXPECT_TRUE(steppable["pipe"]);
  // The key survives a save.
  scene::saveScene(sc, dir + "/saved.yaml");
  const scene::Scene again = scene::loadScene(dir + "/saved.yaml");
  for (const auto& o : again.obstacles) EXPECT_EQ(o.steppable, steppable[o.name]) << o.name;
}

TEST(Steppable, StageOneLetsOnlyTheLowerLegsThroughIt) {
  const scene::Scene sc = scene::loadScene(test::sourcePath("scenes/doorstep.yaml"));
  const collision::CollisionModel cm(sc.robot, sc.obstacles);
  const auto stepping = cm.steppingOver();
  ASSERT_NE(stepping, nullptr);
  const model::RobotModel& m = *sc.robot;
  model::RobotData d(m);
  // Standing on the sill: the full model sees the feet in it, stage 1's does not.
  model::forwardKinematics(m, d, m.halfSittingAt(0, 0, 0));
  collision::CollisionData full(cm), sliding(*stepping);
  collision::updatePlacements(cm, d, full);
  collision::updatePlacements(*stepping, d, sliding);
  std::vector<collision::Contact> contacts;
  EXPECT_TRUE(collision::inCollision(cm, full, &contacts));
  for (const auto& c : contacts) EXPECT_EQ(c.second, "sill");
  EXPECT_FALSE(collision::inCollision(*stepping, sliding));
  EXPECT_GT(collision::minimumDistance(*stepping, sliding, false).distance, 0);
  // Only the feet and shins are let through, and only the sill.
  const std::vector<bool> left = model::lowerLeg(m, model::kLeft),
                          right = model::lowerLeg(m, model::kRight);
  for (size_t g = 0; g < cm.geometries().size(); ++g)
    for (size_t k = 0; k < cm.obstacles().size(); ++k) {
      const int l = cm.geometries()[g].link;
      const bool expected = (left[l] || right[l]) && cm.obstacles()[k].name == "sill";
      EXPECT_EQ(stepping->skips(static_cast<int>(g), static_cast<int>(k)), expected)
          << m.links[l].name << " - " << cm.obstacles()[k].name;
    }
  EXPECT_FALSE(left[m.jointLink("LLEG_JOINT2")]);  // the thigh
}

TEST(CrossingSwing, RisesInPlaceCrossesAtItsHeightAndComesDownInPlace) {
  Footprint a, b;
  b.x = 0.4;
  b.y = 0.02;
  b.yaw = 0.1;
  const double h = 0.08, rise = 0.25;
  auto at = [&](double u) {
    const Eigen::Isometry3d pose = crossingPose(a, b, h, rise, u);
    return Eigen::Vector3d(pose.translation());
  };
  for (double tau = 0; tau <= 1; tau += 0.01) {
    const Eigen::Vector3d p = at(tau);
    if (tau <= rise) {
      EXPECT_NEAR(p.head<2>().norm(), 0, 1e-12) << tau;
    }
    if (tau >= 1 - rise) {
      EXPECT_NEAR((p.head<2>() - Eigen::Vector2d(b.x, b.y)).norm(), 0, 1e-12) << tau;
    }
    if (tau >= rise && tau <= 1 - rise) {
      EXPECT_NEAR(p.z(), h, 1e-12) << tau;
    }
    // C1: the velocity by differences is continuous.
    const double e = 1e-5;
    if (tau > 2 * e && tau < 1 - 2 * e) {
      const Eigen::Vector3d v0 = (at(tau) - at(tau - e)) / e, v1 = (at(tau + e) - at(tau)) / e;
      EXPECT_LT((v1 - v0).norm(), 1e-2) << tau;
    }
  }
  const double e = 1e-6;  // at rest at lift-off
  EXPECT_LT((at(e) - at(0)).norm() / e, 1e-6);
}

// The doorstep scene planned once for the tests below.
struct Doorstep : ::testing::Test {
  static void SetUpTestSuite() {
    sc_ = new scene::Scene(scene::loadScene(test::sourcePath("scenes/doorstep.yaml")));
    cm_ = new collision::CollisionModel(sc_->robot, sc_->obstacles);
    plan_ = new ScenePlan(planScene(*sc_, *cm_, true, planning::Termination(60)));
  }
  static void TearDownTestSuite() {
    delete plan_;
    delete cm_;
    delete sc_;
  }
  static scene::Scene* sc_;
  static collision::CollisionModel* cm_;
  static ScenePlan* plan_;
};
scene::Scene* Doorstep::sc_ = nullptr;
collision::CollisionModel* Doorstep::cm_ = nullptr;
ScenePlan* Doorstep::plan_ = nullptr;

TEST_F(Doorstep, PlansAWalkOverTheSillThatVerifies) {
  ASSERT_TRUE(plan_->ok(true)) << plan_->sliding.message << " / "
                               << (plan_->walk ? plan_->walk->message : "");
  EXPECT_EQ(plan_->sliding.stats.squared, 1);
  const WalkCheck c = checkWalk(*sc_, *cm_, plan_->walk->trajectory);
  ASSERT_TRUE(c.ok) << c.violation;
  EXPECT_GE(c.step_over_clearance.distance, 0.02);
  EXPECT_EQ(c.step_over_clearance.second, "sill");
  EXPECT_GT(c.max_com_height, 0.5 * sc_->step_over.drop);  // it sank to cross
}

TEST_F(Doorstep, FootprintsKeepOffTheSillAndEachFootSwingsOverItOnce) {
  ASSERT_TRUE(plan_->ok(true));
  const StepOvers over = stepOvers(*cm_);
  ASSERT_EQ(over.outlines.size(), 1u);
  const Eigen::Vector2d sole = sc_->robot->feet[0].sole_size;
  int crossings[2] = {0, 0};
  for (const Step& st : plan_->walk->trajectory.steps) {
    for (const Footprint* f : {&st.from, &st.to}) {
      const auto c = f->corners(sole);
      EXPECT_GE(model::polygonDistance({c.begin(), c.end()}, over.outlines[0]),
                over.legs.margin - 1e-6);
    }
    if (st.rise <= 0) continue;
    ++crossings[st.to.side];
    // Wherever the swing sole is over the sill, it is its clearance above the top.
    for (double tau = 0; tau <= 1; tau += 0.005) {
      const Eigen::Isometry3d p = swingPose(st, tau);
      const Footprint at = Footprint::fromSole(p, st.to.side);
      const auto c = at.corners(sole);
      if (model::polygonDistance({c.begin(), c.end()}, over.outlines[0]) > 0) continue;
      EXPECT_GE(p.translation().z(), over.tops[0] + over.legs.clearance - 1e-9) << tau;
    }
  }
  EXPECT_EQ(crossings[0], 1);
  EXPECT_EQ(crossings[1], 1);
}

// The first foot crosses from where its last step put it, the other foot's at the sill's edge
// within its reach: no shuffle of a few centimetres to come alongside first. A crossing swing
// longer than the legs' reach takes longer, no faster than one of the reach (a fast one, from
// behind the other foot, overloads the swinging ankle in simulation).
TEST_F(Doorstep, TheFirstCrossingFollowsAFullStepNotAShuffle) {
  ASSERT_TRUE(plan_->ok(true));
  const auto& steps = plan_->walk->trajectory.steps;
  const StepOvers over = stepOvers(*cm_, &sc_->step_over);
  const double reach = over.legs.reachOver(over.tops[0]);
  const double nominal = AnimationOptions{}.crossing_time * sc_->walk.single_support;
  for (const Step& st : steps) {
    if (st.rise <= 0) continue;
    const double length = std::hypot(st.to.x - st.from.x, st.to.y - st.from.y);
    EXPECT_LE(length / (st.t_land - st.t_lift), reach / nominal + 1e-9);
  }
  size_t first = 0;
  while (first < steps.size() && steps[first].rise <= 0) ++first;
  ASSERT_GT(first, 0u);
  ASSERT_LT(first + 1, steps.size());
  EXPECT_GT(steps[first + 1].rise, 0);  // the other foot crosses next
  const Step& before = steps[first - 1];
  EXPECT_GT(std::hypot(before.to.x - before.from.x, before.to.y - before.from.y), 0.1);
  EXPECT_NE(before.to.side, steps[first].to.side);
}

TEST(FloorWay, NamesWhatTheFeetCannotPassBeforeAnySearch) {
  const std::string dir = test::tempDir("floor_way");
  auto corridor = [&](const std::string& name, const std::string& across) {
    return test::writeFile(dir + "/" + name + ".yaml", "robot: " + test::robotProfile() + R"(
environment:
  - { name: wall_left, box: [4, 0.1, 2.2], pose: { xyz: [0, 0.65, 1.1] } }
  - { name: wall_right, box: [4, 0.1, 2.2], pose: { xyz: [0, -0.65, 1.1] } }
  - )" + across + R"(
start: { base: [-1.2, 0, 0] }
goal: { base: [1.2, 0, 0] }
planner: { seed: 1, timeout: 60, bounds: [-1.8, -0.5, 1.8, 0.5] }
)");
  };
  struct Case {
    std::string file, name, why;
  };
  for (const Case& c :
       {Case{
            corridor("high", "{ name: crate, box: [0.3, 1.2, 0.32], pose: { xyz: [0, 0, 0.16] } }"),
            "'crate'", "higher than"},
        Case{
            corridor("deep", "{ name: cover, box: [0.3, 1.2, 0.04], pose: { xyz: [0, 0, 0.02] } }"),
            "'cover'", "deep"}}) {
    const scene::Scene sc = scene::loadScene(c.file);
    const collision::CollisionModel cm(sc.robot, sc.obstacles);
    const ScenePlan p = planScene(sc, cm, false, planning::Termination(60));
    EXPECT_EQ(p.sliding.status, planning::Status::kFailed);
    EXPECT_NE(p.sliding.message.find(c.name), std::string::npos) << p.sliding.message;
    EXPECT_NE(p.sliding.message.find(c.why), std::string::npos) << p.sliding.message;
    EXPECT_EQ(p.sliding.stats.work.samples, 0) << "it failed before searching";
  }
}

}  // namespace
}  // namespace glissade::walk
