#include <gtest/gtest.h>

#include <cmath>

#include "core/constraints/stability.h"
#include "core/model/configuration.h"
#include "core/planning/passages.h"
#include "core/planning/path_check.h"
#include "core/planning/rooted_search.h"
#include "core/planning/sliding_planner.h"
#include "test_util.h"

namespace glissade::planning {
namespace {

constexpr double kRoom = 0.04;

// hrp2c from x = 0 to x = 2 facing +x, stage 1 keeping kRoom; `environment` lists obstacles.
struct Way {
  Way() = default;
  explicit Way(const std::string& name, const std::string& environment = "", double duck = 0) {
    const std::string dir = test::tempDir(name);
    scene = scene::loadScene(test::writeFile(
        dir + "/way.yaml", "robot: " + test::robotProfile() +
                               "\nstart: {base: [0, 0, 0]}\ngoal: {base: [2, 0, 0]}\n"
                               "planner: {seed: 3, clearance: " +
                               std::to_string(kRoom) +
                               ", max_samples: 2500, bounds: [-0.5, -0.75, 2.5, 0.75]}\n" +
                               environment));
    cm = std::make_unique<collision::CollisionModel>(scene.robot, scene.obstacles);
    ManifoldOptions mo;
    mo.obstacle_margin = kRoom;
    mf = std::make_unique<Manifold>(
        *cm,
        std::vector<constraints::Level>{
            {constraints::staticStability(*scene.robot, scene.start_configuration, duck), true}},
        mo);
    region.lo = {-0.5, -0.75};
    region.hi = {2.5, 0.75};
    region.reference = scene.start_configuration;
  }
  std::vector<Passage> find(unsigned seed) {
    std::mt19937_64 rng(seed);
    const Eigen::VectorXd goal = scene.robot->halfSittingAt(2, 0, 0);
    return findPassages(*mf, region, scene.start_configuration, goal, {}, rng,
                        Termination(INFINITY));
  }
  // Stage 1's search alone, to the goal pose projected, within `budget` samples.
  RootedSearchResult search(long budget, SlidingStats& stats) {
    goal = scene.robot->halfSittingAt(2, 0, 0);
    EXPECT_TRUE(mf->project(goal));
    return searchRooted(*mf, region, scene.start_configuration, {goal}, {}, 3, budget,
                        Termination(60), stats);
  }
  scene::Scene scene;
  std::unique_ptr<collision::CollisionModel> cm;
  std::unique_ptr<Manifold> mf;
  SamplingRegion region;
  Eigen::VectorXd goal;
};

// The passage's slide as the search takes it, certified whole with the room, and measured every
// 5 mm as well: the sweep checks it only every 5 cm.
void expectSlidesThrough(Way& w, const Passage& p, double room, unsigned seed) {
  std::vector<Eigen::VectorXd> chain;
  EXPECT_TRUE(w.mf->join(p.entrance, p.exit, chain)) << seed;
  const int n = static_cast<int>(std::ceil((p.exit - p.entrance).head<2>().norm() / 0.005));
  std::vector<Eigen::VectorXd> slide;
  for (int k = 0; k <= n; ++k) {
    const Eigen::Vector2d b = p.entrance.head<2>() + k * (p.exit - p.entrance).head<2>() / n;
    slide.push_back(model::withBasePose(p.entrance, b.x(), b.y(), model::baseYaw(p.entrance)));
  }
  EXPECT_GT(test::obstacleClearance(*w.cm, slide), room) << seed;
}

// The corridor's boxes: 0.5 m apart at arm height (0.725-0.975 m), the shoulders 0.59 m wide.
const char* kBoxes =
    "environment:\n"
    "  - {name: box_left, box: [0.3, 0.5, 0.25], pose: {xyz: [1.0, 0.5, 0.85]}}\n"
    "  - {name: box_right, box: [0.3, 0.5, 0.25], pose: {xyz: [1.0, -0.5, 0.85]}}\n";

// The start's posture cannot pass between the boxes; the passage's posture slides through them
// with the room kept all the way (checked every centimetre, not only where it was drawn), enters
// before them and leaves after, stays on the stability manifold, and the same seed gives it again.
TEST(FindPassages, GivesAPostureThatSlidesBetweenBoxesAtArmHeight) {
  Way w("passages_boxes", kBoxes);
  const Eigen::VectorXd& start = w.scene.start_configuration;
  ASSERT_LT(test::obstacleClearance(*w.cm, {model::withBasePose(start, 1.0, 0, 0)}), 0.01);
  const std::vector<Passage> found = w.find(1);
  ASSERT_EQ(found.size(), 1u);
  const Passage& p = found.front();
  EXPECT_LT(p.entrance[0], 1.0 - 0.15);  // the boxes span x 0.85-1.15
  EXPECT_GT(p.exit[0], 1.0 + 0.15);
  const int joints = w.scene.robot->nq - 7;
  EXPECT_EQ(p.entrance.tail(joints), p.exit.tail(joints));
  EXPECT_NEAR(model::baseYaw(p.entrance), model::baseYaw(p.exit), 1e-9);
  EXPECT_GT((p.entrance.tail(joints) - start.tail(joints)).norm(), 0.3);  // a limb was moved
  EXPECT_LE(w.mf->projector().residual(p.entrance), 1e-6);
  std::vector<Eigen::VectorXd> slide;
  for (int k = 0; k <= 100; ++k) {
    const Eigen::Vector2d b = p.entrance.head<2>() + k / 100.0 * (p.exit - p.entrance).head<2>();
    slide.push_back(model::withBasePose(p.entrance, b.x(), b.y(), model::baseYaw(p.entrance)));
  }
  EXPECT_GT(test::obstacleClearance(*w.cm, slide), kRoom);
  const std::vector<Passage> again = w.find(1);
  ASSERT_EQ(again.size(), 1u);
  EXPECT_EQ(again.front().entrance, p.entrance);
}

// Nothing in the way: no passage. A wall across it: no posture passes, so none either.
TEST(FindPassages, FindsNoneOnAnOpenFloorNorThroughAWall) {
  Way open("passages_open");
  EXPECT_TRUE(open.find(1).empty());
  Way wall("passages_wall",
           "environment:\n  - {name: wall, box: [0.1, 3.0, 2.0], pose: {xyz: [1.0, 0, 1.0]}}\n");
  EXPECT_TRUE(wall.find(1).empty());
}

// A bar across the way at head height (the corridor's): any offset across passes under it, and the
// passage is drawn near the straight line (within 3 sigma of lateral_sigma) with the chest bent,
// so the legs to and from it stay short, for each of several seeds.
TEST(FindPassages, DucksUnderABarNearTheStraightLine) {
  Way w("passages_bar",
        "environment:\n  - {name: bar, box: [0.06, 1.6, 0.06], pose: {xyz: [1.0, 0, 1.52]}}\n");
  const int chest = w.scene.robot->links[w.scene.robot->jointLink("CHEST_JOINT1")].idx_q;
  for (unsigned seed = 1; seed <= 5; ++seed) {
    const std::vector<Passage> found = w.find(seed);
    ASSERT_EQ(found.size(), 1u) << seed;
    EXPECT_LT(std::abs(found[0].entrance[1]), 3 * PassageOptions{}.lateral_sigma) << seed;
    EXPECT_GT(found[0].entrance[chest], w.scene.start_configuration[chest] + 0.05) << seed;
    expectSlidesThrough(w, found[0], kRoom, seed);
  }
}

// A bar 21 cm below the head: the chest alone cannot duck that far, bent knees and chest
// together can (a CoM band of 0.1 m). The passage's CoM is below the start's, within the band,
// and its posture slides along the whole way, from behind the bar to past it: a chest bent
// under a bar holds the head far ahead, and a passage that began with the head past the bar
// could not be entered. Seeds 1-3.
TEST(FindPassages, DucksWithBentKneesUnderABarTooLowForTheChest) {
  const std::string bar =
      "environment:\n  - {name: bar, box: [0.06, 1.6, 0.06], pose: {xyz: [1.0, 0, 1.31]}}\n";
  Way chest("passages_low_bar", bar), knees("passages_low_bar_knees", bar, 0.1);
  const double top = knees.mf->comHeight(knees.scene.start_configuration);
  for (unsigned seed = 1; seed <= 3; ++seed) {
    EXPECT_TRUE(chest.find(seed).empty()) << seed;
    const std::vector<Passage> found = knees.find(seed);
    ASSERT_EQ(found.size(), 1u) << seed;
    const Passage& p = found.front();
    const double h = knees.mf->comHeight(p.entrance);
    EXPECT_LT(h, top - 0.02) << seed;
    EXPECT_GE(h, top - 0.1 - 1e-6) << seed;
    EXPECT_LE(knees.mf->residual(p.entrance), 1e-6) << seed;
    std::vector<Eigen::VectorXd> slide;
    for (int k = 0; k <= 200; ++k)
      slide.push_back(
          model::withBasePose(p.entrance, k / 100.0, p.entrance[1], model::baseYaw(p.entrance)));
    EXPECT_GT(test::obstacleClearance(*knees.cm, slide), 0) << seed;
    expectSlidesThrough(knees, p, kRoom, seed);
  }
}

// Kestrel in the corridor (boxes at its chest, a bar at its head), the passages drawn for the
// straight way with the walk's 4 cm of room: each slides through as the search takes it.
// Between two of the sweep's points, 5 cm apart and both 4.1 cm clear, a turned head passing
// under the bar's edge came to 3.94 cm, and the search then spent its budget on a passage it
// could not slide through.
TEST(FindPassages, EachSlidesThroughWholeAsTheSearchTakesIt) {
  Way w;
  w.scene = scene::loadScene(test::sourcePath("scenes/kestrel_cluttered.yaml"));
  const scene::Scene& sc = w.scene;
  w.cm = std::make_unique<collision::CollisionModel>(sc.robot, sc.obstacles);
  const SlidingOptions so;
  scene::Scene roomy = sc;
  roomy.planner.clearance = so.room;
  w.mf = std::make_unique<Manifold>(
      *w.cm,
      std::vector<constraints::Level>{
          {constraints::staticStability(*sc.robot, sc.start_configuration, sc.walk.duck), true}},
      slidingManifold(roomy, *sc.robot, so));
  w.region.lo = sc.planner.bounds_lo;
  w.region.hi = sc.planner.bounds_hi;
  w.region.reference = sc.start_configuration;
  w.region.joint_spread = so.joint_spread;
  const Eigen::VectorXd goal =
      sc.robot->halfSittingAt(sc.goal.base.x, sc.goal.base.y, sc.goal.base.yaw);
  for (unsigned seed = 1; seed <= 12; ++seed) {
    std::mt19937_64 rng(seed);
    for (const Passage& p : findPassages(*w.mf, w.region, sc.start_configuration, goal, so.passage,
                                         rng, Termination(INFINITY)))
      expectSlidesThrough(w, p, so.room, seed);
  }
}

// Stage 1 rooted in the passage: solved with the room, through the passage, the path sound
// under the independent check.
TEST(FindPassages, RootsStageOneBetweenTheBoxes) {
  Way w("passages_plan", kBoxes);
  const SlidingResult r = planSliding(w.scene, *w.cm, {}, Termination(60));
  ASSERT_EQ(r.status, Status::kSolved) << r.message;
  EXPECT_EQ(r.stats.passages_found, 1);
  EXPECT_EQ(r.stats.passages_joined, 1);
  const PathCheck c = checkSlidingPath(w.scene, *w.cm, r.path);
  EXPECT_TRUE(c.ok) << c.violation;
  EXPECT_GT(test::obstacleClearance(*w.cm, r.path.configurations), kRoom);
}

// The search alone, rooted in the passage between the boxes: a dense path from the start to the
// goal through the passage, each of its local paths certified again here, and the same seed
// gives the same path.
TEST(SearchRooted, JoinsTheStartToTheGoalThroughThePassage) {
  Way w("rooted_search", kBoxes);
  std::vector<Eigen::VectorXd> first;
  for (int run = 0; run < 2; ++run) {
    SlidingStats stats;
    const RootedSearchResult r = w.search(2500, stats);
    ASSERT_TRUE(r.solved);
    EXPECT_FALSE(r.spent);
    EXPECT_EQ(stats.passages_found, 1);
    EXPECT_EQ(stats.passages_joined, 1);
    ASSERT_GE(r.path.size(), 3u);
    EXPECT_EQ(r.path.front(), w.scene.start_configuration);
    EXPECT_EQ(r.path.back(), w.goal);
    for (size_t k = 1; k < r.path.size(); ++k)
      EXPECT_TRUE(w.mf->certify({r.path[k - 1], r.path[k]})) << k;
    if (run == 0)
      first = r.path;
    else
      EXPECT_EQ(r.path, first);
  }
}

// Behind a wall across the whole region, the search stops at its budget, says so and gives no
// path.
TEST(SearchRooted, StopsAtItsBudgetBehindAWall) {
  Way w("rooted_wall",
        "environment:\n  - {name: wall, box: [0.1, 1.6, 2.0], pose: {xyz: [1.0, 0, 1.0]}}\n");
  SlidingStats stats;
  const RootedSearchResult r = w.search(300, stats);
  EXPECT_FALSE(r.solved);
  EXPECT_TRUE(r.spent);
  EXPECT_TRUE(r.path.empty());
  EXPECT_GE(w.mf->stats().samples, 300);
}

}  // namespace
}  // namespace glissade::planning
