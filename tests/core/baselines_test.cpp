// The paper's two baselines: a rigid bounding box slid on the floor, and footstep planning with
// the upper body fixed, each walked by stage 2 and certified with the whole robot.
#include <gtest/gtest.h>

#include "core/model/kinematics.h"
#include "core/walk/baselines.h"
#include "test_util.h"

namespace glissade::walk {
namespace {

scene::Scene loadNamed(const char* name) {
  return scene::loadScene(test::sourcePath(std::string("scenes/") + name + ".yaml"));
}

// The chairs' start and goal with nothing between them.
scene::Scene emptyChairs() {
  scene::Scene s = loadNamed("chairs");
  s.objects.clear();
  scene::rebuildEnvironment(s);
  return s;
}

TEST(Baselines, BoundingBoxHoldsEveryShapeAndEveryJoint) {
  const scene::Scene s = loadNamed("chairs");
  const model::RobotModel& m = *s.robot;
  const model::RobotModelPtr box = boundingBoxRobot(m);
  size_t shapes = 0;
  for (const auto& l : box->links) shapes += l.collisions.size();
  ASSERT_EQ(shapes, 1u);
  const model::Geometry& g = box->links[0].collisions[0];
  const Eigen::AlignedBox3d local(g.origin.translation() - g.size / 2,
                                  g.origin.translation() + g.size / 2);
  model::RobotData d(m);
  model::forwardKinematics(m, d, m.halfSittingAt(0.3, -0.2, 0.7));
  const Eigen::Isometry3d to_base = d.oMl[0].inverse();
  for (size_t l = 0; l < m.links.size(); ++l)
    for (const auto& c : m.links[l].collisions)
      for (const auto& p : c.points())
        EXPECT_TRUE(local.exteriorDistance(to_base * (d.oMl[l] * p)) < 1e-9) << m.links[l].name;
  EXPECT_EQ(static_cast<int>(box->locked_joints.size()), m.actuatedJoints());
  // Wider than the chairs' 0.58 m gap, arms and all.
  EXPECT_GT(g.size.y(), 0.58);
}

TEST(Baselines, EachWalksThroughFreeSpaceWithTheUpperBodyFixed) {
  const scene::Scene s = emptyChairs();
  const collision::CollisionModel cm(s.robot, s.obstacles);
  for (Method method : {Method::kBoundingBox, Method::kFootsteps}) {
    const ScenePlan p = planWithMethod(method, s, cm, true, planning::Termination(60));
    ASSERT_TRUE(p.ok(true)) << methodName(method) << ": " << p.sliding.message
                            << (p.walk ? p.walk->message : "");
    EXPECT_EQ(p.method, methodName(method));
    const auto& path = p.sliding.path.configurations;
    EXPECT_LT((path.front() - s.start_configuration).norm(), 1e-9);
    EXPECT_LT((path.back().head<2>() - Eigen::Vector2d(s.goal.base.x, s.goal.base.y)).norm(), 1e-6);
    // The joints stay in half-sitting all along the path.
    for (const auto& q : path)
      EXPECT_LT((q.tail(q.size() - 7) - path.front().tail(q.size() - 7)).norm(), 1e-6);
    EXPECT_EQ(p.report(1)["method"], methodName(method));
  }
}

// Section VI's claim: footsteps clear for the feet still leave the upper body to collide.
TEST(Baselines, FootstepsBetweenTheChairsFailInTheWalkNamingTheArm) {
  const scene::Scene s = loadNamed("chairs");
  const collision::CollisionModel cm(s.robot, s.obstacles);
  const ScenePlan p = planFootsteps(s, cm, true, planning::Termination(60));
  ASSERT_EQ(p.sliding.status, planning::Status::kSolved) << p.sliding.message;
  ASSERT_TRUE(p.walk.has_value());
  EXPECT_FALSE(p.walk->ok);
  EXPECT_NE(p.walk->message.find("ARM"), std::string::npos) << p.walk->message;
  EXPECT_NE(p.walk->message.find("chairs/"), std::string::npos) << p.walk->message;
}

TEST(Baselines, RefuseAHandTargetTheyCannotReach) {
  const scene::Scene s = loadNamed("apartment");
  ASSERT_EQ(s.goal.kind, scene::Goal::Kind::kHand);
  const collision::CollisionModel cm(s.robot, s.obstacles);
  for (Method method : {Method::kBoundingBox, Method::kFootsteps}) {
    const ScenePlan p = planWithMethod(method, s, cm, true, planning::Termination(10));
    EXPECT_EQ(p.sliding.status, planning::Status::kInvalidGoal);
    EXPECT_NE(p.sliding.message.find("upper body"), std::string::npos) << p.sliding.message;
  }
  Method m;
  EXPECT_TRUE(methodFromName("bounding-box", m) && m == Method::kBoundingBox);
  EXPECT_FALSE(methodFromName("boundingbox", m));
}

}  // namespace
}  // namespace glissade::walk
