#include "core/walk/walk_generator.h"

#include <algorithm>
#include <cmath>

#include "core/constraints/projector.h"
#include "core/io/format.h"
#include "core/model/configuration.h"
#include "core/model/kinematics.h"
#include "core/walk/com_heights.h"
#include "core/walk/joint_torques.h"
#include "core/walk/multibody_zmp.h"
#include "core/walk/swing_foot.h"
#include "core/walk/walk_in_place.h"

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
double stepRatio(const Footprint& from, const Footprint& to, const FootstepLimits& lim,
                 const AnimationOptions& o) {
  const double dx = std::hypot(to.x - from.x, to.y - from.y);
  const double dyaw = std::abs(std::remainder(to.yaw - from.yaw, 2 * M_PI));
  const double max_yaw = std::max(std::abs(lim.yaw_min), std::abs(lim.yaw_max));
  const double r = std::sqrt(std::max(dx / lim.x_max, dyaw / max_yaw));
  return std::clamp(r, o.min_ratio, 1.0);
}

// Per step, the top of the highest obstacle its swing passes over (-inf: none).
std::vector<double> crossedTops(const model::RobotModel& m, std::array<Footprint, 2> at,
                                const std::vector<Footprint>& prints, const StepOvers& over) {
  std::vector<double> out;
  for (const Footprint& p : prints) {
    out.push_back(over.crossedTop(at[p.side], p, m.feet[p.side].sole_size));
    at[p.side] = p;
  }
  return out;
}

// A crossing swing's length in the legs' crossing reach over that top, at least 1: a swing from
// behind the other foot takes longer, at about the speed of one from alongside it (the swinging
// ankle otherwise meets its torque limit in simulation).
double crossingLength(const Footprint& from, const Footprint& to, double top,
                      const StepOvers& over) {
  const double reach = over.legs.reachOver(top);
  const double length = std::hypot(to.x - from.x, to.y - from.y);
  return reach > 0 ? std::max(1.0, length / reach) : 1.0;
}

// The ZMP over a crossing swing: at the stance's inner edge (`inner`: a long step's longer
// support sways the CoM out less) and toward the landing, the stance's toe when the swing foot
// lands ahead of it, its heel when it comes from far behind to land alongside (that leg,
// stretched back, then lifts with a bent knee).
Eigen::Vector2d crossingZmp(const Eigen::Vector2d& inner, const Footprint& stance,
                            const Footprint& landing, const model::RobotModel& m,
                            const StepOvers& over) {
  const Eigen::Vector2d ahead(std::cos(stance.yaw), std::sin(stance.yaw));
  const bool leading =
      ahead.dot(centre(landing) - centre(stance)) > 0.5 * m.feet[stance.side].sole_size.x();
  return inner + (leading ? 1 : -1) * over.legs.lean * ahead;
}

