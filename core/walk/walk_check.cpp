#include "core/walk/walk_check.h"

#include <algorithm>
#include <cmath>

#include "core/collision/queries.h"
#include "core/collision/segment_check.h"
#include "core/io/format.h"
#include "core/model/configuration.h"
#include "core/model/kinematics.h"
#include "core/model/step_over.h"
#include "core/planning/path_check.h"
#include "core/planning/sliding_planner.h"
#include "core/walk/multibody_zmp.h"

namespace glissade::walk {

namespace {

std::string fmtd(double v) {
  return io::fmt(v, 4);
}

bool supports(Support s, int side) {
  return s == Support::kDouble || (side == model::kLeft) == (s == Support::kLeft);
}

// Angle between a frame's z axis and the vertical.
double tilt(const Eigen::Isometry3d& frame) {
  const Eigen::Vector3d z = frame.linear().col(2);
  return std::atan2(z.head<2>().norm(), z.z());  // precise near 0, unlike acos
}

// The lower legs' (feet and shins') nearest approach to the steppable obstacles, after
// updatePlacements; pairs known farther than `best` are skipped.
void stepOverClearance(const collision::CollisionModel& cm, collision::CollisionData& cd,
                       const std::array<std::vector<bool>, 2>& legs, collision::Contact& best) {
  const auto& gs = cm.geometries();
  for (size_t g = 0; g < gs.size(); ++g) {
    if (!legs[0][gs[g].link] && !legs[1][gs[g].link]) continue;
    for (size_t k = 0; k < cm.obstacles().size(); ++k) {
      if (!cm.obstacles()[k].steppable) continue;
      const int gi = static_cast<int>(g), ki = static_cast<int>(k);
      if (collision::obstacleDistanceLowerBound(cm, cd, gi, ki) >= best.distance) continue;
      const double d = collision::obstacleDistance(cm, cd, gi, ki);
      if (d < best.distance)
        best = {cm.robot().links[gs[g].link].name, cm.obstacles()[k].name, false, d};
    }
  }
}

}  // namespace

WalkCheck checkWalk(const scene::Scene& sc, const collision::CollisionModel& cm,
                    const WalkTrajectory& walk, const WalkCheckOptions& o) {
  const model::RobotModel& m = cm.robot();
  const auto& samples = walk.samples;
  WalkCheck res;
  auto fail = [&](size_t k, const std::string& what) {
    res.ok = false;
    res.at = samples[k].t;
    res.violation =
        "t = " + fmtd(samples[k].t) + " s (line " + std::to_string(k + 2) + "): " + what;
    return res;
  };
  if (samples.size() < 2) {
    res.ok = false;
    res.violation = "fewer than 2 samples";
    return res;
  }
  const double d0 = model::distance(m, samples.front().q, sc.start_configuration);
  if (d0 > o.start_tolerance)
    return fail(
        0, "walk does not start at the scene's start (configuration distance " + fmtd(d0) + ")");
  model::RobotData rd(m);
  std::string goal_what;
  const double ge = planning::goalError(sc, m, rd, samples.back().q, goal_what);
  if (ge > o.goal_tolerance)
    return fail(samples.size() - 1,
                "walk does not end at the goal: " + goal_what + " off by " + fmtd(ge));

  collision::CollisionData cd(cm);
  std::vector<collision::Contact> contacts;
  const bool stepping = std::any_of(cm.obstacles().begin(), cm.obstacles().end(),
                                    [](const collision::Obstacle& ob) { return ob.steppable; });
  // The CoM sinks by the legs' drop stepping over, and by the gait's duck under what is low.
  const double sink = (stepping ? sc.step_over.drop : 0) + sc.walk.duck;
  const std::array<std::vector<bool>, 2> legs = {model::lowerLeg(m, model::kLeft),
                                                 model::lowerLeg(m, model::kRight)};
  std::array<Eigen::Isometry3d, 2> anchor;  // each supporting sole where its support began
  double com_z0 = 0;
  std::vector<Eigen::VectorXd> qs;
  qs.reserve(samples.size());
  for (size_t k = 0; k < samples.size(); ++k) {
    const WalkSample& w = samples[k];
    qs.push_back(w.q);
    if (k > 0 && std::abs(w.t - samples[k - 1].t - walk.dt) > 1e-6)
      return fail(k, "time step " + fmtd(w.t - samples[k - 1].t) + " s, expected " + fmtd(walk.dt) +
                         " like the first");
    if (const int j = model::jointOutsideLimits(m, w.q, 1e-9); j >= 0)
      return fail(k, "joint " + m.q_names[j] + " = " + fmtd(w.q[j]) + " outside [" +
                         fmtd(m.lower[j]) + ", " + fmtd(m.upper[j]) + "]");
    model::forwardKinematics(m, rd, w.q);
    const double com_z = model::centerOfMass(m, rd).z();
    if (k == 0) com_z0 = com_z;
    res.max_com_height = std::max(res.max_com_height, std::abs(com_z - com_z0));
    if (com_z - com_z0 > o.com_height || com_z0 - com_z > o.com_height + sink)
      return fail(k, "CoM height " + fmtd(com_z) + " m, started at " + fmtd(com_z0) +
                         " (it may sink " + fmtd(sink) + " m" +
                         (stepping ? ", stepping over and ducking)" : " ducking)"));
    const double waist = tilt(rd.oMl[0]);
    res.max_waist = std::max(res.max_waist, waist);
    if (waist > o.waist) return fail(k, "waist tilted " + fmtd(waist) + " rad from vertical");
    for (int side : {model::kLeft, model::kRight}) {
      if (!supports(w.support, side)) continue;
      const Eigen::Isometry3d& sole = rd.oMf[m.feet[side].frame];
      const std::string name = m.links[m.feet[side].link].name;
      const double lift = std::max(std::abs(sole.translation().z()), tilt(sole));
      res.max_contact = std::max(res.max_contact, lift);
      if (lift > o.contact)
        return fail(k, name + " supports but is " + fmtd(sole.translation().z()) +
                           " m above the floor, tilted " + fmtd(tilt(sole)) + " rad");
      if (k == 0 || !supports(samples[k - 1].support, side)) anchor[side] = sole;
      const Eigen::Isometry3d moved = anchor[side].inverse() * sole;
      const double slip =
          std::max(moved.translation().norm(), Eigen::AngleAxisd(moved.linear()).angle());
      res.max_slip = std::max(res.max_slip, slip);
      if (slip > o.slip) return fail(k, name + " slips " + fmtd(slip) + " while it supports");
    }
    // Dense collision checks from the previous sample: every robot point moves at most
    // max_motion between two checks.
    const Eigen::VectorXd dv =
        k == 0 ? Eigen::VectorXd::Zero(m.nv) : model::difference(m, samples[k - 1].q, w.q);
    double motion = 0;
    for (double b : collision::displacementBounds(cm, dv)) motion = std::max(motion, b);
    const int n = k == 0 ? 1 : std::max(1, static_cast<int>(std::ceil(motion / o.max_motion)));
    for (int i = 1; i <= n; ++i) {
      if (k > 0 && i < n) {
        model::forwardKinematics(m, rd,
                                 model::integrate(m, samples[k - 1].q, (double(i) / n) * dv));
      } else {
        model::forwardKinematics(m, rd, w.q);
      }
      collision::updatePlacements(cm, rd, cd);
      ++res.samples;
      contacts.clear();
      if (collision::inCollision(cm, cd, &contacts))
        return fail(k, "collision " + planning::describeContacts(contacts));
      if (!stepping) continue;
      stepOverClearance(cm, cd, legs, res.step_over_clearance);
      if (res.step_over_clearance.distance < o.step_over_clearance)
        return fail(k, res.step_over_clearance.first + " passes " +
                           fmtd(res.step_over_clearance.distance) + " m from " +
                           res.step_over_clearance.second + ", which it steps over (at least " +
                           fmtd(o.step_over_clearance) + " m)");
    }
  }
  // Multibody ZMP from the configurations alone, inside the soles' hull.
  const std::vector<Eigen::Vector2d> zmp = multibodyZmp(m, qs, walk.dt);
  res.min_zmp_margin = std::numeric_limits<double>::infinity();
  for (size_t k = 0; k < samples.size(); ++k) {
    model::forwardKinematics(m, rd, samples[k].q);
    WalkSample s;
    s.support = samples[k].support;
    for (int side : {model::kLeft, model::kRight})
      s.feet[side] =
          Footprint::fromSole(rd.oMf[m.feet[side].frame], static_cast<model::Side>(side));
    const double margin = polygonMargin(supportPolygon(s, m.feet[model::kLeft].sole_size), zmp[k]);
    res.min_zmp_margin = std::min(res.min_zmp_margin, margin);
    if (margin < 0)
      return fail(k, "multibody ZMP (" + fmtd(zmp[k].x()) + ", " + fmtd(zmp[k].y()) + ") is " +
                         fmtd(-margin) + " m outside the support polygon (" +
                         supportName(samples[k].support) + ")");
  }
  res.torques = torquePeaks(m, walk, walkTorques(m, walk, zmp));
  if (m.effort_limits_published && !res.torques.empty() && res.torques.front().ratio() > 1) {
    const TorquePeak& p = res.torques.front();
    const auto k = static_cast<size_t>(std::lround(p.at / walk.dt));
    return fail(std::min(k, samples.size() - 1),
                "joint " + p.joint + " needs " + fmtd(p.peak) + " N m, over its " + fmtd(p.limit) +
                    " N m effort limit (profile effort_limits: published)");
  }
  return res;
}

}  // namespace glissade::walk
