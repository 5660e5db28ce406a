#include "core/planning/shortcut.h"

#include <algorithm>
#include <limits>

#include "core/model/configuration.h"

namespace glissade::planning {

namespace {

// Try a's stretch [i, j] of a path of n configurations: the whole path first, then random pairs;
// false when a pair is too close to have a middle.
bool pickStretch(int a, int n, std::mt19937_64& rng, int& i, int& j) {
  i = 0, j = n - 1;
  if (a == 0) return true;
  std::uniform_int_distribution<int> pick(0, n - 1);
  i = pick(rng);
  j = pick(rng);
  if (i > j) std::swap(i, j);
  return j - i >= 2;
}

}  // namespace

int shortcutPath(Manifold& mf, std::vector<Eigen::VectorXd>& path, int attempts,
                 std::mt19937_64& rng, const Termination& stop) {
  const model::RobotModel& m = mf.robot();
  int taken = 0;
  std::vector<Eigen::VectorXd> chain;
  for (int a = 0; a < attempts && !stop(); ++a) {
    const int n = static_cast<int>(path.size());
    if (n < 3) break;
    int i, j;
    if (!pickStretch(a, n, rng, i, j)) continue;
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

int straightenBase(Manifold& mf, std::vector<Eigen::VectorXd>& path, int attempts, double room,
                   std::mt19937_64& rng, const Termination& stop) {
  const int n = static_cast<int>(path.size());
  if (n < 3) return 0;
  std::vector<double> floor(n, -1);  // min(room, clearance of path[k]), measured when first needed
  auto floorAt = [&](int k) {
    if (floor[k] < 0) floor[k] = mf.obstacleDistance(path[k], room);
    return floor[k];
  };
  int taken = 0;
  std::vector<Eigen::VectorXd> moved;
  for (int a = 0; a < attempts && !stop(); ++a) {
    int i, j;
    if (!pickStretch(a, n, rng, i, j)) continue;
    // Bases placed along the chord in proportion to their way along the stretch.
    const std::vector<double> arc = model::baseArc(path, i, j);
    const Eigen::Vector2d from = path[i].head<2>(), to = path[j].head<2>();
    if (arc.back() < 1e-6 || (to - from).norm() > 0.98 * arc.back()) continue;
    moved.assign(path.begin() + i, path.begin() + j + 1);
    std::vector<std::pair<double, int>> order;  // (shift, k), the farthest shifted first
    for (int k = i + 1; k < j; ++k) {
      const Eigen::Vector2d p = from + arc[k - i] / arc.back() * (to - from);
      Eigen::VectorXd& q = moved[k - i];
      order.emplace_back((p - q.head<2>()).norm(), k);
      q = model::withBasePose(q, p.x(), p.y(), model::baseYaw(q));
    }
    std::sort(order.rbegin(), order.rend());
    // Shifted, no joint moves and no link moves against another: of validity only the obstacles
    // can change, and the floor is above valid()'s margin (path[k] is valid). The farthest
    // shifted fail first, so most failed tries stop after a query or two.
    bool free = true;
    for (size_t o = 0; o < order.size() && free; ++o) {
      const int k = order[o].second;
      const double floor_k = floorAt(k);
      free = mf.obstacleDistance(moved[k - i], floor_k) >= floor_k;
    }
    if (!free || !mf.certify(moved)) continue;
    std::copy(moved.begin() + 1, moved.end() - 1, path.begin() + i + 1);
    std::fill(floor.begin() + i + 1, floor.begin() + j, -1.0);  // measured again if needed
    ++taken;
  }
  return taken;
}

}  // namespace glissade::planning
