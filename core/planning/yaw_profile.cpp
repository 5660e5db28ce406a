#include "core/planning/yaw_profile.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/model/configuration.h"

namespace glissade::planning {

namespace {

enum Known : char { kUnknown, kFree, kBlocked };

// The lattice of candidate yaws: configuration k's candidate 0 is its own yaw, candidate i > 0 the
// yaw 2 pi (i - 1) / yaws, the same for every configuration (a stretch can hold one yaw, not one
// that jitters with the path's). The ends have their own yaw only.
class YawLattice {
 public:
  YawLattice(Manifold& mf, const std::vector<Eigen::VectorXd>& path, const WalkRates& r,
             const YawProfileOptions& o)
      : mf_(mf), path_(path), o_(o), n_(static_cast<int>(path.size())), K_(o.yaws + 1) {
    node_.assign(static_cast<size_t>(n_) * K_, kUnknown);
    edge_.assign(static_cast<size_t>(n_) * K_ * K_, kUnknown);
    cost_.resize(edge_.size());
    floor_.assign(n_, -1);
    for (int k = 0; k < n_; ++k) node_[k * K_] = kFree;  // the path is valid
    for (int k = 0; k + 1 < n_; ++k) {
      edge_[index(k, 0, 0)] = kFree;
      const Eigen::Vector2d d = path[k + 1].head<2>() - path[k].head<2>();
      for (int i = 0; i < K_; ++i)
        for (int j = 0; j < K_; ++j) {
          const double y0 = yaw(k, i), y1 = yaw(k + 1, j);
          const double turn = std::remainder(y1 - y0, 2 * M_PI), heading = y0 + 0.5 * turn;
          const double back = -std::cos(heading) * d.x() - std::sin(heading) * d.y();
          cost_[index(k, i, j)] = walkTime(r, d, y0, y1) + o.turn_cost * std::abs(turn) +
                                  o.backward_cost * std::max(back, 0.0);
        }
    }
  }

  // The quickest profile over what is not known blocked (optimistic) or over what is known free;
  // the candidate index of each configuration.
  std::vector<int> quickest(bool optimistic) const {
    const double inf = std::numeric_limits<double>::infinity();
    std::vector<double> best(static_cast<size_t>(n_) * K_, inf);
    std::vector<int> from(best.size(), 0);
    best[0] = 0;
    auto usable = [&](char c) { return optimistic ? c != kBlocked : c == kFree; };
    for (int k = 1; k < n_; ++k)
      for (int j = 0; j < candidates(k); ++j) {
        if (!usable(node_[k * K_ + j])) continue;
        for (int i = 0; i < candidates(k - 1); ++i) {
          const size_t e = index(k - 1, i, j);
          const double c = best[(k - 1) * K_ + i] + cost_[e];
          if (usable(edge_[e]) && c < best[k * K_ + j]) {
            best[k * K_ + j] = c;
            from[k * K_ + j] = i;
          }
        }
      }
    std::vector<int> pick(n_, 0);
    for (int k = n_ - 1; k > 0; --k) pick[k - 1] = from[k * K_ + pick[k]];
    return pick;
  }

  // Checks the nodes, then (when they are all free) the segments of a profile; true when all
  // are free.
  bool check(const std::vector<int>& pick) {
    bool free = true;
    for (int k = 1; k + 1 < n_; ++k) free &= nodeFree(k, pick[k]);
    if (!free) return false;
    for (int k = 0; k + 1 < n_; ++k) {
      char& e = edge_[index(k, pick[k], pick[k + 1])];
      if (e == kUnknown)
        e = mf_.certify({at(k, pick[k]), at(k + 1, pick[k + 1])}) ? kFree : kBlocked;
      free &= e == kFree;
    }
    return free;
  }

  // Walk time of the profile from configuration a to b.
  double cost(const std::vector<int>& pick, int a, int b) const {
    double t = 0;
    for (int k = a; k < b; ++k) t += cost_[index(k, pick[k], pick[k + 1])];
    return t;
  }

  Eigen::VectorXd at(int k, int i) const {
    const Eigen::VectorXd& q = path_[k];
    return i == 0 ? q : model::withBasePose(q, q[0], q[1], yaw(k, i));
  }

 private:
  int candidates(int k) const { return k == 0 || k == n_ - 1 ? 1 : K_; }
  double yaw(int k, int i) const {
    return i == 0 ? model::baseYaw(path_[k]) : 2 * M_PI * (i - 1) / (K_ - 1);
  }
  size_t index(int k, int i, int j) const { return (static_cast<size_t>(k) * K_ + i) * K_ + j; }
  // A turn about the vertical moves no joint and no link against another: of validity only the
  // obstacles can change, and the candidate keeps the configuration's room up to o_.room.
  bool nodeFree(int k, int i) {
    char& c = node_[k * K_ + i];
    if (c == kUnknown) {
      if (floor_[k] < 0) floor_[k] = mf_.obstacleDistance(path_[k], o_.room);
      c = mf_.obstacleDistance(at(k, i), floor_[k]) >= floor_[k] ? kFree : kBlocked;
    }
    return c == kFree;
  }

  Manifold& mf_;
  const std::vector<Eigen::VectorXd>& path_;
  const YawProfileOptions& o_;
  int n_, K_;
  std::vector<char> node_, edge_;
  std::vector<double> cost_, floor_;
};

}  // namespace

int profileYaws(Manifold& mf, std::vector<Eigen::VectorXd>& path, const WalkRates& rates,
                const YawProfileOptions& o, const Termination& stop) {
  const int n = static_cast<int>(path.size());
  if (!o.enabled || n < 3 || o.yaws < 2) return 0;
  YawLattice lattice(mf, path, rates, o);
  std::vector<int> pick;
  bool found = false;
  for (int round = 0; round < o.rounds && !found; ++round) {
    if (stop()) return 0;
    pick = lattice.quickest(true);
    found = lattice.check(pick);
  }
  if (!found) pick = lattice.quickest(false);  // the path itself at worst
  // A turned stretch that saves the walk less than least_saving is left as it was: the model
  // takes the gait's bounds, not the footsteps placed within them, and those walk a small
  // wobble of the yaw slower than it says.
  std::vector<int> same(n, 0);
  for (int a = 1; a + 1 < n; ++a) {
    if (pick[a] == 0) continue;
    int b = a;
    while (b + 2 < n && pick[b + 1] != 0) ++b;
    if (lattice.cost(same, a - 1, b + 1) - lattice.cost(pick, a - 1, b + 1) < o.least_saving)
      std::fill(pick.begin() + a, pick.begin() + b + 1, 0);
    a = b;
  }
  int turned = 0;
  for (int k = 1; k + 1 < n; ++k)
    if (pick[k] != 0) {
      path[k] = lattice.at(k, pick[k]);
      ++turned;
    }
  return turned;
}

}  // namespace glissade::planning