// Timeline: stand still, shift the weight onto the first stance foot, then single support and
// double support per step, then back onto both feet and still. Fills steps. Short steps are
// faster (the step rule), keep the ZMP nearer the inner sole edges and start and end with a
// rocking transient: the CoM then sways little about the sliding path (section IV).
std::vector<Phase> buildTimeline(const model::RobotModel& m, std::array<Footprint, 2> feet,
                                 const std::vector<Footprint>& prints, const Eigen::Vector2d& com0,
                                 const scene::WalkParameters& wp, const AnimationOptions& o,
                                 const std::vector<double>& min_swing, double dt,
                                 std::vector<Step>& steps) {
  std::vector<Phase> phases;
  double t = 0;
  auto add = [&](Support s, double dur, const Eigen::Vector2d& z0, const Eigen::Vector2d& z1,
                 int step) {
    phases.push_back({s, t, t + dur, z0, z1, step});
    t += dur;
  };
  // ZMP while standing on `stance`, for a step of ratio r.
  auto zmpOn = [&](model::Side stance, double r) {
    const Footprint& other = feet[1 - stance];
    const Eigen::Vector2d inward = (centre(other) - centre(feet[stance])).normalized();
    const double room = std::max(0.0, 0.5 * m.feet[stance].sole_size.y() - wp.zmp_edge);
    return Eigen::Vector2d(centre(feet[stance]) + std::min(1.0, 2 * (1 - r)) * room * inward);
  };
  std::vector<double> ratio;
  double r_max = 0;
  {
    std::array<Footprint, 2> at = feet;
    for (const Footprint& p : prints) {
      ratio.push_back(stepRatio(at[p.side], p, footstepLimits(m, wp), o));
      r_max = std::max(r_max, ratio.back());
      at[p.side] = p;
    }
  }
  // Rocking copies the steps' ZMP pattern (ramp, then hold), so the CoM's sway grows into the
  // walk's own periodic sway.
  const double ramp = std::max(r_max, o.min_double_ratio) * wp.double_support,
               hold = r_max * wp.single_support;
  // Rocks n times on both feet, first toward `first`, then alternating, amplitude f(k / (n+1)).
  auto rock = [&](Eigen::Vector2d& zmp, model::Side first, bool growing) {
    const Eigen::Vector2d mid = 0.5 * (centre(feet[0]) + centre(feet[1]));
    const int n = o.rock_half_cycles;
    for (int k = 1; k <= n; ++k) {
      const model::Side side = k % 2 == 1 ? first : static_cast<model::Side>(1 - first);
      const double a = transient(static_cast<double>(growing ? k : n + 1 - k) / (n + 1));
      const Eigen::Vector2d z = mid + a * (zmpOn(side, r_max) - mid);
      add(Support::kDouble, ramp, zmp, z, -1);
      add(Support::kDouble, hold, z, z, -1);
      zmp = z;
    }
  };
  const bool short_steps = r_max < 1;
  Eigen::Vector2d zmp = com0;
  if (!prints.empty()) {
    add(Support::kDouble, o.start_hold, zmp, zmp, -1);
    // The rocking ends on the side of the first moving foot, then swings onto the stance.
    const model::Side mover = prints[0].side;
    if (short_steps) rock(zmp, o.rock_half_cycles % 2 == 1 ? mover : model::otherSide(mover), true);
  }
  const std::vector<double> over_top = crossedTops(m, feet, prints, o.step_overs);
  auto crossing = [&](size_t i) { return i < prints.size() && std::isfinite(over_top[i]); };
  for (size_t i = 0; i < prints.size(); ++i) {
    const model::Side side = prints[i].side;
    const model::Side stance = model::otherSide(side);
    const double r = ratio[i];
    const Eigen::Vector2d c = zmpOn(stance, r);
    const Eigen::Vector2d c_lean =
        crossing(i) ? crossingZmp(zmpOn(stance, 0), feet[stance], prints[i], m, o.step_overs) : c;
    double transfer = i > 0         ? std::max(r, o.min_double_ratio) * wp.double_support
                      : short_steps ? ramp
                                    : o.start_time;
    // The weight moves farther onto and off a crossing step's long stance: more slowly.
    if (crossing(i) || (i > 0 && crossing(i - 1)))
      transfer = std::max(transfer, o.crossing_transfer * wp.double_support);
    add(Support::kDouble, transfer, zmp, c_lean, -1);
    double swing = std::max(r * wp.single_support, min_swing[i]);
    Step step{feet[side], prints[i], t, t + swing, r * wp.step_height};
    if (crossing(i)) {
      swing = std::max(swing, o.crossing_time * wp.single_support *
                                  crossingLength(feet[side], prints[i], over_top[i], o.step_overs));
      step.t_land = t + swing;
      step.height = std::max(step.height, over_top[i] + o.step_overs.legs.clearance);
      step.rise = o.crossing_rise;
    }
    steps.push_back(step);
    add(standingOn(stance), swing, c_lean, c_lean, static_cast<int>(i));
    feet[side] = prints[i];
    zmp = c_lean;
  }
  const Eigen::Vector2d mid = 0.5 * (centre(feet[0]) + centre(feet[1]));
  if (short_steps && !prints.empty()) {
    rock(zmp, prints.back().side, false);
    add(Support::kDouble, ramp + hold, zmp, mid, -1);
  } else {
    const double end = prints.empty() ? dt
                       : crossing(prints.size() - 1)
                           ? std::max(o.end_time, o.crossing_transfer * wp.double_support)
                           : o.end_time;
    add(Support::kDouble, end, zmp, mid, -1);
  }
  add(Support::kDouble, o.settle, mid, mid, -1);
  return phases;
}

