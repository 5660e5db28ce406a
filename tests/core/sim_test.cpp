// Walks replayed in MuJoCo: contacts, friction and inertia are the simulator's, not our checks'.
#include <gtest/gtest.h>

#include "core/model/configuration.h"
#include "core/model/kinematics.h"
#include "core/model/robot_data.h"
#include "core/sim/feedforward.h"
#include "core/sim/mj_world.h"
#include "core/sim/simulation.h"
#include "core/walk/joint_torques.h"
#include "core/walk/multibody_zmp.h"
#include "core/walk/scene_planner.h"
#include "core/walk/walk_generator.h"
#include "walk_fixtures.h"

namespace glissade::test {
namespace {

using sim::MjWorld;

// Every MuJoCo body sits where our forward kinematics puts its link: same frames, axes, mimics.
void expectSameKinematics(const model::RobotModel& m, std::mt19937_64& rng) {
  MjWorld w(m, {}, {});
  model::RobotData d(m);
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::VectorXd q =
        model::randomConfiguration(m, rng, Eigen::Vector3d(-1, -1, 0), Eigen::Vector3d(1, 1, 1));
    w.toQpos(q, w.d->qpos);
    mj_kinematics(w.m, w.d);
    model::forwardKinematics(m, d, q);
    for (size_t l = 0; l < m.links.size(); ++l) {
      const int b = mj_name2id(w.m, mjOBJ_BODY, m.links[l].name.c_str());
      ASSERT_GE(b, 0) << m.links[l].name;
      const Eigen::Map<const Eigen::Vector3d> p(w.d->xpos + 3 * b);
      const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> R(w.d->xmat + 9 * b);
      EXPECT_LT((p - d.oMl[l].translation()).norm(), 1e-9) << m.links[l].name;
      EXPECT_LT((R - d.oMl[l].rotation()).norm(), 1e-9) << m.links[l].name;
    }
    EXPECT_LT((w.fromQpos(w.d->qpos) - q).norm(), 1e-12);
  }
}

TEST(SimWorld, BodiesSitWhereOurKinematicsPutsTheirLinks) {
  std::mt19937_64 rng(3);
  expectSameKinematics(*model::loadRobot(robotProfile()), rng);
  for (int tree = 0; tree < 5; ++tree) expectSameKinematics(randomTree(rng, 12, true, true), rng);
}

walk::WalkTrajectory standing(const Eigen::VectorXd& q, double seconds) {
  walk::WalkTrajectory w;
  for (int k = 0; k * w.dt <= seconds; ++k) {
    walk::WalkSample s;
    s.t = k * w.dt;
    s.q = q;
    w.samples.push_back(s);
  }
  return w;
}

TEST(Simulation, HalfSittingStandsForTenSecondsOnBothSoles) {
  const model::RobotModelPtr m = model::loadRobot(robotProfile());
  sim::SimOptions o;
  o.hold = 0;
  const sim::SimResult r = sim::simulateWalk(*m, {}, standing(m->halfSittingAt(0, 0, 0), 10), o);
  EXPECT_TRUE(r.ok());
  EXPECT_NEAR(r.duration, 10, 0.01);
  EXPECT_LT(r.max_base_position_error, 0.005);
  EXPECT_LT(r.max_slip, 0.001);
  EXPECT_LT(r.cop_zmp_rms, 0.01);
  // The soles carry the robot's weight, shared about evenly.
  const double weight = m->totalMass() * 9.81;
  const auto& f = r.samples.back().force;
  EXPECT_NEAR(f[0] + f[1], weight, 0.02 * weight);
  EXPECT_NEAR(f[0], f[1], 0.2 * weight);
}

// A short straight walk in free space at the gait's nominal pace.
walk::WalkTrajectory straightWalk(const StraightPath& sp) {
  const Eigen::VectorXd& q0 = sp.path.configurations.front();
  model::RobotData d(*sp.m);
  model::forwardKinematics(*sp.m, d, q0);
  walk::PreviewParameters pp;
  pp.zc = model::centerOfMass(*sp.m, d).z();
  const walk::PieceResult p =
      walk::animatePiece(sp.m, sp.path, 0, sp.path.length(), q0, scene::walkParameters(*sp.m),
                         walk::computePreviewGains(pp));
  EXPECT_TRUE(p.ok) << p.message;
  return p.trajectory;
}

class SimulatedWalk : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    sp_ = new StraightPath(12);
    walk_ = new walk::WalkTrajectory(straightWalk(*sp_));
  }
  static void TearDownTestSuite() {
    delete walk_;
    delete sp_;
  }
  static StraightPath* sp_;
  static walk::WalkTrajectory* walk_;
};
StraightPath* SimulatedWalk::sp_ = nullptr;
walk::WalkTrajectory* SimulatedWalk::walk_ = nullptr;

