// Robot-vs-scene collision and distance queries on each shipped scene, at the start.
#include <benchmark/benchmark.h>

#include "core/collision/queries.h"
#include "core/collision/segment_check.h"
#include "core/model/configuration.h"
#include "core/model/kinematics.h"
#include "core/scene/scene.h"
#include "test_util.h"

namespace {

using namespace glissade;

struct SceneFixture {
  explicit SceneFixture(const std::string& name)
      : scene(scene::loadScene(test::sourcePath("scenes/" + name + ".yaml"))),
        cm(scene.robot, scene.obstacles),
        rd(*scene.robot),
        cd(cm) {
    model::forwardKinematics(*scene.robot, rd, scene.start_configuration);
    collision::updatePlacements(cm, rd, cd);
  }
  scene::Scene scene;
  collision::CollisionModel cm;
  model::RobotData rd;
  collision::CollisionData cd;
};

SceneFixture& fixture(const std::string& name) {
  static std::map<std::string, std::unique_ptr<SceneFixture>> all;
  auto& f = all[name];
  if (!f) f = std::make_unique<SceneFixture>(name);
  return *f;
}

void BM_Collide(benchmark::State& state, const std::string& name) {
  auto& f = fixture(name);
  for (auto _ : state) {
    model::forwardKinematics(*f.scene.robot, f.rd, f.scene.start_configuration);
    collision::updatePlacements(f.cm, f.rd, f.cd);
    benchmark::DoNotOptimize(collision::inCollision(f.cm, f.cd));
  }
}

void BM_Distance(benchmark::State& state, const std::string& name) {
  auto& f = fixture(name);
  for (auto _ : state) {
    model::forwardKinematics(*f.scene.robot, f.rd, f.scene.start_configuration);
    collision::updatePlacements(f.cm, f.rd, f.cd);
    benchmark::DoNotOptimize(collision::minimumDistance(f.cm, f.cd).distance);
  }
}

// A 5 cm base translation with a small joint motion: a typical planner edge.
void BM_CertifiedSegment(benchmark::State& state, const std::string& name) {
  auto& f = fixture(name);
  const Eigen::VectorXd q0 = f.scene.start_configuration;
  Eigen::VectorXd v = Eigen::VectorXd::Zero(f.scene.robot->nv);
  v[0] = 0.05;
  for (int i = 6; i < f.scene.robot->nv; ++i) v[i] = 0.02;
  const Eigen::VectorXd q1 = model::integrate(*f.scene.robot, q0, v);
  int steps = 0;
  for (auto _ : state) steps = collision::checkSegment(f.cm, f.rd, f.cd, q0, q1).steps;
  state.counters["steps"] = steps;
}

#define SCENE_BENCH(fn, scene) BENCHMARK_CAPTURE(fn, scene, #scene)
SCENE_BENCH(BM_Collide, chairs);
SCENE_BENCH(BM_Collide, cluttered);
SCENE_BENCH(BM_Collide, apartment);
SCENE_BENCH(BM_Distance, chairs);
SCENE_BENCH(BM_Distance, cluttered);
SCENE_BENCH(BM_Distance, apartment);
SCENE_BENCH(BM_CertifiedSegment, chairs);
SCENE_BENCH(BM_CertifiedSegment, cluttered);
SCENE_BENCH(BM_CertifiedSegment, apartment);

}  // namespace
