#include "core/walk/walk_generator.h"

#include <algorithm>
#include <cmath>

#include "core/constraints/projector.h"
#include "core/io/format.h"
#include "core/model/configuration.h"
#include "core/model/kinematics.h"
#include "core/walk/swing_foot.h"

namespace glissade::walk {

namespace {

using io::fmt;

// A stretch of the timeline: the ZMP reference ramps from zmp0 to zmp1 (constant in single
// support); in single support, step holds the swing.
struct Phase {
  Support support = Support::kDouble;
  double t0 = 0, t1 = 0;
  Eigen::Vector2d zmp0, zmp1;
  int step = -1;
};

Eigen::Vector2d centre(const Footprint& f) {
  return {f.x, f.y};
}

Support standingOn(model::Side side) {
  return side == model::kLeft ? Support::kLeft : Support::kRight;
}

// The paper's rule for short steps: time and height scale by sqrt(max(|dx|/maxX, |dyaw|/maxYaw)).
double stepRatio(const Footprint& from, const Footprint& to, const AnimationOptions& o) {
  const double dx = std::hypot(to.x - from.x, to.y - from.y);
  const double dyaw = std::abs(std::remainder(to.yaw - from.yaw, 2 * M_PI));
  const double r = std::sqrt(std::max(dx / o.limits.x_max, dyaw / o.limits.yaw_max));
  return std::clamp(r, o.min_ratio, 1.0);
}

// Timeline: stand still, shift the weight onto the first stance foot, then single support and
// double support per step, then back onto both feet and still. Fills steps.
std::vector<Phase> buildTimeline(const model::RobotModel& m, std::array<Footprint, 2> feet,
                                 const std::vector<Footprint>& prints, const Eigen::Vector2d& com0,
                                 const scene::WalkParameters& wp, const AnimationOptions& o,
                                 double dt, std::vector<Step>& steps) {
  std::vector<Phase> phases;
  double t = 0;
  auto add = [&](Support s, double dur, const Eigen::Vector2d& z0, const Eigen::Vector2d& z1,
                 int step) {
    phases.push_back({s, t, t + dur, z0, z1, step});
    t += dur;
  };
  Eigen::Vector2d zmp = com0;
  if (!prints.empty()) add(Support::kDouble, o.start_hold, zmp, zmp, -1);
  for (size_t i = 0; i < prints.size(); ++i) {
    const model::Side side = prints[i].side;
    const model::Side stance = side == model::kLeft ? model::kRight : model::kLeft;
    const double r = stepRatio(feet[side], prints[i], o);
    // Short steps also keep the ZMP nearer the inner edge of the stance sole (within it by
    // o.zmp_edge), so the CoM sways less: the walk stays closer to the sliding path.
    const Eigen::Vector2d inward = centre(feet[side]) - centre(feet[stance]);
    const double room = std::max(0.0, 0.5 * m.feet[stance].sole_size.y() - o.zmp_edge);
    const Eigen::Vector2d c = centre(feet[stance]) + (1 - r) * room * inward.normalized();
    add(Support::kDouble, i == 0 ? o.start_time : wp.double_support, zmp, c, -1);
    steps.push_back({feet[side], prints[i], t, t + r * wp.single_support, r * wp.step_height});
    add(standingOn(stance), r * wp.single_support, c, c, static_cast<int>(i));
    feet[side] = prints[i];
    zmp = c;
  }
  const Eigen::Vector2d mid = 0.5 * (centre(feet[0]) + centre(feet[1]));
  add(Support::kDouble, prints.empty() ? dt : o.end_time, zmp, mid, -1);
  add(Support::kDouble, o.settle, mid, mid, -1);
  return phases;
}

// Samples the timeline every dt: ZMP reference, support, feet, posture parameter; returns each
// sample's phase.
std::vector<size_t> sampleTimeline(const std::vector<Phase>& phases, std::array<Footprint, 2> feet,
                                   WalkTrajectory& traj) {
  const double end = phases.back().t1;
  const int n = static_cast<int>(std::ceil(end / traj.dt)) + 1;
  traj.samples.resize(n);
  std::vector<size_t> phase_of(n);
  size_t ph = 0;
  for (int k = 0; k < n; ++k) {
    WalkSample& w = traj.samples[k];
    w.t = k * traj.dt;
    while (ph + 1 < phases.size() && w.t >= phases[ph].t1) {
      if (phases[ph].step >= 0)
        feet[traj.steps[phases[ph].step].to.side] = traj.steps[phases[ph].step].to;
      ++ph;
    }
    phase_of[k] = ph;
    const Phase& p = phases[ph];
    const double tau = std::clamp((w.t - p.t0) / std::max(p.t1 - p.t0, 1e-12), 0.0, 1.0);
    w.zmp_ref = p.zmp0 + tau * (p.zmp1 - p.zmp0);
    w.support = p.support;
    w.feet = feet;
    w.s = 0.5 * (feet[0].s + feet[1].s);
    if (p.step >= 0) {
      const Step& st = traj.steps[p.step];
      w.s = 0.5 * (feet[1 - st.to.side].s + st.from.s + tau * (st.to.s - st.from.s));
    }
  }
  return phase_of;
}

// The paper's IK stack at one sample: (1) feet (and locked joints), (2) CoM x-y, (3) CoM height,
// (4) waist vertical, all required; (5) posture toward the path configuration, soft.
std::vector<constraints::Level> ikStack(const model::RobotModel& m,
                                        const std::array<Eigen::Isometry3d, 2>& sole,
                                        const Eigen::Vector2d& com_xy, double com_z,
                                        const Eigen::VectorXd& locked_ref,
                                        const std::vector<int>& posture_links,
                                        const Eigen::VectorXd& posture) {
  std::vector<constraints::ConstraintPtr> feet;
  feet.reserve(5);
  const char* names[] = {"left sole", "right sole"};
  for (int side : {model::kLeft, model::kRight}) {
    const int f = m.feet[side].frame;
    feet.push_back(constraints::framePosition(f, sole[side].translation(), names[side]));
    feet.push_back(constraints::frameOrientation(f, sole[side].linear(), names[side]));
  }
  if (!m.locked_joints.empty())
    feet.push_back(constraints::lockedJoints(m, m.locked_joints, locked_ref));
  return {{feet, true},
          {{constraints::comXY(com_xy)}, true},
          {{constraints::comHeight(com_z)}, true},
          {{constraints::frameVertical(0, "waist")}, true},
          {{constraints::lockedJoints(m, posture_links, posture, "posture")}, false}};
}

}  // namespace

PieceResult animatePiece(const model::RobotModelPtr& mp, const planning::SlidingPath& path,
                         double s_a, double s_b, const Eigen::VectorXd& q_start,
                         const scene::WalkParameters& wp, const PreviewGains& gains,
                         const AnimationOptions& o) {
  const model::RobotModel& m = *mp;
  PieceResult res;
  WalkTrajectory& traj = res.trajectory;
  traj.dt = gains.params.dt;
  const std::vector<Footprint> prints = placeFootsteps(m, path, s_a, s_b, o.limits);
  if (prints.empty() && s_b > s_a) {
    res.message = "no footstep makes progress along the sliding path at s = " + fmt(s_a);
    return res;
  }
  model::RobotData d(m);
  model::forwardKinematics(m, d, q_start);
  const Eigen::Vector3d com0 = model::centerOfMass(m, d);
  const std::array<Footprint, 2> feet0 = footprintsAt(m, path, s_a);
  const std::vector<Phase> phases =
      buildTimeline(m, feet0, prints, com0.head<2>(), wp, o, traj.dt, traj.steps);
  const std::vector<size_t> phase_of = sampleTimeline(phases, feet0, traj);
  const size_t n = traj.samples.size();
  std::vector<double> zx(n), zy(n);
  for (size_t k = 0; k < n; ++k) {
    zx[k] = traj.samples[k].zmp_ref.x();
    zy[k] = traj.samples[k].zmp_ref.y();
  }
  const AxisTrajectory cx = previewTrack(gains, zx, com0.x());
  const AxisTrajectory cy = previewTrack(gains, zy, com0.y());

  std::vector<int> posture_links;
  for (size_t l = 0; l < m.links.size(); ++l)
    if (m.links[l].idx_v >= 0 && m.links[l].joint_type != model::JointType::FreeFlyer &&
        std::find(m.locked_joints.begin(), m.locked_joints.end(), static_cast<int>(l)) ==
            m.locked_joints.end())
      posture_links.push_back(static_cast<int>(l));
  constraints::ProjectorOptions po;
  po.tolerance = o.ik_tolerance;
  po.max_iterations = 20;
  po.soft_iterations = 1;
  po.soft_gain = 0.2;  // the posture follows with a time constant of about 5 samples
  po.cascade = false;
  Eigen::VectorXd q = q_start;
  for (size_t k = 0; k < n; ++k) {
    WalkSample& w = traj.samples[k];
    w.zmp_cart << cx.zmp[k], cy.zmp[k];
    std::array<Eigen::Isometry3d, 2> sole = {w.feet[0].pose(), w.feet[1].pose()};
    if (const Phase& p = phases[phase_of[k]]; p.step >= 0) {
      const Step& st = traj.steps[p.step];
      sole[st.to.side] =
          swingPose(st.from, st.to, st.height, (w.t - st.t_lift) / (st.t_land - st.t_lift));
    }
    constraints::Projector ik(
        mp, ikStack(m, sole, {cx.c[k], cy.c[k]}, com0.z(), q_start, posture_links, path.at(m, w.s)),
        po);
    // Warm start extrapolated from the last two samples: Newton then needs one or two steps.
    // Near a limit or a stretched knee the guess can mislead it: then retry from the last one.
    const Eigen::VectorXd previous = q;
    if (k >= 2) q = model::integrate(m, q, model::difference(m, traj.samples[k - 2].q, q));
    std::vector<double> r;
    auto met = [&] {
      r = ik.levelResiduals();
      return std::max({r[0], r[1], r[2], r[3]}) <= 1e-5;
    };
    ik.project(q);
    if (!met() && k >= 2) {
      q = previous;
      ik.project(q);
      met();
    }
    traj.residuals.merge({r[0], r[1], r[2], r[3]});
    if (std::max({r[0], r[1], r[2], r[3]}) > 1e-5) {
      res.message = "whole-body IK cannot follow the walk at t = " + fmt(w.t) +
                    " s: residuals feet " + fmt(r[0]) + ", CoM x-y " + fmt(r[1]) + ", CoM height " +
                    fmt(r[2]) + ", waist " + fmt(r[3]);
      traj.samples.resize(k);
      return res;
    }
    w.q = q;
    model::forwardKinematics(m, d, q);
    w.com = model::centerOfMass(m, d);
  }
  res.ok = true;
  return res;
}

}  // namespace glissade::walk