TEST_F(SimulatedWalk, AtTheGaitsPaceItStaysUpWithItsCopOnThePlannedZmp) {
  const sim::SimResult r = sim::simulateWalk(*sp_->m, {}, *walk_);
  ASSERT_FALSE(r.fell) << "fell at " << r.fell_at;
  EXPECT_LT(r.cop_zmp_rms, 0.03);
  EXPECT_LT(r.max_slip, 0.005);
  EXPECT_LT(r.max_base_position_error, 0.03);
  // It got there: the base ends where the plan ends.
  const Eigen::VectorXd& end = walk_->samples.back().q;
  EXPECT_LT((r.samples.back().q.head<2>() - end.head<2>()).norm(), 0.03);
  EXPECT_GT(end[0], 0.5);
}

// Our Newton-Euler torques (walk/joint_torques.h) against MuJoCo's mj_inverse on the same
// trajectory with the same sole wrenches (sim/feedforward.h), every actuated joint: within 3 % of
// the joint's peak, or 0.5 N m for a joint that barely works. No armature: ours has none.
void expectTorquesAsMuJoCo(const model::RobotModel& m, const walk::WalkTrajectory& walk) {
  sim::WorldOptions wo;
  wo.armature = 0;
  MjWorld w(m, {}, wo);
  std::vector<Eigen::VectorXd> qs;
  for (const auto& s : walk.samples) qs.push_back(s.q);
  const sim::PlannedMotion mj =
      sim::plannedMotion(w, walk, walk::multibodyZmp(m, qs, walk.dt), true);
  const std::vector<Eigen::VectorXd> ours = walk::walkTorques(m, walk);
  int compared = 0;
  double worst = 0;
  for (size_t l = 0; l < m.links.size(); ++l) {
    const int v = m.links[l].idx_v, dof = w.dof_of_link[l];
    if (v < 0 || dof < 0 || m.links[l].joint_type == model::JointType::FreeFlyer) continue;
    double peak = 0, err = 0;
    for (size_t k = 0; k < ours.size(); ++k) {
      peak = std::max(peak, std::abs(mj.torque[k][dof]));
      err = std::max(err, std::abs(ours[k][v] - mj.torque[k][dof]));
    }
    EXPECT_LE(err, std::max(0.03 * peak, 0.5)) << m.links[l].joint_name << " peak " << peak;
    worst = std::max(worst, peak);
    ++compared;
  }
  EXPECT_EQ(compared, m.actuatedJoints());
  EXPECT_GT(worst, 20);  // the legs carry the robot
}

TEST(JointTorques, StandingAsMuJoCo) {
  const model::RobotModelPtr m = model::loadRobot(robotProfile());
  expectTorquesAsMuJoCo(*m, standing(m->halfSittingAt(0, 0, 0), 1));
}

TEST_F(SimulatedWalk, ItsTorquesAreMuJoCosInverseDynamics) {
  expectTorquesAsMuJoCo(*sp_->m, *walk_);
}

