#pragma once
// A straight sliding path in free space for the stage-2 tests and benchmarks.
#include <algorithm>

#include "core/constraints/projector.h"
#include "core/constraints/stability.h"
#include "core/model/robot_loader.h"
#include "core/planning/sliding_path.h"
#include "test_util.h"

namespace glissade::test {

/// The shipped robot standing at x = 0 .. 0.05 n m, each configuration projected onto the
/// static-stability manifold; with a turn, its yaw goes 0 .. turn (n - turn_from) rad on the
/// way, from configuration turn_from on; all of it turned by yaw0 (pi / 2: a walk sideways).
struct StraightPath {
  explicit StraightPath(int n = 24, double turn = 0, int turn_from = 0, double yaw0 = 0) {
    const Eigen::VectorXd ref = m->halfSittingAt(0, 0, 0);
    constraints::Projector p(m, {{constraints::staticStability(*m, ref), true}});
    for (int i = 0; i <= n; ++i) {
      Eigen::VectorXd q = m->halfSittingAt(0.05 * i, 0, yaw0 + turn * std::max(0, i - turn_from));
      ok = p.project(q).success && ok;
      path.configurations.push_back(q);
    }
    planning::computeParameter(*m, path);
  }
  model::RobotModelPtr m = model::loadRobot(robotProfile());
  planning::SlidingPath path;
  bool ok = true;
};

}  // namespace glissade::test
