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

// min(room, clearance of path[k]): what a shortcut's configurations keep from the obstacles,
// measured when first needed and again once path[k] has moved.
class Floors {
 public:
  Floors(Manifold& mf, std::vector<Eigen::VectorXd>& path, double room)
      : mf_(mf), path_(path), room_(room), floor_(path.size(), -1) {}
  double at(int k) {
    if (floor_[k] < 0) floor_[k] = mf_.obstacleDistance(path_[k], room_);
    return floor_[k];
  }
  // Puts the inside of `moved` (path[i] .. path[i + moved.size() - 1]) in its place when each
  // moved configuration passes ok(q, floor, k) and the stretch is certified. `order` holds (move,
  // k): the farthest moved are checked first, and fail first, so most failed tries stop after a
  // query or two.
  template <class Ok>
  bool replaceIf(std::vector<Eigen::VectorXd>& moved, int i,
                 std::vector<std::pair<double, int>>& order, Ok ok) {
    std::sort(order.rbegin(), order.rend());
    for (const auto& [moved_by, k] : order)
      if (!ok(moved[k - i], at(k), k)) return false;
    if (!mf_.certify(moved)) return false;
    std::copy(moved.begin() + 1, moved.end() - 1, path_.begin() + i + 1);
    std::fill(floor_.begin() + i + 1, floor_.begin() + i + moved.size() - 1, -1.0);
    return true;
  }
  // Puts `chain` (path[i] .. path[j]) in place of that stretch; the ends keep their floors.
  void splice(int i, int j, const std::vector<Eigen::VectorXd>& chain) {
    path_.erase(path_.begin() + i + 1, path_.begin() + j);
    path_.insert(path_.begin() + i + 1, chain.begin() + 1, chain.end() - 1);
    floor_.erase(floor_.begin() + i + 1, floor_.begin() + j);
    floor_.insert(floor_.begin() + i + 1, chain.size() - 2, -1.0);
  }

 private:
  Manifold& mf_;
  std::vector<Eigen::VectorXd>& path_;
  double room_;
  std::vector<double> floor_;
};

}  // namespace

int shortcutPath(Manifold& mf, std::vector<Eigen::VectorXd>& path, int attempts, double room,
                 std::mt19937_64& rng, const Termination& stop) {
  const model::RobotModel& m = mf.robot();
  int taken = 0;
  std::vector<Eigen::VectorXd> chain;
  Floors floors(mf, path, room);
  for (int a = 0; a < attempts && !stop(); ++a) {
    const int n = static_cast<int>(path.size());
    if (n < 3) break;
    int i, j;
    if (!pickStretch(a, n, rng, i, j)) continue;
    double current = 0;
    for (int k = i; k < j; ++k) current += model::distance(m, path[k], path[k + 1]);
    // No walk from i to j is shorter than their distance: a stretch already that straight is
    // left without projecting a step.
    if (model::distance(m, path[i], path[j]) >= 0.95 * current) continue;
    if (!mf.walk(path[i], path[j], 0.95 * current, chain) || !mf.certify(chain)) continue;
    // The walk keeps the room the stretch kept (up to `room`): a shortcut drawn taut along an
    // obstacle leaves the walk's sway none, and the walk is cut there.
    double floor = room;
    for (int k = i; k <= j; ++k) floor = std::min(floor, floors.at(k));
    bool roomy = true;
    for (size_t k = 1; k + 1 < chain.size() && roomy; ++k)
      roomy = mf.obstacleDistance(chain[k], floor) >= floor;
    if (!roomy) continue;
    floors.splice(i, j, chain);
    ++taken;
  }
  return taken;
}

int straightenBase(Manifold& mf, std::vector<Eigen::VectorXd>& path, int attempts, double room,
                   std::mt19937_64& rng, const Termination& stop) {
  const int n = static_cast<int>(path.size());
  if (n < 3) return 0;
  Floors floors(mf, path, room);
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
    std::vector<std::pair<double, int>> order;  // (shift, k)
    for (int k = i + 1; k < j; ++k) {
      const Eigen::Vector2d p = from + arc[k - i] / arc.back() * (to - from);
      Eigen::VectorXd& q = moved[k - i];
      order.emplace_back((p - q.head<2>()).norm(), k);
      q = model::withBasePose(q, p.x(), p.y(), model::baseYaw(q));
    }
    // Shifted, no joint moves and no link moves against another: of validity only the obstacles
    // can change, and the floor is above valid()'s margin (path[k] is valid).
    taken += floors.replaceIf(moved, i, order, [&](const Eigen::VectorXd& q, double floor, int) {
      return mf.obstacleDistance(q, floor) >= floor;
    });
  }
  return taken;
}