// Links whose one-dof joint is on no chain from the base to a foot, locked ones excepted (the
// first level holds those).
std::vector<int> upperBodyJoints(const model::RobotModel& m) {
  std::vector<bool> leg = m.onFootChains();
  for (int l : m.locked_joints) leg[l] = true;
  std::vector<int> out;
  for (size_t l = 0; l < m.links.size(); ++l)
    if (!leg[l] && m.links[l].nv() == 1) out.push_back(static_cast<int>(l));
  return out;
}

// The posture follows the path during each swing (sampleTimeline), by a minimum-jerk profile
// whose peak speed is 1.875 d / T and peak acceleration 5.77 d / T^2 for a joint moving d in T:
// a swing lasts long enough to keep both under the limits where the path moves its upper body
// more than its feet (its angular momentum moves the multibody ZMP; the cart-table model does
// not see it). A joint whose URDF limit is below posture_speed keeps to its limit.
std::vector<double> minSwingTimes(const model::RobotModel& m, const planning::SlidingPath& path,
                                  std::array<Footprint, 2> feet,
                                  const std::vector<Footprint>& prints, const AnimationOptions& o) {
  std::vector<double> out;
  const std::vector<int> upper = upperBodyJoints(m);
  std::vector<double> speed;
  for (int l : upper) {
    const double limit = m.velocity_limit[m.links[l].idx_v];
    speed.push_back(limit > 0 ? std::min(o.posture_speed, limit) : o.posture_speed);
  }
  Eigen::VectorXd q0 = path.at(m, 0.5 * (feet[0].s + feet[1].s));
  for (const Footprint& p : prints) {
    feet[p.side] = p;
    Eigen::VectorXd q1 = path.at(m, 0.5 * (feet[0].s + feet[1].s));
    double t = 0;
    for (size_t j = 0; j < upper.size(); ++j) {
      const int i = m.links[upper[j]].idx_q;
      const double d = std::abs(q1[i] - q0[i]);
      t = std::max({t, 1.875 * d / speed[j], std::sqrt(5.77 * d / o.posture_acceleration)});
    }
    out.push_back(t);
    q0 = std::move(q1);
  }
  return out;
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
      // Smooth like the swing foot: a posture that starts moving abruptly at lift-off jerks the
      // upper body, and the multibody ZMP with it.
      w.s = 0.5 * (feet[1 - st.to.side].s + st.from.s + minimumJerk(tau) * (st.to.s - st.from.s));
    }
  }
  return phase_of;
}

