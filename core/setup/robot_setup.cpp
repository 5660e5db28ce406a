#include "core/setup/robot_setup.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <map>
#include <random>
#include <set>

#include "core/collision/collision_model.h"
#include "core/collision/queries.h"
#include "core/constraints/projector.h"
#include "core/io/format.h"
#include "core/model/configuration.h"
#include "core/model/errors.h"
#include "core/model/gait.h"
#include "core/model/kinematics.h"
#include "core/model/robot_loader.h"
#include "core/model/srdf.h"
#include "core/model/urdf_loader.h"

namespace fs = std::filesystem;

namespace glissade::setup {

namespace {

using model::RobotModel;

// Below this height above the lowest point, a vertex belongs to a foot's bottom face.
constexpr double kSoleFace = 0.002;
// A link this far (m) from the sagittal plane at zero configuration has left the midline.
constexpr double kMidline = 0.05;
// An arm without a finger fork: its wrist is the link after this many joints.
constexpr int kArmJoints = 6;

bool movable(const RobotModel& m, int l) {
  return m.links[l].joint_type != model::JointType::Fixed &&
         m.links[l].joint_type != model::JointType::FreeFlyer;
}

bool independent(const RobotModel& m, int l) {
  return movable(m, l) && m.links[l].idx_q >= 0;
}

std::vector<int> children(const RobotModel& m, int l) {
  std::vector<int> out;
  for (size_t k = 0; k < m.links.size(); ++k)
    if (m.links[k].parent == l) out.push_back(static_cast<int>(k));
  return out;
}

bool hasMovable(const RobotModel& m, int l) {
  for (int k : m.subtree[l])
    if (movable(m, k)) return true;
  return false;
}

std::vector<Eigen::Vector3d> collisionPoints(const RobotModel& m, int l) {
  std::vector<Eigen::Vector3d> out;
  for (const auto& g : m.links[l].collisions)
    for (const auto& p : g.points()) out.push_back(p);
  return out;
}

// The two leg ends: the deepest link with collision geometry on each chain to a leaf, lowest
// first; left is the one further along +y.
std::array<int, 2> findFeet(const RobotModel& m, const model::RobotData& d,
                            const std::string& urdf) {
  std::set<int> ends;
  for (size_t l = 1; l < m.links.size(); ++l) {
    if (m.subtree[l].size() != 1) continue;
    int e = static_cast<int>(l);
    while (e > 0 && m.links[e].collisions.empty()) e = m.links[e].parent;
    if (e > 0) ends.insert(e);
  }
  std::vector<std::pair<double, int>> low;
  for (int e : ends) {
    double z = std::numeric_limits<double>::infinity();
    for (const auto& p : collisionPoints(m, e)) z = std::min(z, (d.oMl[e] * p).z());
    low.push_back({z, e});
  }
  std::sort(low.begin(), low.end());
  if (low.size() < 2)
    throw LoadError(urdf +
                    ": cannot find two feet: fewer than two chains end in a link with "
                    "<collision> geometry");
  int a = low[0].second, b = low[1].second;
  if (d.oMl[a].translation().y() < d.oMl[b].translation().y()) std::swap(a, b);
  if (std::abs(d.oMl[a].translation().y() - d.oMl[b].translation().y()) < 1e-6)
    throw LoadError(urdf + ": the two lowest links '" + m.links[a].name + "' and '" +
                    m.links[b].name + "' are not side by side (same y at zero configuration)");
  return {a, b};
}

// The bottom face of a foot's collision geometry, in its link frame: the sole rectangle.
FootProposal sole(const RobotModel& m, int foot) {
  const auto pts = collisionPoints(m, foot);
  double zmin = std::numeric_limits<double>::infinity();
  for (const auto& p : pts) zmin = std::min(zmin, p.z());
  Eigen::AlignedBox2d rect;
  for (const auto& p : pts)
    if (p.z() < zmin + kSoleFace) rect.extend(p.head<2>());
  FootProposal f;
  f.link = m.links[foot].name;
  f.sole_center << rect.center(), zmin;
  f.sole_size = rect.sizes();
  return f;
}

// The arm on one side: the link closest to the root that leaves the midline, off the legs,
// with the most joints below it; then down its chain to where the fingers fork.
int findWrist(const RobotModel& m, const model::RobotData& d, double side,
              const std::vector<bool>& legs) {
  int shoulder = -1;
  size_t best = 0;
  for (size_t l = 1; l < m.links.size(); ++l) {
    const int p = m.links[l].parent;
    if (legs[l] || side * d.oMl[l].translation().y() <= kMidline ||
        side * d.oMl[p].translation().y() > kMidline || !hasMovable(m, static_cast<int>(l)))
      continue;
    size_t joints = 0;
    for (int k : m.subtree[l]) joints += independent(m, k);
    if (joints > best) best = joints, shoulder = static_cast<int>(l);
  }
  if (shoulder < 0) return -1;
  // Down the chain: the first link where movable branches fork (the fingers) is the wrist.
  std::vector<int> chain{shoulder};
  for (;;) {
    std::vector<int> next;
    for (int c : children(m, chain.back()))
      if (hasMovable(m, c)) next.push_back(c);
    if (next.size() > 1) return chain.back();
    if (next.empty()) break;
    chain.push_back(next[0]);
  }
  // No fork (a one-finger gripper): the link after six joints, if more follow.
  int passed = 0;
  for (size_t i = 0; i + 1 < chain.size(); ++i)
    if ((passed += movable(m, chain[i])) == kArmJoints) return chain[i];
  return chain.back();
}

HandProposal hand(const RobotModel& m, const model::RobotData& d, int wrist,
                  const std::string& name) {
  Eigen::AlignedBox3d box;
  const Eigen::Isometry3d to_wrist = d.oMl[wrist].inverse();
  for (int l : m.subtree[wrist])
    for (const auto& p : collisionPoints(m, l)) box.extend(to_wrist * (d.oMl[l] * p));
  HandProposal h;
  h.name = name;
  h.link = m.links[wrist].name;
  if (!box.isEmpty()) h.point = box.center();
  return h;
}

// Legs at their mid-range (at most 0.2 rad: knees and hips fold the way their limits allow),
// then solved: soles flat on z = 0 where they stand at zero, CoM over their centre and lowered
// by `crouch` leg lengths, waist vertical, the rest of the body unmoved.
Eigen::VectorXd solveHalfSitting(const model::RobotModelPtr& m, double crouch,
                                 const std::string& urdf) {
  const RobotModel& r = *m;
  Eigen::VectorXd q = model::neutral(r);
  model::RobotData d(r);
  model::forwardKinematics(r, d, q);
  const int lf = r.feet[model::kLeft].frame, rf = r.feet[model::kRight].frame;
  const double floor = 0.5 * (d.oMf[lf].translation().z() + d.oMf[rf].translation().z());
  const double straight = model::centerOfMass(r, d).z() - floor;
  auto target = [&](int f) {
    Eigen::Vector3d p = d.oMf[f].translation();
    p.z() = floor;
    return p;
  };
  const std::vector<bool> legs = r.onFootChains();
  std::vector<int> upper, leg_joints;
  for (size_t l = 0; l < r.links.size(); ++l) {
    if (!independent(r, static_cast<int>(l))) continue;
    if (!legs[l]) {
      upper.push_back(static_cast<int>(l));
      continue;
    }
    leg_joints.push_back(static_cast<int>(l));
    const auto [lo, hi] = r.jointRange(static_cast<int>(l));
    if (std::isfinite(lo) && std::isfinite(hi))
      q[r.links[l].idx_q] = std::clamp(0.5 * (lo + hi), -0.2, 0.2);
  }
  using namespace constraints;
  const Eigen::Matrix3d flat = Eigen::Matrix3d::Identity();
  std::vector<ConstraintPtr> stance{framePosition(lf, target(lf), "left sole"),
                                    frameOrientation(lf, flat, "left sole"),
                                    framePosition(rf, target(rf), "right sole"),
                                    frameOrientation(rf, flat, "right sole"),
                                    comOverMidpoint(lf, rf),
                                    comHeight(floor + straight - crouch * model::legLength(r)),
                                    frameVertical(0, "waist")};
  if (!upper.empty()) stance.push_back(lockedJoints(r, upper, q, "upper body"));
  const Eigen::VectorXd seed = q;
  ProjectorOptions options;
  options.max_iterations = 200;
  options.soft_iterations = 50;
  Projector projector(m, {{stance}, {{lockedJoints(r, leg_joints, seed, "legs")}, false}}, options);
  const ProjectionResult res = projector.project(q);
  if (!res.success)
    throw LoadError(urdf + ": no knees-bent stance found (" + res.worst + " residual " +
                    std::to_string(res.residual) +
                    "): give a half-sitting in an SRDF group state (--srdf)");
  return q;
}

// Adjacent as MoveIt's setup assistant counts it: each link with geometry and the nearest
// ancestor with geometry, through links without any.
std::vector<std::pair<int, int>> adjacentPairs(const RobotModel& m) {
  std::vector<std::pair<int, int>> out;
  for (size_t l = 1; l < m.links.size(); ++l) {
    if (m.links[l].collisions.empty()) continue;
    int up = m.links[l].parent;
    while (up >= 0 && m.links[up].collisions.empty()) up = m.links[up].parent;
    if (up >= 0) out.push_back({up, static_cast<int>(l)});
  }
  return out;
}

// Link pairs (a < b) of the model's self pairs whose shapes touch at q.
std::set<std::pair<int, int>> touching(const collision::CollisionModel& cm,
                                       collision::CollisionData& cd, model::RobotData& d,
                                       const Eigen::VectorXd& q,
                                       const std::set<std::pair<int, int>>& skip = {}) {
  model::forwardKinematics(cm.robot(), d, q);
  collision::updatePlacements(cm, d, cd);
  std::set<std::pair<int, int>> out;
  const auto& gs = cm.geometries();
  for (const auto& [a, b] : cm.selfPairs()) {
    const std::pair<int, int> links{std::min(gs[a].link, gs[b].link),
                                    std::max(gs[a].link, gs[b].link)};
    if (out.count(links) || skip.count(links)) continue;
    if ((cd.centers[a] - cd.centers[b]).norm() > gs[a].radius + gs[b].radius) continue;
    if (collision::fclSelfDistance(cd, a, b) <= 0) out.insert(links);
  }
  return out;
}

std::vector<LinkPair> names(const RobotModel& m, const std::set<std::pair<int, int>>& pairs) {
  std::vector<LinkPair> out;
  for (const auto& [a, b] : pairs) out.push_back({m.links[a].name, m.links[b].name});
  return out;
}

}  // namespace

RobotProposal proposeProfile(const std::string& urdf_path, const std::string& srdf_path,
                             const SetupOptions& options) {
  const model::ResourceLocator locator(fs::path(urdf_path).parent_path().string());
  auto m = std::make_shared<RobotModel>(model::loadUrdf(urdf_path, locator, true));
  RobotProposal out;
  out.name = m->name;
  out.urdf_path = urdf_path;
  out.srdf_path = srdf_path;

  model::RobotData d(*m);
  model::forwardKinematics(*m, d, model::neutral(*m));
  const std::array<int, 2> feet = findFeet(*m, d, urdf_path);
  for (int s : {model::kLeft, model::kRight}) {
    out.feet[s] = sole(*m, feet[s]);
    model::Foot& f = m->feet[s];
    f.link = feet[s];
    f.sole_center = out.feet[s].sole_center;
    f.sole_size = out.feet[s].sole_size;
    Eigen::Isometry3d placement = Eigen::Isometry3d::Identity();
    placement.translation() = f.sole_center;
    f.frame = static_cast<int>(m->frames.size());
    m->frames.push_back({s == model::kLeft ? "left_sole" : "right_sole", f.link, placement});
  }
  const std::vector<bool> legs = m->onFootChains();
  for (const auto& [side, name] : {std::pair{1.0, "left"}, std::pair{-1.0, "right"}}) {
    const int wrist = findWrist(*m, d, side, legs);
    if (wrist < 0) continue;  // no arm on that side: a profile without that hand
    out.hands.push_back(hand(*m, d, wrist, name));
    for (int l : m->subtree[wrist])
      if (l != wrist && independent(*m, l)) {
        out.locked_joints.push_back(m->links[l].joint_name);
        m->locked_joints.push_back(l);
      }
  }

  // Half-sitting.
  Eigen::VectorXd q = model::neutral(*m);
  if (!srdf_path.empty()) {
    const model::Srdf srdf = model::loadSrdf(srdf_path);
    if (srdf.group_states.empty())
      throw LoadError(srdf_path + ": no <group_state>: expected the robot's half-sitting");
    auto it = srdf.group_states.find("half_sitting");
    if (it == srdf.group_states.end()) it = srdf.group_states.begin();
    out.half_sitting_source = "SRDF group state '" + it->first + "'";
    model::applyGroupState(*m, srdf_path, it->first, it->second, q);
    for (const auto& [a, b] : srdf.disabled_collisions) {
      const int ia = m->linkIndex(a), ib = m->linkIndex(b);
      if (ia >= 0 && ib >= 0) m->disabled_collisions.insert({std::min(ia, ib), std::max(ia, ib)});
    }
  } else {
    q = solveHalfSitting(m, options.crouch, urdf_path);
    out.half_sitting_source = "solved: knees bent, the CoM " + io::fmt(options.crouch) +
                              " leg lengths below standing straight, over the soles' centre";
  }
  for (size_t l = 0; l < m->links.size(); ++l)
    if (independent(*m, static_cast<int>(l)) && std::abs(q[m->links[l].idx_q]) > 1e-9)
      out.half_sitting.push_back({m->links[l].joint_name, q[m->links[l].idx_q]});
  m->half_sitting = q;

  // Self-collision pairs: adjacent, touching in half-sitting, never touching when sampled.
  d = model::RobotData(*m);  // with the sole frames
  for (const auto& [a, b] : adjacentPairs(*m)) {
    m->disabled_collisions.insert({std::min(a, b), std::max(a, b)});
    out.adjacent.push_back({m->links[a].name, m->links[b].name});
  }
  {
    const collision::CollisionModel cm(m, {});
    collision::CollisionData cd(cm);
    const auto contact = touching(cm, cd, d, q);
    out.in_contact = names(*m, contact);
    m->disabled_collisions.insert(contact.begin(), contact.end());
  }
  const collision::CollisionModel cm(m, {});
  collision::CollisionData cd(cm);
  std::set<std::pair<int, int>> candidates;
  for (const auto& [a, b] : cm.selfPairs())
    candidates.insert({std::min(cm.geometries()[a].link, cm.geometries()[b].link),
                       std::max(cm.geometries()[a].link, cm.geometries()[b].link)});
  std::set<std::pair<int, int>> seen;
  std::mt19937_64 rng(options.seed);
  const Eigen::Vector3d zero = Eigen::Vector3d::Zero();
  for (int i = 0; i < options.samples && seen.size() < candidates.size(); ++i) {
    const auto hit = touching(cm, cd, d, model::randomConfiguration(*m, rng, zero, zero), seen);
    seen.insert(hit.begin(), hit.end());
  }
  std::set<std::pair<int, int>> never;
  for (const auto& p : candidates)
    if (!seen.count(p)) never.insert(p);
  out.never = names(*m, never);
  out.samples = options.samples;
  out.pairs_left = candidates.size() - never.size();
  return out;
}

}  // namespace glissade::setup