std::vector<std::vector<int>> limbGroups(const model::RobotModel& m) {
  const int n = static_cast<int>(m.links.size());
  std::vector<bool> skip = m.onFootChains();
  for (int l : m.locked_joints) skip[l] = true;
  // Children with a dof in their subtree: a fixed sensor frame does not split an arm.
  std::vector<bool> moves(n, false);
  for (int l = n - 1; l >= 0; --l) {
    moves[l] = moves[l] || m.links[l].nv() == 1;
    if (m.links[l].parent >= 0 && moves[l]) moves[m.links[l].parent] = true;
  }
  std::vector<int> branches(n, 0);
  for (int l = 0; l < n; ++l)
    if (m.links[l].parent >= 0 && moves[l]) ++branches[m.links[l].parent];
  std::vector<int> key(n, -1), index;  // key: the limb's top link
  std::vector<std::vector<int>> out;
  for (int l = 0; l < n; ++l) {
    const int p = m.links[l].parent;
    if (p < 0) continue;
    key[l] = branches[p] > 1 || key[p] < 0 ? l : key[p];
    if (skip[l] || m.links[l].nv() != 1) continue;
    const auto it = std::find(index.begin(), index.end(), key[l]);
    if (it == index.end()) {
      index.push_back(key[l]);
      out.push_back({m.links[l].idx_q});
    } else {
      out[it - index.begin()].push_back(m.links[l].idx_q);
    }
  }
  return out;
}

int straightenLimbs(Manifold& mf, std::vector<Eigen::VectorXd>& path, int attempts, double room,
                    std::mt19937_64& rng, const Termination& stop) {
  const int n = static_cast<int>(path.size());
  const std::vector<std::vector<int>> groups = limbGroups(mf.robot());
  if (n < 3 || groups.empty()) return 0;
  const int g_count = static_cast<int>(groups.size());
  Floors floors(mf, path, room);
  int taken = 0;
  std::vector<Eigen::VectorXd> moved;
  std::vector<Eigen::VectorXd> parts;
  std::vector<double> travel;
  std::vector<std::pair<double, int>> order;
  for (int a = 0; a < attempts && !stop(); ++a) {
    const std::vector<int>& g = groups[a % g_count];
    int i, j;
    if (!pickStretch(a < g_count ? 0 : a, n, rng, i, j)) continue;
    // The limb's joints along the stretch (Eigen 3.4 indexes by a list), and its travel.
    parts.clear();
    travel.assign(1, 0.0);
    for (int k = i; k <= j; ++k) {
      parts.emplace_back(path[k](g));
      if (k > i) travel.push_back(travel.back() + (parts.back() - parts[parts.size() - 2]).norm());
    }
    const Eigen::VectorXd &from = parts.front(), &to = parts.back();
    if (travel.back() < 1e-6 || (to - from).norm() > 0.98 * travel.back()) continue;
    moved.assign(path.begin() + i, path.begin() + j + 1);
    order.clear();  // (move, k)
    for (int k = i + 1; k < j; ++k) {
      const Eigen::VectorXd v = from + travel[k - i] / travel.back() * (to - from);
      order.emplace_back((v - parts[k - i]).norm(), k);
      moved[k - i](g) = v;
    }
    // Projected at the CoM height it had: a knee bend under a bar stays where it was.
    const bool ducks = mf.comLow() < mf.comHigh();
    taken += floors.replaceIf(moved, i, order, [&](Eigen::VectorXd& q, double floor, int k) {
      const double height = ducks ? mf.comHeight(path[k]) : mf.comHigh();
      return mf.project(q, height) && mf.valid(q) && mf.obstacleDistance(q, floor) >= floor;
    });
  }
  return taken;
}

}  // namespace glissade::planning
