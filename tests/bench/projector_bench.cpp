// Stage-1 projection onto the static-stability manifold, from random and from nearby
// configurations.
#include <benchmark/benchmark.h>

#include <random>

#include "core/constraints/projector.h"
#include "core/constraints/stability.h"
#include "core/model/configuration.h"
#include "core/model/robot_loader.h"
#include "test_util.h"

namespace {

using namespace glissade;

struct Fixture {
  model::RobotModelPtr m = model::loadRobot(test::robotProfile());
  Eigen::VectorXd ref = m->halfSittingAt(0, 0, 0);
  constraints::Projector projector{m, {{constraints::staticStability(*m, ref), true}}};
};

Fixture& fixture() {
  static Fixture f;
  return f;
}

// Projects configurations from `draw` (untimed), reporting success rate and mean iterations.
template <typename Draw>
void projectDrawn(benchmark::State& state, Draw draw) {
  auto& f = fixture();
  long ok = 0, n = 0, iters = 0;
  for (auto _ : state) {
    state.PauseTiming();
    Eigen::VectorXd q = draw();
    state.ResumeTiming();
    const auto r = f.projector.project(q);
    ok += r.success;
    iters += r.iterations;
    ++n;
  }
  state.counters["success"] = static_cast<double>(ok) / n;
  state.counters["iterations"] = static_cast<double>(iters) / n;
}

// Planner-like samples: base anywhere in 4 x 4 m, any yaw, every joint over half its half-range
// around half-sitting (ManifoldSampler gives the legs only a tenth: these are harder).
void BM_ProjectRandom(benchmark::State& state) {
  auto& f = fixture();
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> u(-1, 1);
  projectDrawn(state, [&] {
    Eigen::VectorXd q = f.m->halfSittingAt(2 * u(rng), 2 * u(rng), M_PI * u(rng));
    model::perturbJoints(*f.m, q, Eigen::VectorXd::Constant(f.m->nq, 0.5), rng);
    return q;
  });
}
BENCHMARK(BM_ProjectRandom);

// A planner step: 0.1 away (configuration distance) from a point of the manifold.
void BM_ProjectNearby(benchmark::State& state) {
  auto& f = fixture();
  std::mt19937_64 rng(2);
  std::normal_distribution<double> g(0, 0.1 / 6);
  Eigen::VectorXd base = f.ref;
  f.projector.project(base);
  projectDrawn(state, [&] {
    Eigen::VectorXd v(f.m->nv);
    for (int i = 0; i < v.size(); ++i) v[i] = g(rng);
    return Eigen::VectorXd(model::integrate(*f.m, base, v));
  });
}
BENCHMARK(BM_ProjectNearby);

}  // namespace