// The paper's IK stack at one sample: (1) feet (and locked joints), (2) CoM x-y, (3) CoM height,
// (4) waist vertical and facing the path's yaw (its corners rounded), all required and met by
// the legs and the base alone: 18 equations in 18 unknowns, so the legs have no freedom left and
// (5), the posture task in the null space of (1)-(4), is exactly the upper body, set outside the
// projector.
// Were the CoM task free to move the chest and arms, its least-norm steps would swing them
// and their angular momentum would shake the multibody ZMP by centimetres.
std::vector<constraints::Level> ikStack(const model::RobotModel& m,
                                        const std::array<Eigen::Isometry3d, 2>& sole,
                                        const Eigen::Vector2d& com_xy, double com_z,
                                        double waist_yaw, const Eigen::VectorXd& locked_ref,
                                        const std::vector<int>& upper_dofs) {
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
  const Eigen::Matrix3d waist =
      Eigen::AngleAxisd(waist_yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return {{feet, true, upper_dofs},
          {{constraints::comXY(com_xy)}, true, upper_dofs},
          {{constraints::comHeight(com_z)}, true, upper_dofs},
          {{constraints::frameOrientation(0, waist, "waist")}, true, upper_dofs}};
}

// Solves the IK stack at every sample of a timeline for given CoM trajectories.
class WholeBody {
 public:
  WholeBody(const model::RobotModelPtr& m, const AnimationOptions& o) : mp_(m), o_(o) {
    for (int l : upperBodyJoints(*m)) {
      upper_q_.push_back(m->links[l].idx_q);
      upper_v_.push_back(m->links[l].idx_v);
    }
  }

  // Fills res.trajectory's samples (q, com, zmp_cart); false with res.message on failure, the
  // samples then cut after the last good one.
  bool solve(const planning::SlidingPath& path, const std::vector<Phase>& phases,
             const std::vector<size_t>& phase_of, const AxisTrajectory& cx,
             const AxisTrajectory& cy, const std::vector<double>& com_z,
             const Eigen::VectorXd& q_start, const SampleMonitor& monitor, PieceResult& res) const {
    const model::RobotModel& m = *mp_;
    WalkTrajectory& traj = res.trajectory;
    const size_t n = traj.samples.size();
    constraints::ProjectorOptions po;
    po.tolerance = o_.ik_tolerance;
    po.max_iterations = 20;
    po.cascade = false;
    constraints::Projector ik(mp_, {}, po);
    model::RobotData d(m);
    constexpr size_t kMonitorEvery = 100;  // samples
    size_t watched = 0;
    Eigen::VectorXd q = q_start;
    const std::vector<double> yaw = waistYaws(path, traj);
    for (size_t k = 0; k < n; ++k) {
      WalkSample& w = traj.samples[k];
      w.zmp_cart << cx.zmp[k], cy.zmp[k];
      std::array<Eigen::Isometry3d, 2> sole = {w.feet[0].pose(), w.feet[1].pose()};
      if (const Phase& p = phases[phase_of[k]]; p.step >= 0) {
        const Step& st = traj.steps[p.step];
        sole[st.to.side] = swingPose(st, (w.t - st.t_lift) / (st.t_land - st.t_lift));
      }
      const Eigen::VectorXd posture = path.at(m, w.s);
      ik.setLevels(ikStack(m, sole, {cx.c[k], cy.c[k]}, com_z[k], yaw[k], q_start, upper_v_));
      // Task (5): the upper body follows the path's posture through a first-order lag of about
      // five samples, which smooths the posture's own corners.
      for (int i : upper_q_) q[i] += o_.posture_gain * (posture[i] - q[i]);
      // Warm start of the legs extrapolated from the last two samples: Newton then needs one or
      // two steps. Near a limit or a stretched knee the guess can mislead it: then retry from
      // the last one.
      const Eigen::VectorXd previous = q;
      if (k >= 2) {
        Eigen::VectorXd dv = model::difference(m, traj.samples[k - 2].q, traj.samples[k - 1].q);
        for (int i : upper_v_) dv[i] = 0;
        q = model::integrate(m, q, dv);
      }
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
                      " s: residuals feet " + fmt(r[0]) + ", CoM x-y " + fmt(r[1]) +
                      ", CoM height " + fmt(r[2]) + ", waist " + fmt(r[3]);
        traj.samples.resize(k);
        return false;
      }
      w.q = q;
      model::forwardKinematics(m, d, q);
      w.com = model::centerOfMass(m, d);
      if (monitor && (k + 1 - watched >= kMonitorEvery || k + 1 == n)) {
        if (const long bad = monitor(traj, watched, k + 1, res.message); bad >= 0) {
          traj.samples.resize(bad + 1);
          return false;
        }
        watched = k + 1;
      }
    }
    return true;
  }

 private:
  // Task (4)'s yaw: the path's at each sample, its corners rounded by a triangular kernel of
  // half-width waist_smoothing (symmetric, so a steady turn keeps its yaw). The path's yaw has
  // corners (a turn's ramp ends at one), and the waist turning a corner in one sample jerks
  // the hip yaws and the multibody ZMP with them.
  std::vector<double> waistYaws(const planning::SlidingPath& path,
                                const WalkTrajectory& traj) const {
    const size_t n = traj.samples.size();
    std::vector<double> raw(n), out(n);
    for (size_t k = 0; k < n; ++k) {
      const double y = model::baseYaw(path.at(*mp_, traj.samples[k].s));
      raw[k] = k == 0 ? y : raw[k - 1] + std::remainder(y - raw[k - 1], 2 * M_PI);
    }
    const long w = std::lround(o_.waist_smoothing / traj.dt);
    for (size_t k = 0; k < n; ++k) {
      double sum = 0, weight = 0;
      for (long i = -w; i <= w; ++i) {
        const long j = std::clamp(static_cast<long>(k) + i, 0L, static_cast<long>(n) - 1);
        const double c = static_cast<double>(w + 1 - std::abs(i));
        sum += c * raw[j];
        weight += c;
      }
      out[k] = sum / weight;
    }
    return out;
  }

  model::RobotModelPtr mp_;
  const AnimationOptions& o_;
  std::vector<int> upper_q_, upper_v_;
};

