// Stage 2 on a straight 1.2 m sliding path in free space: footsteps, preview control and the
// whole-body IK at every 5 ms sample. Reports the walk's duration over the time it took.
#include <benchmark/benchmark.h>

#include "core/model/kinematics.h"
#include "core/walk/walk_generator.h"
#include "core/walk_fixtures.h"

namespace {

using namespace glissade;

void BM_AnimateStraightWalk(benchmark::State& state) {
  static const test::StraightPath sp;
  const Eigen::VectorXd& q0 = sp.path.configurations.front();
  model::RobotData d(*sp.m);
  model::forwardKinematics(*sp.m, d, q0);
  walk::PreviewParameters pp;
  pp.zc = model::centerOfMass(*sp.m, d).z();
  const walk::PreviewGains gains = walk::computePreviewGains(pp);
  double duration = 0;
  size_t samples = 0;
  for (auto _ : state) {
    const auto r = walk::animatePiece(sp.m, sp.path, 0, sp.path.length(), q0, {}, gains);
    duration = r.trajectory.duration();
    samples = r.trajectory.samples.size();
  }
  state.counters["walk_seconds"] = duration;
  state.counters["samples"] = static_cast<double>(samples);
  state.counters["realtime_factor"] =
      benchmark::Counter(duration * state.iterations(), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_AnimateStraightWalk)->Unit(benchmark::kMillisecond);

}  // namespace
