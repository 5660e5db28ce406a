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

// The planner's samples: base anywhere in 4 x 4 m, any yaw, upper-body joints over half their
// half-range around half-sitting (legs over a tenth): what ManifoldSampler draws.
void BM_ProjectRandom(benchmark::State& state) {
  auto& f = fixture();
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> u(-1, 1);
  projectDrawn(state, [&] {
    Eigen::VectorXd q = f.m->halfSittingAt(2 * u(rng), 2 * u(rng), M_PI * u(rng));
    for (const auto& l : f.m->links)
      if (l.idx_q >= 0 && l.joint_type != model::JointType::FreeFlyer)
        q[l.idx_q] += 0.25 * (f.m->upper[l.idx_q] - f.m->lower[l.idx_q]) * u(rng);
    model::clampToLimits(*f.m, q);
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