// Published effort limits hold along the piece (issue 41): its joint torques by inverse
// dynamics, as verify computes them. Else the piece fails at the first sample over a limit, and
// Algorithm 1 walks it again with shorter, slower strides, which accelerate the body less.
bool withinEfforts(const model::RobotModel& m, PieceResult& res) {
  WalkTrajectory& traj = res.trajectory;
  std::vector<Eigen::Vector2d> zmp;
  zmp.reserve(traj.samples.size());
  for (const auto& w : traj.samples) zmp.push_back(w.zmp);
  const std::vector<Eigen::VectorXd> tau = walkTorques(m, traj, zmp);
  for (size_t k = 0; k < tau.size(); ++k)
    for (size_t l = 0; l < m.links.size(); ++l) {
      const int dof = m.links[l].idx_v;
      if (dof < 0 || m.links[l].joint_type == model::JointType::FreeFlyer) continue;
      if (std::abs(tau[k][dof]) <= m.effort_limit[dof]) continue;
      res.message = "joint " + m.links[l].joint_name + " needs " + fmt(std::abs(tau[k][dof])) +
                    " N m at t = " + fmt(traj.samples[k].t) + " s, over its " +
                    fmt(m.effort_limit[dof]) + " N m effort limit";
      traj.samples.resize(k + 1);
      return false;
    }
  return true;
}

}  // namespace

