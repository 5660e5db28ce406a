// Kinematics on the 36-DoF shipped humanoid.
#include <benchmark/benchmark.h>

#include "core/model/configuration.h"
#include "core/model/kinematics.h"
#include "core/model/robot_loader.h"
#include "test_util.h"

namespace {

using namespace glissade::model;

struct Fixture {
  Fixture() : robot(loadRobot(glissade::test::robotProfile())), data(*robot) {
    std::mt19937_64 rng(1);
    q = randomConfiguration(*robot, rng, Eigen::Vector3d::Zero(), Eigen::Vector3d::Ones());
  }
  RobotModelPtr robot;
  RobotData data;
  Eigen::VectorXd q;
};

Fixture& fixture() {
  static Fixture f;
  return f;
}

void BM_ForwardKinematics(benchmark::State& state) {
  auto& f = fixture();
  for (auto _ : state) {
    forwardKinematics(*f.robot, f.data, f.q);
    benchmark::DoNotOptimize(f.data.oMl.back());
  }
}
BENCHMARK(BM_ForwardKinematics);

void BM_AllFrameJacobians(benchmark::State& state) {
  auto& f = fixture();
  Matrix6Xd J(6, f.robot->nv);
  forwardKinematics(*f.robot, f.data, f.q);
  for (auto _ : state) {
    for (int i = 0; i < static_cast<int>(f.robot->frames.size()); ++i) {
      frameJacobian(*f.robot, f.data, i, ReferenceFrame::kWorldAligned, J);
      benchmark::DoNotOptimize(J.data());
    }
  }
  state.counters["frames"] = static_cast<double>(f.robot->frames.size());
}
BENCHMARK(BM_AllFrameJacobians);

void BM_ComAndComJacobian(benchmark::State& state) {
  auto& f = fixture();
  Eigen::Matrix3Xd J(3, f.robot->nv);
  forwardKinematics(*f.robot, f.data, f.q);
  for (auto _ : state) {
    centerOfMass(*f.robot, f.data);
    comJacobian(*f.robot, f.data, J);
    benchmark::DoNotOptimize(J.data());
  }
}
BENCHMARK(BM_ComAndComJacobian);

void BM_FkComAndAllJacobians(benchmark::State& state) {
  auto& f = fixture();
  Matrix6Xd J(6, f.robot->nv);
  Eigen::Matrix3Xd Jc(3, f.robot->nv);
  for (auto _ : state) {
    forwardKinematics(*f.robot, f.data, f.q);
    centerOfMass(*f.robot, f.data);
    comJacobian(*f.robot, f.data, Jc);
    for (int i = 0; i < static_cast<int>(f.robot->frames.size()); ++i)
      frameJacobian(*f.robot, f.data, i, ReferenceFrame::kWorldAligned, J);
    benchmark::DoNotOptimize(J.data());
  }
}
BENCHMARK(BM_FkComAndAllJacobians);

void BM_Integrate(benchmark::State& state) {
  auto& f = fixture();
  const Eigen::VectorXd v = Eigen::VectorXd::Constant(f.robot->nv, 0.01);
  for (auto _ : state) benchmark::DoNotOptimize(integrate(*f.robot, f.q, v));
}
BENCHMARK(BM_Integrate);

}  // namespace
