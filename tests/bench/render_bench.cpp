// Frame time of the offscreen renderer (OSMesa, llvmpipe) at 1280x720 on each shipped scene, and
// the CPU side of a playback frame.
#include <benchmark/benchmark.h>

#include "core/model/kinematics.h"
#include "core/planning/sliding_planner.h"
#include "core/scene/scene.h"
#include "core/walk/walk_planner.h"
#include "render/gl_renderer.h"
#include "render/mesh_batch.h"
#include "render/osmesa_context.h"
#include "render/picking.h"
#include "render/scene_draw.h"
#include "test_util.h"

namespace {

void BM_RenderFrame(benchmark::State& state, const char* scene_file) {
  using namespace glissade;
  const scene::Scene s = scene::loadScene(test::sourcePath(scene_file));
  model::RobotData d(*s.robot);
  model::forwardKinematics(*s.robot, d, s.start_configuration);
  render::DrawList list;
  render::addEnvironment(list, s);
  render::addRobot(list, *s.robot, d);
  const Eigen::AlignedBox3d box = list.bounds;
  render::addFloorGrid(list, box);
  const render::Camera camera = render::frameBox(box, 1280.0 / 720);
  render::OsmesaContext context;
  render::GlRenderer renderer(context.procAddress());
  renderer.image(list, camera, 1280, 720);  // meshes uploaded once
  for (auto _ : state) benchmark::DoNotOptimize(renderer.image(list, camera, 1280, 720));
  const render::RenderStats& st = renderer.stats();
  state.counters["draws"] = st.draws;
  state.counters["triangles"] = static_cast<double>(st.triangles);
  state.SetLabel("1280x720, 4x MSAA, read back");
}

BENCHMARK_CAPTURE(BM_RenderFrame, chairs, "scenes/chairs.yaml")
    ->Unit(benchmark::kMillisecond)
    ->MinTime(1);  // llvmpipe compiles its first frames: let them pass
BENCHMARK_CAPTURE(BM_RenderFrame, cluttered, "scenes/cluttered.yaml")
    ->Unit(benchmark::kMillisecond)
    ->MinTime(1);
BENCHMARK_CAPTURE(BM_RenderFrame, apartment, "scenes/apartment.yaml")
    ->Unit(benchmark::kMillisecond)
    ->MinTime(1);
BENCHMARK_CAPTURE(BM_RenderFrame, building, "scenes/building.yaml")
    ->Unit(benchmark::kMillisecond)
    ->MinTime(1);

// The CPU side of a frame of a big scene: its draw list with the robot at the start.
void BM_SceneDrawList(benchmark::State& state, const char* scene_file) {
  using namespace glissade;
  const scene::Scene s = scene::loadScene(test::sourcePath(scene_file));
  for (auto _ : state)
    benchmark::DoNotOptimize(render::sceneDrawList(s, s.start_configuration, {}, {}));
  state.SetLabel(std::to_string(s.visuals.size()) + " visuals");
}
BENCHMARK_CAPTURE(BM_SceneDrawList, building, "scenes/building.yaml")
    ->Unit(benchmark::kMicrosecond);

// Merging a big scene's objects for drawing (done again whenever an object is edited).
void BM_BatchMeshes(benchmark::State& state, const char* scene_file) {
  using namespace glissade;
  const scene::Scene s = scene::loadScene(test::sourcePath(scene_file));
  render::DrawList list;
  render::addEnvironment(list, s);
  std::vector<const render::DrawMesh*> meshes;
  for (const auto& m : list.meshes) meshes.push_back(&m);
  size_t triangles = 0;
  for (auto _ : state) {
    const std::vector<render::MeshBatch> b = render::batchMeshes(meshes);
    triangles = 0;
    for (const auto& x : b) triangles += x.mesh->triangles.size();
  }
  state.counters["triangles"] = static_cast<double>(triangles);
}
BENCHMARK_CAPTURE(BM_BatchMeshes, building, "scenes/building.yaml")->Unit(benchmark::kMillisecond);

}  // namespace

namespace {

// What the desktop app does on the CPU for each frame of a playback: the draw list of the
// apartment with the walk's overlays at a time, and a pick under the cursor.
struct PlannedApartment {
  glissade::scene::Scene scene;
  glissade::planning::SlidingResult sliding;
  glissade::walk::WalkPlan walk;
  PlannedApartment() {
    using namespace glissade;
    scene = scene::loadScene(test::sourcePath("scenes/apartment.yaml"));
    const collision::CollisionModel cm(scene.robot, scene.obstacles);
    sliding = planning::planSliding(scene, cm, {}, planning::Termination(60));
    walk =
        walk::planWalk(cm, sliding.path, sliding.start, scene.walk, {}, planning::Termination(60));
  }
};

const PlannedApartment& plannedApartment() {
  static const PlannedApartment p;
  return p;
}

void BM_PlaybackDrawList(benchmark::State& state) {
  using namespace glissade;
  const PlannedApartment& p = plannedApartment();
  if (!p.walk.ok) return state.SkipWithError("apartment did not plan");
  const walk::WalkTrajectory& w = p.walk.trajectory;
  double t = w.samples.front().t;
  for (auto _ : state) {
    t = t + 1.0 / 30 > w.samples.back().t ? w.samples.front().t : t + 1.0 / 30;
    const Eigen::VectorXd& q = w.samples[render::sampleAt(w, t)].q;
    benchmark::DoNotOptimize(render::sceneDrawList(p.scene, q, {&p.sliding.path, &w, t}, {}));
  }
  state.SetLabel("apartment walk, every overlay");
}
BENCHMARK(BM_PlaybackDrawList)->Unit(benchmark::kMicrosecond);

void BM_PickUnderCursor(benchmark::State& state) {
  using namespace glissade;
  const PlannedApartment& p = plannedApartment();
  Eigen::AlignedBox3d box;
  const render::DrawList list =
      render::sceneDrawList(p.scene, p.scene.start_configuration, {}, {}, &box);
  const render::Camera camera = render::frameBox(box, 1280.0 / 800);
  int k = 0;
  for (auto _ : state) {
    // A sweep of cursor positions over the view.
    const double px = 64 + (k * 37) % 1152, py = 40 + (k * 23) % 720;
    ++k;
    benchmark::DoNotOptimize(render::pickMesh(list, render::rayThrough(camera, px, py, 1280, 800)));
  }
  state.SetLabel("apartment, 1280x800 view");
}
BENCHMARK(BM_PickUnderCursor)->Unit(benchmark::kMicrosecond);

}  // namespace
