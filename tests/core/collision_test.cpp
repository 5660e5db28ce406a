#include <gtest/gtest.h>

#include "collision_fixtures.h"
#include "core/collision/queries.h"
#include "core/model/kinematics.h"

namespace glissade::collision {
namespace {

struct Probe {
  explicit Probe(model::RobotModelPtr robot, std::vector<Obstacle> obstacles)
      : cm(robot, std::move(obstacles)), rd(*robot), cd(cm) {}
  void at(double j1, double j2 = 0) {
    Eigen::VectorXd q(cm.robot().nq);
    q[0] = j1;
    if (q.size() > 1) q[1] = j2;
    model::forwardKinematics(cm.robot(), rd, q);
    updatePlacements(cm, rd, cd);
  }
  CollisionModel cm;
  model::RobotData rd;
  CollisionData cd;
};

// The arm's link spans x in [0, 1], |y|, |z| <= 0.025 at j1 = 0.
TEST(Collision, BoxAtKnownDistance) {
  Probe p(test::planarArm(false), {test::boxObstacle("box", {0.2, 0.2, 0.2}, {1.4, 0, 0})});
  p.at(0);
  EXPECT_FALSE(inCollision(p.cm, p.cd));
  const Contact c = minimumDistance(p.cm, p.cd);
  EXPECT_NEAR(c.distance, 0.3, 1e-6);
  EXPECT_EQ(c.first, "l1");
  EXPECT_EQ(c.second, "box");
  // Rotated by 90 degrees the tip is at (0, 1): distance to the box is the corner gap.
  p.at(M_PI / 2);
  EXPECT_NEAR(minimumDistance(p.cm, p.cd).distance, 1.3 - 0.025, 1e-6);
}

TEST(Collision, TouchingAndPenetratingAreCollisions) {
  Probe touching(test::planarArm(false), {test::boxObstacle("box", {0.2, 0.2, 0.2}, {1.1, 0, 0})});
  touching.at(0);
  EXPECT_TRUE(inCollision(touching.cm, touching.cd));
  Probe deep(test::planarArm(false), {test::boxObstacle("box", {0.2, 0.2, 0.2}, {0.8, 0, 0})});
  deep.at(0);
  std::vector<Contact> contacts;
  EXPECT_TRUE(inCollision(deep.cm, deep.cd, &contacts));
  ASSERT_EQ(contacts.size(), 1u);
  EXPECT_EQ(contacts[0].second, "box");
  EXPECT_LE(minimumDistance(deep.cm, deep.cd).distance, 0.0);
  deep.at(M_PI);  // swung away
  EXPECT_FALSE(inCollision(deep.cm, deep.cd));
}

TEST(Collision, SelfCollisionOfNonAdjacentLinksOnly) {
  // Two links joined by j2 are adjacent: folding l2 back over l1 is never reported.
  Probe p(test::planarArm(true), {});
  EXPECT_TRUE(p.cm.selfPairs().empty());
  p.at(0, 3.0);
  EXPECT_FALSE(inCollision(p.cm, p.cd));
}

// The distance up to a bound is min(bound, the smallest distance), at every bound and just
// either side of it.
TEST(Collision, DistanceUpToABoundAgreesWithTheSmallestDistance) {
  Probe p(test::planarArm(true), {test::boxObstacle("near", {0.2, 0.2, 0.2}, {1.2, 0.5, 0}),
                                  test::boxObstacle("far", {0.4, 0.1, 0.3}, {-0.9, -0.8, 0.1})});
  int clear = 0, blocked = 0;
  for (double j1 = -3; j1 <= 3; j1 += 0.5)
    for (double j2 = -2.5; j2 <= 2.5; j2 += 0.5) {
      p.at(j1, j2);
      const double d = minimumDistance(p.cm, p.cd, false).distance;
      for (double floor : {0.01, 0.1, 0.3, d - 1e-9, d + 1e-9}) {
        const bool expected = d >= floor;
        const double up_to = minimumDistance(p.cm, p.cd, false, floor).distance;
        EXPECT_EQ(up_to >= floor, expected) << j1 << " " << j2 << " " << floor;
        EXPECT_EQ(up_to, std::min(floor, d));
        (expected ? clear : blocked)++;
      }
    }
  EXPECT_GT(clear, 50);  // both answers were asked for
  EXPECT_GT(blocked, 50);
}

TEST(Collision, PointClearance) {
  Probe p(test::planarArm(false), {test::boxObstacle("box", {0.2, 0.2, 0.2}, {2, 0, 0})});
  EXPECT_NEAR(pointClearance(p.cm, {2, 0, 0.5}), 0.4, 1e-6);
}

}  // namespace
}  // namespace glissade::collision
