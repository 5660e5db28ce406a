#include "core/planning/manifold.h"

#include <algorithm>
#include <cmath>

#include "core/io/format.h"
#include "core/model/configuration.h"
#include "core/model/kinematics.h"
#include "core/model/static_load.h"

namespace glissade::planning {

namespace {

// The levels' CoM band, [0, 0] if none: the first CoM-height constraint's.
std::pair<double, double> comBand(const std::vector<constraints::Level>& levels) {
  for (const auto& level : levels)
    for (const auto& c : level.constraints)
      if (double lo, hi; constraints::comHeightBand(*c, lo, hi)) return {lo, hi};
  return {0, 0};
}

// The levels with their CoM band replaced by a height.
std::vector<constraints::Level> heldAt(std::vector<constraints::Level> levels, double height) {
  for (auto& level : levels)
    for (auto& c : level.constraints)
      if (double lo, hi; constraints::comHeightBand(*c, lo, hi) && lo < hi)
        c = constraints::comHeight(height);
  return levels;
}

}  // namespace

Manifold::Manifold(const collision::CollisionModel& cm, std::vector<constraints::Level> levels,
                   ManifoldOptions options)
    : Manifold(cm, std::move(levels), options, comBand(levels)) {}

Manifold::Manifold(const collision::CollisionModel& cm, std::vector<constraints::Level>&& levels,
                   ManifoldOptions options, std::pair<double, double> band)
    : cm_(cm),
      options_(options),
      levels_(std::move(levels)),
      low_(band.first),
      high_(band.second),
      pinned_(high_),
      projector_(cm.robotPtr(), heldAt(levels_, high_), {options.tolerance}),
      rdata_(cm.robot()),
      cdata_(cm) {
  if (low_ < high_)
    banded_ = std::make_unique<constraints::Projector>(
        cm.robotPtr(), levels_, constraints::ProjectorOptions{options.tolerance});
}

void Manifold::pinAt(double height) {
  // A configuration projected at the top reads back within the tolerance of it: the top.
  height = height > high_ - 1e-4 ? high_ : std::max(height, low_);
  if (height == pinned_) return;
  projector_.setLevels(heldAt(levels_, height));
  pinned_ = height;
}

bool Manifold::project(Eigen::VectorXd& q) {
  return project(q, high_);
}

bool Manifold::project(Eigen::VectorXd& q, double height) {
  pinAt(height);
  ++stats_.projections;
  const bool ok = projector_.project(q).success;
  if (!ok) ++stats_.projection_failures;
  return ok;
}

double Manifold::comHeight(const Eigen::VectorXd& q) {
  model::forwardKinematics(robot(), rdata_, q);
  return model::centerOfMass(robot(), rdata_).z();
}

double Manifold::residual(const Eigen::VectorXd& q, std::string* worst) {
  return (banded_ ? *banded_ : projector_).residual(q, worst);
}

bool Manifold::valid(const Eigen::VectorXd& q) {
  ++stats_.state_checks;
  if (!model::withinLimits(robot(), q, 1e-9)) return false;
  model::forwardKinematics(robot(), rdata_, q);
  if (!loadWithin()) return false;
  collision::updatePlacements(cm_, rdata_, cdata_);
  return !collision::inCollision(cm_, cdata_);
}

bool Manifold::loadWithin() {
  if (!std::isfinite(options_.load_limit)) return true;
  model::centerOfMass(robot(), rdata_);
  return model::upperBodyLoadRatio(robot(), rdata_) <= options_.load_limit;
}

std::string Manifold::overloaded(const Eigen::VectorXd& q) {
  if (!std::isfinite(options_.load_limit)) return {};
  const model::RobotModel& m = robot();
  model::forwardKinematics(m, rdata_, q);
  model::centerOfMass(m, rdata_);
  int dof = -1;
  if (model::upperBodyLoadRatio(m, rdata_, &dof) <= options_.load_limit) return {};
  const double tau = std::abs(model::upperBodyLoad(m, rdata_)[dof]);
  std::string name = "dof " + std::to_string(dof);
  for (const auto& l : m.links)
    if (l.idx_v == dof) name = l.joint_name;
  return name + " needs " + io::fmt(tau) + " N m to hold the upper body, over " +
         io::fmt(100 * options_.load_limit) + " % of its " + io::fmt(m.effort_limit[dof]) +
         " N m effort limit";
}

bool Manifold::carried(const std::vector<Eigen::VectorXd>& chain) {
  if (!std::isfinite(options_.load_limit)) return true;
  for (const auto& q : chain) {
    model::forwardKinematics(robot(), rdata_, q);
    if (!loadWithin()) return false;
  }
  return true;
}

std::vector<collision::Contact> Manifold::contacts(const Eigen::VectorXd& q) {
  model::forwardKinematics(robot(), rdata_, q);
  collision::updatePlacements(cm_, rdata_, cdata_);
  std::vector<collision::Contact> out;
  collision::inCollision(cm_, cdata_, &out);
  return out;
}

collision::Contact Manifold::clearance(const Eigen::VectorXd& q) {
  model::forwardKinematics(robot(), rdata_, q);
  collision::updatePlacements(cm_, rdata_, cdata_);
  return collision::minimumDistance(cm_, cdata_);
}

double Manifold::obstacleDistance(const Eigen::VectorXd& q, double up_to) {
  model::forwardKinematics(robot(), rdata_, q);
  collision::updatePlacements(cm_, rdata_, cdata_);
  return collision::minimumDistance(cm_, cdata_, false, up_to).distance;
}

collision::Contact Manifold::nearestObstacle(const Eigen::VectorXd& q, double up_to) {
  model::forwardKinematics(robot(), rdata_, q);
  collision::updatePlacements(cm_, rdata_, cdata_);
  return collision::minimumDistance(cm_, cdata_, false, up_to);
}

bool Manifold::join(const Eigen::VectorXd& a, const Eigen::VectorXd& b,
                    std::vector<Eigen::VectorXd>& chain) {
  return walk(a, b, std::numeric_limits<double>::infinity(), chain) && certify(chain);
}

bool Manifold::roomy(const Eigen::VectorXd& q, std::string& why) {
  model::forwardKinematics(robot(), rdata_, q);
  collision::updatePlacements(cm_, rdata_, cdata_);
  // One pass over every pair; the obstacles again only when a robot pair was the closest.
  const auto all = collision::minimumDistance(cm_, cdata_, true);
  const auto obstacle = all.self ? collision::minimumDistance(cm_, cdata_, false) : all;
  const double need_obstacle =
      std::max(options_.margin, options_.obstacle_margin) + options_.margin;
  if (obstacle.distance <= need_obstacle) {
    why = obstacle.first + " - " + obstacle.second + " at " + io::fmt(obstacle.distance) +
          " m (stage 1 keeps " + io::fmt(need_obstacle) + " m from obstacles)";
    return false;
  }
  if (all.self && all.distance <= 2 * options_.margin) {
    why = all.first + " - " + all.second + " at " + io::fmt(all.distance) + " m";
    return false;
  }
  return true;
}

bool Manifold::walk(const Eigen::VectorXd& a, const Eigen::VectorXd& b, double max_length,
                    std::vector<Eigen::VectorXd>& chain) {
  const model::RobotModel& m = robot();
  const double h = options_.step;
  chain.assign(1, a);
  double length = 0;
  double d = model::distance(m, a, b);
  // The projection must make progress: a bounded number of steps per unit of distance.
  const int max_steps = static_cast<int>(4 * d / h) + 4;
  // The CoM's height carried from a's to b's (only where the band lets it differ from the top).
  double height = high_, height_b = high_;
  if (banded_) {
    height = comHeight(a);
    height_b = comHeight(b);
  }
  for (int i = 0; i < max_steps; ++i) {
    if (d <= h) {
      if (length + d > max_length) return false;
      chain.push_back(b);
      return true;
    }
    if (length + h > max_length) return false;
    Eigen::VectorXd x = model::interpolate(m, chain.back(), b, h / d);
    height += h / d * (height_b - height);
    if (!project(x, height)) return false;
    const double moved = model::distance(m, chain.back(), x);
    const double dn = model::distance(m, x, b);
    if (moved > options_.jump * h || dn >= d - 0.1 * h) return false;  // jump or no progress
    length += moved;
    d = dn;
    chain.push_back(std::move(x));
  }
  return false;
}

collision::SegmentCheckResult Manifold::checkSegment(const Eigen::VectorXd& a,
                                                     const Eigen::VectorXd& b) {
  ++stats_.segment_checks;
  collision::SegmentCheckOptions opt;
  opt.margin = options_.margin;
  opt.obstacle_margin = options_.obstacle_margin;
  auto res = collision::checkSegment(cm_, rdata_, cdata_, a, b, opt);
  stats_.segment_steps += res.steps;
  return res;
}

bool Manifold::certify(const std::vector<Eigen::VectorXd>& chain) {
  const size_t n = chain.size();
  for (size_t i = 1; i < n; ++i)
    if (!model::withinLimits(robot(), chain[i], 1e-9)) return false;
  if (!carried(chain)) return false;
  // The middle segment first, then the middles of the halves and so on: a chain that collides
  // mostly does so away from its ends (they are valid), so a failure is met in a few checks.
  if (n < 2) return true;
  std::vector<std::pair<size_t, size_t>> spans{{0, n - 1}};  // segments [lo, hi)
  for (size_t k = 0; k < spans.size(); ++k) {
    const auto [lo, hi] = spans[k];
    const size_t mid = lo + (hi - lo) / 2;
    if (!checkSegment(chain[mid], chain[mid + 1]).free) return false;
    if (mid > lo) spans.emplace_back(lo, mid);
    if (mid + 1 < hi) spans.emplace_back(mid + 1, hi);
  }
  return true;
}

}  // namespace glissade::planning