// Published limits too low for the walk: clamped, the knees cannot carry it, and the verdict
// names the joint that stayed saturated; --no-limits applies the torques whole.
TEST_F(SimulatedWalk, PublishedLimitsAreHeldAndALongSaturationFails) {
  model::RobotModel weak = *sp_->m;
  weak.effort_limits_published = true;
  weak.effort_limit *= 0.25;
  sim::SimOptions o;
  o.hold = 0;
  const sim::SimResult held = sim::simulateWalk(weak, {}, *walk_, o);
  EXPECT_TRUE(held.clamped);
  ASSERT_NE(held.saturation(), nullptr);
  EXPECT_GT(held.saturation()->saturated, o.spike);
  EXPECT_FALSE(held.ok());
  o.limits = false;
  const sim::SimResult whole = sim::simulateWalk(weak, {}, *walk_, o);
  EXPECT_FALSE(whole.clamped);
  EXPECT_EQ(whole.saturation(), nullptr);
  EXPECT_TRUE(whole.ok());
  EXPECT_GT(whole.maxTorqueRatio().first, 1);
}

TEST_F(SimulatedWalk, CompressedInTimeItFalls) {
  // The same postures three times as fast: the multibody ZMP leaves the soles.
  walk::WalkTrajectory fast = *walk_;
  fast.dt /= 3;
  for (auto& s : fast.samples) s.t /= 3;
  std::vector<Eigen::VectorXd> qs;
  for (const auto& s : fast.samples) qs.push_back(s.q);
  const std::vector<Eigen::Vector2d> zmp = walk::multibodyZmp(*sp_->m, qs, fast.dt);
  for (size_t k = 0; k < zmp.size(); ++k) fast.samples[k].zmp = zmp[k];
  ASSERT_LT(walk::minZmpMargin(*sp_->m, fast).first, -0.02);
  const sim::SimResult r = sim::simulateWalk(*sp_->m, {}, fast);
  EXPECT_TRUE(r.fell);
  EXPECT_GT(r.fell_at, 0);
  EXPECT_LT(r.fell_at, fast.duration() + 1.0);
  EXPECT_FALSE(r.ok());
}

TEST_F(SimulatedWalk, AnObstacleInTheWayIsTouchedAndNamed) {
  collision::Obstacle wall;
  wall.name = "low_wall";
  wall.geometry.shape = model::Geometry::Shape::Box;
  wall.geometry.size = Eigen::Vector3d(0.05, 1.0, 0.3);
  wall.pose.translation() = Eigen::Vector3d(0.35, 0, 0.15);
  const sim::SimResult r = sim::simulateWalk(*sp_->m, {wall}, *walk_);
  ASSERT_FALSE(r.contacts.empty());
  EXPECT_EQ(r.contacts.front().obstacle, "low_wall");
  EXPECT_NE(sp_->m->linkIndex(r.contacts.front().link), -1);
  EXPECT_FALSE(r.ok());
}

// A walk over the doorstep's sill, as MuJoCo plays it: the feet step over it without touching
// it, and the robot stays up.
TEST(SteppedOver, TheSillIsNotTouchedAndTheRobotStaysUp) {
  const scene::Scene sc = scene::loadScene(sourcePath("scenes/doorstep.yaml"));
  const collision::CollisionModel cm(sc.robot, sc.obstacles);
  const walk::ScenePlan p = walk::planScene(sc, cm, true, planning::Termination(60));
  ASSERT_TRUE(p.ok(true)) << p.sliding.message;
  const sim::SimResult r = sim::simulateWalk(*sc.robot, sc.obstacles, p.walk->trajectory);
  EXPECT_FALSE(r.fell);
  EXPECT_TRUE(r.contacts.empty()) << r.contacts.front().link << " - "
                                  << r.contacts.front().obstacle;
  EXPECT_TRUE(r.ok());
}

}  // namespace
}  // namespace glissade::test
