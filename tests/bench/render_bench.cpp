// Frame time of the offscreen renderer (OSMesa, llvmpipe) at 1280x720 on each shipped scene.
#include <benchmark/benchmark.h>

#include "core/model/kinematics.h"
#include "core/scene/scene.h"
#include "render/gl_renderer.h"
#include "render/osmesa_context.h"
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

}  // namespace
