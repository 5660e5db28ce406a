#include <gtest/gtest.h>
#include <ompl/base/ScopedState.h>

#include <atomic>
#include <limits>

#include "core/collision/queries.h"
#include "core/constraints/projector.h"
#include "core/constraints/stability.h"
#include "core/model/configuration.h"
#include "core/model/errors.h"
#include "core/model/kinematics.h"
#include "core/planning/ompl_constrained.h"
#include "core/planning/ompl_space.h"
#include "core/planning/path_check.h"
#include "core/planning/sliding_planner.h"
#include "test_util.h"

namespace glissade::planning {
namespace {

// The shipped scenes need at most a few thousand samples; tests bound the search by work, not
// by a deadline, so their verdict is the same on a slow (sanitized) build as on a fast one.
constexpr long kTestSampleBudget = 50000;

struct Problem {
  explicit Problem(const std::string& name)
      : scene(scene::loadScene(test::sourcePath("scenes/" + name + ".yaml"))),
        cm(std::make_unique<collision::CollisionModel>(scene.robot, scene.obstacles)) {
    scene.planner.max_samples = kTestSampleBudget;
    // Tests check what a path is, not how hard it was to find: seed 2 is quick on every shipped
    // scene (338 samples between the chairs against seed 1's 2824), which keeps the sanitized
    // suite inside CI's time.
    scene.planner.seed = 2;
  }
  SlidingResult plan(const std::atomic<bool>* cancel = nullptr) const {
    return planSliding(scene, *cm, {},
                       Termination(std::numeric_limits<double>::infinity(), cancel));
  }
  scene::Scene scene;
  std::unique_ptr<collision::CollisionModel> cm;
};

// Where the scene's planner draws, around its start.
SamplingRegion regionOf(const scene::Scene& sc) {
  SamplingRegion region;
  region.lo = sc.planner.bounds_lo;
  region.hi = sc.planner.bounds_hi;
  region.reference = sc.start_configuration;
  return region;
}

TEST(SlidingPlanner, ChairsPathIsStableCollisionFreeAndReachesTheGoal) {
  Problem p("chairs");
  const SlidingResult r = p.plan();
  ASSERT_EQ(r.status, Status::kSolved) << r.message;
  EXPECT_LE(r.max_residual, 1e-6);
  EXPECT_GT(r.min_clearance.distance, 0);
  // The chairs block the straight way: the path has waypoints between its ends (a passage's, a
  // search's).
  EXPECT_GT(r.stats.waypoints, 2);
  const PathCheck c = checkSlidingPath(p.scene, *p.cm, r.path);
  EXPECT_TRUE(c.ok) << c.violation;
  const auto& end = r.path.configurations.back();
  EXPECT_NEAR(end[0], p.scene.goal.base.x, 1e-6);
  EXPECT_NEAR(end[1], p.scene.goal.base.y, 1e-6);
  // Consecutive configurations are close: no jumps between projections.
  for (size_t i = 1; i < r.path.size(); ++i)
    EXPECT_LE(r.path.s[i] - r.path.s[i - 1], 2 * ManifoldOptions{}.step + 1e-9);
}

// With a CoM band (the gait's duck), the manifold projects at the band's top unless asked,
// at a height asked for within it (clamped into it), every projection within the band's
// residual; a local path carries the height from one end's to the other's, evenly.
TEST(Manifold, HoldsTheCoMWhereAskedWithinItsBand) {
  Problem p("chairs");
  const model::RobotModel& m = *p.scene.robot;
  const Eigen::VectorXd& start = p.scene.start_configuration;
  Manifold mf(*p.cm, {{constraints::staticStability(m, start, 0.1), true}});
  const double top = mf.comHeight(start);
  EXPECT_NEAR(mf.comHigh() - mf.comLow(), 0.1, 1e-12);
  Eigen::VectorXd up = model::withBasePose(start, 0.2, 0, 0), low = up, under = up;
  ASSERT_TRUE(mf.project(up));
  EXPECT_NEAR(mf.comHeight(up), top, 1e-6);
  ASSERT_TRUE(mf.project(low, top - 0.08));
  EXPECT_NEAR(mf.comHeight(low), top - 0.08, 1e-6);
  EXPECT_LT(low[2], up[2] - 0.06);  // the base sank with it: knees bent, feet on the floor
  ASSERT_TRUE(mf.project(under, top - 0.5));
  EXPECT_NEAR(mf.comHeight(under), top - 0.1, 1e-6);
  for (const auto& q : {up, low, under}) EXPECT_LE(mf.residual(q), 1e-6);
  EXPECT_GT(mf.projector().residual(low), 0.07);  // the projector holds the top
  std::vector<Eigen::VectorXd> chain;
  const Eigen::VectorXd far = model::withBasePose(up, 0.8, 0, 0);
  ASSERT_TRUE(mf.walk(low, far, INFINITY, chain));
  ASSERT_GE(chain.size(), 5u);
  double last = mf.comHeight(chain.front());
  for (size_t k = 1; k < chain.size(); ++k) {
    const double h = mf.comHeight(chain[k]);
    EXPECT_GE(h, last - 1e-9) << k;  // rising all the way
    last = h;
  }
  EXPECT_NEAR(mf.comHeight(chain[chain.size() / 2]), top - 0.04, 0.02);
}

// The sampler reaches postures far from the reference: a chest pitched beyond what drawing
// around half-sitting gives (+-0.28 rad), as ducking under a bar needs; every sample is on the
// manifold.
TEST(ManifoldSampler, DrawsUpperBodyPosturesOverTheWholeRange) {
  Problem p("cluttered");
  const model::RobotModel& m = *p.scene.robot;
  Manifold mf(*p.cm, {{constraints::staticStability(m, p.scene.start_configuration), true}});
  SamplingRegion region = regionOf(p.scene);
  auto space = std::make_shared<ConfigurationSpace>(mf, region, 1);
  const auto sampler = space->allocDefaultStateSampler();
  ompl::base::ScopedState<> s(space);
  const int chest = m.links[m.jointLink("CHEST_JOINT1")].idx_q;
  double most = -1;
  for (int i = 0; i < 200; ++i) {
    sampler->sampleUniform(s.get());
    const Eigen::VectorXd q = space->vec(s.get());
    EXPECT_LE(mf.projector().residual(q), 1e-6);
    most = std::max(most, q[chest]);
  }
  EXPECT_GT(most, region.reference[chest] + 0.5);
}

// With a heading, most yaws fall around it (the rest uniformly over the circle): 80 % drawn
// from a normal of 0.3 rad put about 75 % of the samples within 0.5 rad of it, uniform draws
// alone about 16 %.
TEST(ManifoldSampler, DrawsYawsAroundTheHeading) {
  Problem p("cluttered");
  const model::RobotModel& m = *p.scene.robot;
  Manifold mf(*p.cm, {{constraints::staticStability(m, p.scene.start_configuration), true}});
  SamplingRegion region = regionOf(p.scene);
  region.heading_share = 0.8;
  region.heading = 2.5;
  region.heading_sigma = 0.3;
  auto space = std::make_shared<ConfigurationSpace>(mf, region, 1);
  const auto sampler = space->allocDefaultStateSampler();
  ompl::base::ScopedState<> s(space);
  int near = 0, far = 0;
  for (int i = 0; i < 200; ++i) {
    sampler->sampleUniform(s.get());
    const double d = std::abs(std::remainder(model::baseYaw(space->vec(s.get())) - 2.5, 2 * M_PI));
    (d < 0.5 ? near : far)++;
  }
  EXPECT_GT(near, 130);
  EXPECT_GT(far, 20);  // still every yaw: a passage may need the robot turned
}

// Between two postures (a search from an arm raised over a box to the arm down), the upper body
// is drawn around a point between them: the raised arm's shoulder pitch then averages near its
// middle, where drawn around the start alone it stays near the start's; every sample is on the
// manifold, and an empty second posture draws around the first again.
TEST(ManifoldSampler, DrawsUpperBodiesBetweenTwoPostures) {
  Problem p("cluttered");
  const model::RobotModel& m = *p.scene.robot;
  Manifold mf(*p.cm, {{constraints::staticStability(m, p.scene.start_configuration), true}});
  auto space = std::make_shared<ConfigurationSpace>(mf, regionOf(p.scene), 1);
  const auto sampler = space->allocDefaultStateSampler();
  ompl::base::ScopedState<> s(space);
  const int shoulder = m.links[m.jointLink("LARM_JOINT0")].idx_q;
  const Eigen::VectorXd from = p.scene.start_configuration;
  Eigen::VectorXd to = from;
  to[shoulder] = -2.5;
  auto mean = [&] {
    double sum = 0;
    for (int i = 0; i < 200; ++i) {
      sampler->sampleUniform(s.get());
      const Eigen::VectorXd q = space->vec(s.get());
      EXPECT_LE(mf.projector().residual(q), 1e-6);
      sum += q[shoulder];
    }
    return sum / 200;
  };
  space->setReferences(from, to);
  const double between = mean();
  EXPECT_LT(between, 0.5 * (from[shoulder] + to[shoulder]) + 0.3);
  space->setReferences(from, {});
  EXPECT_GT(mean(), between + 0.6);
}

// OMPL's view of the stability constraints: the ambient Jacobian (free flyer as position and
// quaternion numbers) against central differences, at random configurations near the manifold.
TEST(OmplConstrained, StabilityJacobianMatchesFiniteDifferences) {
  Problem p("chairs");
  const model::RobotModel& m = *p.scene.robot;
  Manifold mf(*p.cm, {{constraints::staticStability(m, p.scene.start_configuration), true}});
  const StabilityConstraint c(mf);
  std::mt19937_64 rng(4);
  std::normal_distribution<double> n(0, 0.1);
  for (int trial = 0; trial < 5; ++trial) {
    Eigen::VectorXd x = p.scene.start_configuration;
    for (int i = 0; i < m.nq; ++i) x[i] += n(rng);
    Eigen::MatrixXd J(c.getCoDimension(), m.nq);
    c.jacobian(x, J);
    Eigen::MatrixXd fd(c.getCoDimension(), m.nq);
    Eigen::VectorXd ep(c.getCoDimension()), em(c.getCoDimension());
    const double h = 1e-6;
    for (int i = 0; i < m.nq; ++i) {
      Eigen::VectorXd a = x, b = x;
      a[i] += h;
      b[i] -= h;
      c.function(a, ep);
      c.function(b, em);
      fd.col(i) = (ep - em) / (2 * h);
    }
    EXPECT_LT((J - fd).cwiseAbs().maxCoeff(), 1e-5) << "trial " << trial;
  }
}

// OMPL's ProjectedStateSpace under RRTConnect across an open floor: solved, and the path it
// returns passes the certified check (else the planner reports it failed).
TEST(OmplConstrained, ProjectedSpaceCrossesAnOpenFloor) {
  const std::string dir = test::tempDir("ompl_open");
  scene::Scene sc = scene::loadScene(test::writeFile(
      dir + "/open.yaml", "robot: " + test::robotProfile() +
                              "\nstart: {base: [0, 0, 0]}\ngoal: {base: [0.6, 0.1, 0]}\n"
                              "planner: {bounds: [-0.5, -0.5, 1, 0.5]}\n"));
  const collision::CollisionModel cm(sc.robot, sc.obstacles);
  sc.planner.max_samples = 200000;  // state checks: a bound on work, not on time
  SlidingOptions o;
  o.search = Search::kOmplProjected;
  const SlidingResult r = planSliding(sc, cm, o, Termination(INFINITY));
  ASSERT_EQ(r.status, Status::kSolved) << r.message;
  EXPECT_LE(r.max_residual, 1e-5);
  EXPECT_NEAR(r.path.configurations.back()[0], 0.6, 1e-6);
  EXPECT_TRUE(checkSlidingPath(sc, cm, r.path).ok);
  Search s;
  ASSERT_TRUE(searchFromName("ompl-atlas", s));
  EXPECT_EQ(s, Search::kOmplAtlas);
  EXPECT_FALSE(searchFromName("rrt", s));
}

TEST(SlidingPlanner, HandTargetPathEndsWithTheHandOnTarget) {
  Problem p("apartment");
  const SlidingResult r = p.plan();
  ASSERT_EQ(r.status, Status::kSolved) << r.message;
  EXPECT_GE(r.stats.goals, 1);
  const PathCheck c = checkSlidingPath(p.scene, *p.cm, r.path);
  EXPECT_TRUE(c.ok) << c.violation;
  const model::RobotModel& m = *p.scene.robot;
  model::RobotData d(m);
  const Eigen::VectorXd& end = r.path.configurations.back();
  model::forwardKinematics(m, d, end);
  const model::Hand& hand = m.hands[m.handIndex(p.scene.goal.hand)];
  EXPECT_LE((d.oMf[hand.frame].translation() - p.scene.goal.position).norm(), 1e-5);
  // A natural goal posture (issue #13): the arm the task does not use hangs as in half-sitting.
  const std::string other = p.scene.goal.hand == "right" ? "LARM" : "RARM";
  int checked = 0;
  for (const model::Link& l : m.links)
    if (l.idx_q >= 0 && l.joint_name.rfind(other, 0) == 0) {
      EXPECT_NEAR(end[l.idx_q], m.half_sitting[l.idx_q], 0.2) << l.joint_name;
      ++checked;
    }
  EXPECT_EQ(checked, 7);
}

TEST(SlidingPlanner, SameSeedSamePathOtherSeedOtherPath) {
  Problem p("chairs");
  const SlidingResult a = p.plan(), b = p.plan();
  ASSERT_EQ(a.status, Status::kSolved);
  ASSERT_EQ(a.path.size(), b.path.size());
  for (size_t i = 0; i < a.path.size(); ++i)
    EXPECT_EQ(a.path.configurations[i], b.path.configurations[i]);
  p.scene.planner.seed = 5;
  const SlidingResult c = p.plan();
  ASSERT_EQ(c.status, Status::kSolved);
  EXPECT_TRUE(c.path.size() != a.path.size() ||
              c.path.configurations[1] != a.path.configurations[1]);
}

TEST(SlidingPlanner, GoalInCollisionNamesThePair) {
  Problem p("chairs");
  p.scene.planner.bounds_hi.y() = 1.0;   // the chair stands outside the scene's bounds
  p.scene.goal.base = {0.0, 0.55, 0.0};  // inside the left chair
  const SlidingResult r = p.plan();
  EXPECT_EQ(r.status, Status::kInvalidGoal);
  EXPECT_NE(r.message.find("collision"), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("chair"), std::string::npos) << r.message;
}

// With published effort limits, stage 1 keeps to configurations the upper body's motors hold
// still with a share to spare: a goal bent forward further than the chest's motor carries is
// refused, naming the joint, its torque and its limit.
TEST(SlidingPlanner, KeepsTheUpperBodysStaticLoadWithinPublishedEfforts) {
  Problem p("kestrel_chairs");
  const model::RobotModel& m = *p.scene.robot;
  ASSERT_TRUE(m.effort_limits_published);
  const int pitch = m.jointLink("torso_pitch");
  Eigen::VectorXd bent = m.halfSittingAt(0.6, 0, 0);
  bent[m.links[pitch].idx_q] = m.upper[m.links[pitch].idx_q];
  for (const char* arm : {"l_shoulder_pitch", "r_shoulder_pitch"})
    bent[m.links[m.jointLink(arm)].idx_q] = m.lower[m.links[m.jointLink(arm)].idx_q];
  p.scene.goal.kind = scene::Goal::Kind::kConfiguration;
  p.scene.goal.configuration = bent;
  const SlidingResult refused = p.plan();
  EXPECT_EQ(refused.status, Status::kInvalidGoal);
  EXPECT_NE(refused.message.find("torso_pitch needs"), std::string::npos) << refused.message;
  // Holding still may take 80 % of the effort: the rest is the walk's.
  EXPECT_NE(refused.message.find("over 80 % of its 58.7 N m effort limit"), std::string::npos)
      << refused.message;
  // Without published limits the same goal is taken.
  Problem free("kestrel_chairs");
  auto robot = std::make_shared<model::RobotModel>(m);
  robot->effort_limits_published = false;
  free.scene.robot = robot;
  free.cm = std::make_unique<collision::CollisionModel>(robot, free.scene.obstacles);
  free.scene.goal = p.scene.goal;
  free.scene.planner.max_samples = 1;
  EXPECT_NE(free.plan().status, Status::kInvalidGoal);
}

TEST(SlidingPlanner, StartInCollisionNamesThePair) {
  Problem p("cluttered");
  p.scene.start_configuration = p.scene.robot->halfSittingAt(-0.6, 0, 0);  // head in the bar
  const SlidingResult r = p.plan();
  EXPECT_EQ(r.status, Status::kInvalidStart);
  EXPECT_NE(r.message.find("head_bar"), std::string::npos) << r.message;
}

// With a clearance from the environment, the whole path keeps it (room for the walk's sway),
// and a start closer than that is refused with the pair named.
TEST(SlidingPlanner, ClearanceIsKeptFromTheEnvironment) {
  Problem p("chairs");
  p.scene.planner.clearance = 0.015;
  const SlidingResult r = p.plan();
  ASSERT_EQ(r.status, Status::kSolved) << r.message;
  EXPECT_GT(test::obstacleClearance(*p.cm, r.path.configurations), 0.015);
  p.scene.planner.clearance = 1.0;  // the chairs are nearer than that to the start
  const SlidingResult far = p.plan();
  EXPECT_NE(far.status, Status::kSolved);
  EXPECT_NE(far.message.find("too close"), std::string::npos) << far.message;
}

TEST(SlidingPlanner, UnstableStartNamesTheConstraint) {
  Problem p("chairs");
  p.scene.start_configuration[2] += 0.2;  // floating 20 cm above the floor
  const SlidingResult r = p.plan();
  EXPECT_EQ(r.status, Status::kInvalidStart);
  EXPECT_NE(r.message.find("sole on floor"), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("no stable configuration was found near it"), std::string::npos)
      << r.message;
  // Leaning 0.08 rad has a stable configuration near it, but the head travels 10 cm to get
  // there: another stance, refused saying how far.
  const Eigen::VectorXd upright = p.scene.robot->halfSittingAt(-1.2, 0, 0);
  Eigen::VectorXd lean = upright;
  lean.segment<4>(3) =
      Eigen::Quaterniond(Eigen::AngleAxisd(0.08, Eigen::Vector3d::UnitY())).coeffs();
  p.scene.start_configuration = lean;
  const SlidingResult far = p.plan();
  EXPECT_EQ(far.status, Status::kInvalidStart);
  EXPECT_NE(far.message.find("m (more than 0.05 m)"), std::string::npos) << far.message;
  EXPECT_NE(far.message.find("moves the robot"), std::string::npos) << far.message;
  // 1 cm up is rounding, not another stance: projected, and the move reported.
  p.scene.start_configuration = upright;
  p.scene.start_configuration[2] += 0.01;
  p.scene.planner.max_samples = 1;  // only the start matters here
  const SlidingResult near = p.plan();
  EXPECT_NE(near.status, Status::kInvalidStart) << near.message;
  EXPECT_GT(near.start_moved, 0.009);
  EXPECT_LT(near.start_moved, 0.05);
}

TEST(SlidingPlanner, UnreachableHandTargetReportsTheBestResidual) {
  Problem p("apartment");
  p.scene.goal.position = {1.45, 0.6, 0.05};  // on the floor: the CoM height forbids it
  const SlidingResult r = p.plan();
  EXPECT_EQ(r.status, Status::kInvalidGoal);
  EXPECT_NE(r.message.find("out of reach"), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("best residual"), std::string::npos) << r.message;
}

// What no state of the search can reach is refused before it starts, saying why.
TEST(SlidingPlanner, StartAndGoalOutsideTheRegionAreRefusedAtOnce) {
  Problem p("apartment");
  p.scene.goal.position = {100, 0.6, 0.9};
  const SlidingResult far = p.plan();
  EXPECT_EQ(far.status, Status::kInvalidGoal);
  EXPECT_NE(far.message.find("m beyond the reach of hand 'right'"), std::string::npos)
      << far.message;
  EXPECT_EQ(far.stats.work.samples, 0);
  Problem c("chairs");
  c.scene.start_configuration = c.scene.robot->halfSittingAt(-50, 0, 0);
  const SlidingResult start = c.plan();
  EXPECT_EQ(start.status, Status::kInvalidStart);
  EXPECT_NE(start.message.find("start base (-50, 0) is outside planner.bounds"), std::string::npos)
      << start.message;
  c.scene.start_configuration = c.scene.robot->halfSittingAt(-1.2, 0, 1.0);
  EXPECT_NE(c.plan().message.find("start base yaw 1 rad is outside planner.yaw"),
            std::string::npos);
  Problem g("chairs");
  g.scene.goal.base = {3.5, 0, 0};
  const SlidingResult goal = g.plan();
  EXPECT_EQ(goal.status, Status::kInvalidGoal);
  EXPECT_NE(goal.message.find("goal base (3.5, 0) is outside"), std::string::npos) << goal.message;
}

TEST(SlidingPlanner, TimeoutAndCancelStopTheSearch) {
  Problem p("cluttered");
  const SlidingResult t = planSliding(p.scene, *p.cm, {}, Termination(0.05));
  EXPECT_EQ(t.status, Status::kTimeout) << t.message;
  EXPECT_GT(t.stats.work.samples + t.stats.work.projections, 0);
  std::atomic<bool> cancel{true};
  const SlidingResult c = p.plan(&cancel);
  EXPECT_EQ(c.status, Status::kCancelled) << c.message;
  // The progress counters follow the search (the GUI's progress bar reads them).
  Progress progress;
  p.scene.planner.max_samples = 20;
  const SlidingResult r = planSliding(p.scene, *p.cm, {}, Termination(1e9, nullptr, &progress));
  EXPECT_EQ(progress.stage, 1);
  EXPECT_GT(progress.samples, 0);
  EXPECT_LE(progress.samples, r.stats.work.samples);
  // A sample budget stops the search after that much work (checked between RRT iterations),
  // at the same point on every run and every machine.
  EXPECT_EQ(r.status, Status::kTimeout) << r.message;
  EXPECT_NE(r.message.find("planner.max_samples reached"), std::string::npos) << r.message;
  EXPECT_GE(r.stats.work.samples, 20);
  const SlidingResult again = planSliding(p.scene, *p.cm, {}, Termination(1e9));
  EXPECT_EQ(again.stats.work.samples, r.stats.work.samples);
  EXPECT_EQ(again.stats.start_tree + again.stats.goal_tree, r.stats.start_tree + r.stats.goal_tree);
}

TEST(PathCheck, FindsCollisionsAndConstraintViolations) {
  Problem p("cluttered");
  const model::RobotModel& m = *p.scene.robot;
  // Straight from start to goal, both projected onto the manifold: the head hits the bar.
  constraints::Projector proj(p.scene.robot,
                              {{constraints::staticStability(m, p.scene.start_configuration)}});
  Eigen::VectorXd a = p.scene.start_configuration, b = m.halfSittingAt(2.0, 0, 0);
  ASSERT_TRUE(proj.project(a).success && proj.project(b).success);
  SlidingPath straight;
  straight.configurations = {a, b};
  computeParameter(m, straight);
  const PathCheck c = checkSlidingPath(p.scene, *p.cm, straight);
  EXPECT_FALSE(c.ok);
  EXPECT_NE(c.violation.find("collision"), std::string::npos) << c.violation;
  EXPECT_NE(c.violation.find("head_bar"), std::string::npos) << c.violation;
  EXPECT_GT(c.at, 0.5);
  EXPECT_LT(c.at, 1.5);  // the bar is 0.9 m from the start
  // A configuration lifted by 1 cm breaks the sole constraint.
  const SlidingResult r = Problem("chairs").plan();
  ASSERT_EQ(r.status, Status::kSolved);
  Problem chairs("chairs");
  SlidingPath lifted = r.path;
  lifted.configurations[lifted.size() / 2][2] += 0.01;
  const PathCheck l = checkSlidingPath(chairs.scene, *chairs.cm, lifted);
  EXPECT_FALSE(l.ok);
  // Both the soles and the CoM rise with it: either constraint is named, whichever comes first.
  EXPECT_TRUE(l.violation.find("sole on floor") != std::string::npos ||
              l.violation.find("CoM height") != std::string::npos)
      << l.violation;
}

TEST(SlidingPath, CsvRoundTrip) {
  Problem p("chairs");
  const model::RobotModel& m = *p.scene.robot;
  SlidingPath path;
  path.configurations = {p.scene.start_configuration, m.halfSittingAt(0.1, 0.02, 0.3)};
  computeParameter(m, path);
  const std::string file =
      test::writeFile(test::tempDir("csv") + "/p.csv", slidingPathCsv(m, path));
  const SlidingPath back = readSlidingPathCsv(m, file);
  ASSERT_EQ(back.size(), 2u);
  for (size_t i = 0; i < 2; ++i)
    EXPECT_LT((back.configurations[i] - path.configurations[i]).cwiseAbs().maxCoeff(), 1e-10);
  EXPECT_NEAR(back.length(), path.length(), 1e-10);
  std::string text = slidingPathCsv(m, path);
  text.insert(text.find(',', text.rfind("\n", text.size() - 2)) + 1, "nan");  // last root_x
  const std::string nan = test::writeFile(test::tempDir("csv") + "/nan.csv", text);
  try {
    readSlidingPathCsv(m, nan);
    ADD_FAILURE() << "a NaN cell was accepted";
  } catch (const LoadError& e) {
    EXPECT_NE(std::string(e.what()).find("nan.csv:3: column 'root_x': expected a finite number"),
              std::string::npos)
        << e.what();
  }
  const std::string bad = test::writeFile(test::tempDir("csv") + "/bad.csv", "s,root_x\n0,1\n");
  EXPECT_THROW(
      {
        try {
          readSlidingPathCsv(m, bad);
        } catch (const LoadError& e) {
          EXPECT_NE(std::string(e.what()).find("missing configuration column"), std::string::npos);
          throw;
        }
      },
      LoadError);
}

}  // namespace
}  // namespace glissade::planning
