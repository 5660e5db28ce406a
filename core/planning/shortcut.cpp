#include "core/planning/shortcut.h"

#include <limits>

#include "core/model/configuration.h"

namespace glissade::planning {

int shortcutPath(Manifold& mf, std::vector<Eigen::VectorXd>& path, int attempts,
                 std::mt19937_64& rng, const Termination& stop) {
  const model::RobotModel& m = mf.robot();
  int taken = 0;
  std::vector<Eigen::VectorXd> chain;
  for (int a = 0; a < attempts && !stop(); ++a) {
    const int n = static_cast<int>(path.size());
    if (n < 3) break;
    int i = 0, j = n - 1;
    if (a > 0) {
      std::uniform_int_distribution<int> pick(0, n - 1);
      i = pick(rng);
      j = pick(rng);
      if (i > j) std::swap(i, j);
      if (j - i < 2) continue;
    }
    double current = 0;
    for (int k = i; k < j; ++k) current += model::distance(m, path[k], path[k + 1]);
    if (!mf.walk(path[i], path[j], 0.95 * current, chain) || !mf.certify(chain)) continue;
    // chain runs path[i] .. path[j]: splice it in place of the stretch.
    std::vector<Eigen::VectorXd> out(path.begin(), path.begin() + i);
    out.insert(out.end(), chain.begin(), chain.end());
    out.insert(out.end(), path.begin() + j + 1, path.end());
    path = std::move(out);
    ++taken;
  }
  return taken;
}

}  // namespace glissade::planning