PieceResult animatePiece(const model::RobotModelPtr& mp, const planning::SlidingPath& path,
                         double s_a, double s_b, const Eigen::VectorXd& q_start,
                         const scene::WalkParameters& wp, const PreviewGains& gains,
                         const AnimationOptions& o, const SampleMonitor& monitor) {
  const model::RobotModel& m = *mp;
  PieceResult res;
  WalkTrajectory& traj = res.trajectory;
  traj.dt = gains.params.dt;
  StrideProfile strides = o.strides;
  if (strides.s.empty()) strides = {{0.0}, {o.step_scale}};
  std::string why;
  const std::vector<Footprint> prints =
      placeFootsteps(m, path, s_a, s_b, footstepLimits(m, wp), strides, &o.step_overs, &why);
  if (prints.empty() && s_b > s_a) {
    res.message =
        why.empty() ? "no footstep makes progress along the sliding path at s = " + fmt(s_a) : why;
    return res;
  }
  model::RobotData d(m);
  model::forwardKinematics(m, d, q_start);
  const Eigen::Vector3d com0 = model::centerOfMass(m, d);
  const std::array<Footprint, 2> feet0 = footprintsAt(m, path, s_a);
  const std::vector<Phase> phases =
      buildTimeline(m, feet0, prints, com0.head<2>(), wp, o,
                    minSwingTimes(m, path, feet0, prints, o), traj.dt, traj.steps);
  const std::vector<size_t> phase_of = sampleTimeline(phases, feet0, traj);
  const size_t n = traj.samples.size();
  std::vector<double> zx(n), zy(n);
  for (size_t k = 0; k < n; ++k) {
    zx[k] = traj.samples[k].zmp_ref.x();
    zy[k] = traj.samples[k].zmp_ref.y();
  }
  RestingEnds ends;
  ends.lead = prints.empty() ? 0 : static_cast<size_t>(std::lround(o.preview_lead / traj.dt));
  ends.head = prints.empty() ? 0 : static_cast<size_t>(std::lround(o.start_hold / traj.dt));
  ends.tail = static_cast<size_t>(std::lround(o.settle / traj.dt));
  auto track = [&](const std::vector<double>& ref, double c0) {
    return previewTrackAtRest(gains, ref, c0, ends);
  };
  const AxisTrajectory cx = track(zx, com0.x()), cy = track(zy, com0.y());
  const WholeBody wb(mp, o);
  const std::vector<double> com_z =
      comHeights(m, path, traj, com0.z(), o.step_overs.legs.drop,
                 o.crossing_transfer * wp.double_support, o.duck_window);
  if (!wb.solve(path, phases, phase_of, cx, cy, com_z, q_start, monitor, res)) return res;
  // As HRP-2's pattern generators do (Kajita et al. 2003, a second preview stage): where the
  // multibody ZMP strays toward the polygon's edge (the legs' and the upper body's own
  // dynamics, which the cart-table model leaves out), shift the preview's reference by the
  // remaining error and solve the whole body again, up to zmp_corrections times; still outside
  // the polygon, the piece fails there.
  const int corrections = o.zmp_correction_below > 0 ? o.zmp_corrections : 0;
  for (int pass = 0;; ++pass) {
    std::vector<Eigen::VectorXd> qs;
    qs.reserve(n);
    for (const auto& w : traj.samples) qs.push_back(w.q);
    const std::vector<Eigen::Vector2d> mb = multibodyZmp(m, qs, traj.dt);
    for (size_t k = 0; k < n; ++k) traj.samples[k].zmp = mb[k];
    const std::pair<double, size_t> worst = minZmpMargin(m, traj);
    if (worst.first >= o.zmp_correction_below) break;
    if (pass == corrections) {
      if (worst.first >= 0) break;
      res.message = "the multibody ZMP leaves the support polygon by " + fmt(-worst.first) +
                    " m at t = " + fmt(traj.samples[worst.second].t) + " s";
      traj.samples.resize(worst.second + 1);
      return res;
    }
    // Not while standing still at the end: there the multibody ZMP is the CoM, as the cart's
    // is, and what is left of the reference is the CoM still settling; shifted by that, the
    // CoM came to rest up to 0.8 mm off the feet's centre, and the walk as far off its goal.
    for (size_t k = 0; k < n && phase_of[k] + 1 < phases.size(); ++k) {
      zx[k] -= mb[k].x() - traj.samples[k].zmp_ref.x();
      zy[k] -= mb[k].y() - traj.samples[k].zmp_ref.y();
    }
    if (!wb.solve(path, phases, phase_of, track(zx, com0.x()), track(zy, com0.y()), com_z, q_start,
                  monitor, res))
      return res;
  }
  if (m.effort_limits_published && !withinEfforts(m, res)) return res;
  res.ok = true;
  return res;
}

}  // namespace glissade::walk
