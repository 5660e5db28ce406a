#include "core/sim/simulation.h"

#include <Eigen/Geometry>
#include <chrono>
#include <map>

#include "core/model/kinematics.h"
#include "core/model/robot_data.h"
#include "core/sim/feedforward.h"
#include "core/sim/mj_world.h"
#include "core/walk/multibody_zmp.h"

namespace glissade::sim {

namespace {

// Inertia about link l's joint axis of the links in `members` (true), at the configuration of d.
double axisInertia(const model::RobotModel& r, const model::RobotData& d, int l,
                   const std::vector<bool>& members) {
  const Eigen::Vector3d a = d.axis[l], o = d.oMl[l].translation();
  double I = 0;
  for (size_t k = 0; k < r.links.size(); ++k) {
    if (!members[k]) continue;
    const model::Link& b = r.links[k];
    const Eigen::Matrix3d R = d.oMl[k].rotation();
    const Eigen::Vector3d c = d.oMl[k] * b.com - o;
    I += a.dot(R * b.inertia * R.transpose() * a) + b.mass * (c - a * a.dot(c)).squaredNorm();
  }
  return I;
}

// Servo gains per MuJoCo dof (SimOptions::servo_hz says how).
void servoGains(const MjWorld& w, const Eigen::VectorXd& q0, const SimOptions& o,
                Eigen::VectorXd& kp, Eigen::VectorXd& kd) {
  const model::RobotModel& r = w.robot;
  model::RobotData data(r);
  model::forwardKinematics(r, data, q0);
  const std::vector<bool> legs = r.onFootChains();
  kp = kd = Eigen::VectorXd::Zero(w.m->nv);
  const double omega = 2 * M_PI * o.servo_hz;
  for (size_t l = 0; l < r.links.size(); ++l) {
    const model::Link& link = r.links[l];
    if (link.idx_v < 0 || link.joint_type == model::JointType::FreeFlyer) continue;
    std::vector<bool> inside(r.links.size(), false), outside(r.links.size(), true);
    for (int k : r.subtree[l]) inside[k] = true, outside[k] = false;
    double I = axisInertia(r, data, static_cast<int>(l), inside);
    if (legs[l]) I = std::max(I, axisInertia(r, data, static_cast<int>(l), outside));
    I += jointArmature(r, static_cast<int>(l), o);
    const int dof = w.dof_of_link[l];
    kp[dof] = I * omega * omega;
    kd[dof] = 2 * o.damping_ratio * I * omega;
  }
}

double tilt(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) {
  const Eigen::Vector3d za = a * Eigen::Vector3d::UnitZ(), zb = b * Eigen::Vector3d::UnitZ();
  return std::acos(std::clamp(za.dot(zb), -1.0, 1.0));
}

Eigen::Quaterniond baseQuat(const mjtNum* qpos) {
  return Eigen::Quaterniond(qpos[3], qpos[4], qpos[5], qpos[6]).normalized();
}

// What the contacts say at one instant.
struct ContactReading {
  Eigen::Vector2d cop = Eigen::Vector2d::Zero();
  std::array<double, 2> force = {0, 0};
  double total = 0;
};

ContactReading readContacts(const MjWorld& w, const std::vector<collision::Obstacle>& obstacles,
                            double t, SimResult& out,
                            std::map<std::pair<int, int>, size_t>& touched) {
  const mjModel* m = w.m;
  const mjData* d = w.d;
  ContactReading c;
  Eigen::Vector2d moment = Eigen::Vector2d::Zero();
  for (int i = 0; i < d->ncon; ++i) {
    const mjContact& k = d->contact[i];
    const bool floor1 = k.geom1 == w.floor_geom;
    const int other = floor1 ? k.geom2 : k.geom1;
    const int link = w.link_of_body[m->geom_bodyid[other]];
    if (floor1 || k.geom2 == w.floor_geom) {
      mjtNum f[6];
      mj_contactForce(m, d, i, f);
      const double fz = std::abs(f[0] * k.frame[2]);  // normal force along the plane's z
      moment += fz * Eigen::Vector2d(k.pos[0], k.pos[1]);
      c.total += fz;
      for (int s : {0, 1})
        if (link == w.robot.feet[s].link) c.force[s] += fz;
      continue;
    }
    const int obstacle = w.obstacle_of_geom[k.geom1] >= 0 ? w.obstacle_of_geom[k.geom1]
                                                          : w.obstacle_of_geom[k.geom2];
    const int robot_geom = w.obstacle_of_geom[k.geom1] >= 0 ? k.geom2 : k.geom1;
    const int robot_link = w.link_of_body[m->geom_bodyid[robot_geom]];
    if (obstacle < 0 || robot_link < 0 || k.dist > 0) continue;
    const auto key = std::make_pair(robot_link, obstacle);
    auto it = touched.find(key);
    if (it == touched.end()) {
      touched[key] = out.contacts.size();
      out.contacts.push_back(
          {t, w.robot.links[robot_link].name, obstacles[obstacle].name, -k.dist});
    } else {
      out.contacts[it->second].depth = std::max(out.contacts[it->second].depth, -k.dist);
    }
  }
  if (c.total > 0) c.cop = moment / c.total;
  return c;
}

}  // namespace

std::pair<double, std::string> SimResult::maxTorqueRatio() const {
  std::pair<double, std::string> best{0, ""};
  for (const auto& t : torques)
    if (std::isfinite(t.limit) && t.peak / t.limit > best.first) best = {t.peak / t.limit, t.joint};
  return best;
}

const JointTorque* SimResult::saturation() const {
  if (!clamped) return nullptr;
  const JointTorque* worst = nullptr;
  for (const auto& t : torques)
    if (t.saturated > spike && (!worst || t.saturated > worst->saturated)) worst = &t;
  return worst;
}

SimResult simulateWalk(const model::RobotModel& robot,
                       const std::vector<collision::Obstacle>& obstacles,
                       const walk::WalkTrajectory& walk, const SimOptions& o,
                       const std::function<bool(double)>& progress) {
  if (walk.samples.empty()) throw std::invalid_argument("simulate: the walk has no samples");
  if (robot.feet[0].link < 0 || robot.feet[1].link < 0)
    throw std::invalid_argument("simulate: " + robot.name + " has no feet in its profile");
  const auto started = std::chrono::steady_clock::now();
  MjWorld w(robot, obstacles, o);
  mjModel* m = w.m;
  mjData* d = w.d;
  std::vector<Eigen::VectorXd> qs;
  for (const auto& s : walk.samples) qs.push_back(s.q);
  const std::vector<Eigen::Vector2d> zmp = walk::multibodyZmp(robot, qs, walk.dt);
  const PlannedMotion plan = plannedMotion(w, walk, zmp, o.feedforward);
  Eigen::VectorXd kp, kd;
  servoGains(w, walk.samples.front().q, o, kp, kd);
  // The servo's damping goes in as joint damping, which MuJoCo's Euler integrator treats
  // implicitly (stable at any gain); the reference velocity's share is added explicitly.
  for (int i = 0; i < m->nv; ++i) m->dof_damping[i] = kd[i];

  SimResult out;
  out.clamped = o.saturate || (o.limits && robot.effort_limits_published);
  out.spike = o.spike;
  std::vector<std::pair<int, double>> drives;  // (dof, effort limit) of each actuated joint
  for (size_t l = 0; l < robot.links.size(); ++l) {
    const model::Link& link = robot.links[l];
    if (link.idx_v < 0 || link.joint_type == model::JointType::FreeFlyer) continue;
    const double limit =
        robot.effort_limit.size() == robot.nv ? robot.effort_limit[link.idx_v] : INFINITY;
    drives.emplace_back(w.dof_of_link[l], limit);
    out.torques.push_back({link.joint_name, 0, limit});
  }

  mj_resetData(m, d);
  std::copy(plan.qpos[0].data(), plan.qpos[0].data() + m->nq, d->qpos);
  mj_forward(m, d);
  const size_t n = walk.samples.size();
  const double t0 = walk.samples.front().t;  // the simulation's clock starts at 0, the walk's here
  const int per_sample = std::max(1, static_cast<int>(std::lround(walk.dt / o.timestep)));
  const long steps = static_cast<long>((walk.duration() + o.hold) / o.timestep);
  const double weight = robot.totalMass() * 9.81;
  std::map<std::pair<int, int>, size_t> touched;
  std::vector<double> over(drives.size(), 0.0);  // time each joint has asked over its limit
  std::array<bool, 2> anchored = {false, false};
  std::array<Eigen::Vector2d, 2> anchor = {Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero()};
  double sq = 0;
  long counted = 0;
  for (long step = 0; step < steps; ++step) {
    const double u = d->time / walk.dt;
    const size_t k = std::min(static_cast<size_t>(u), n - 1), k1 = std::min(k + 1, n - 1);
    const double f = k1 > k ? u - static_cast<double>(k) : 0.0;
    const bool after = d->time > walk.duration();
    for (size_t j = 0; j < drives.size(); ++j) {
      const int dof = drives[j].first;
      const int l = m->dof_jntid[dof], a = m->jnt_qposadr[l];
      const double q_ref = (1 - f) * plan.qpos[k][a] + f * plan.qpos[k1][a];
      const double v_ref = after ? 0.0 : (1 - f) * plan.qvel[k][dof] + f * plan.qvel[k1][dof];
      const double ff = (1 - f) * plan.torque[k][dof] + f * plan.torque[k1][dof];
      // MuJoCo adds the damping's -kd v itself.
      const double tau = ff + kp[dof] * (q_ref - d->qpos[a]) + kd[dof] * v_ref;
      JointTorque& jt = out.torques[j];
      const double asked = std::abs(tau - kd[dof] * d->qvel[dof]);
      jt.peak = std::max(jt.peak, asked);
      over[j] = asked > drives[j].second ? over[j] + o.timestep : 0.0;
      if (over[j] > jt.saturated) {
        jt.saturated = over[j];
        jt.saturated_at = t0 + d->time - over[j] + o.timestep;
      }
      // The motor gives the applied force less MuJoCo's damping (-kd v, the servo's D term):
      // that sum is what the limit bounds.
      const double limit = drives[j].second, damping = kd[dof] * d->qvel[dof];
      d->qfrc_applied[dof] = out.clamped ? std::clamp(tau, damping - limit, damping + limit) : tau;
    }
    mj_step(m, d);
    if (d->warning[mjWARN_BADQACC].number > 0) {
      out.diverged = out.fell = true;
      out.fell_at = t0 + d->time;
      break;
    }
    if ((step + 1) % per_sample != 0) continue;

    const size_t s = std::min(static_cast<size_t>(std::lround(d->time / walk.dt)), n - 1);
    const walk::WalkSample& planned = walk.samples[s];
    SimSample sample;
    sample.t = t0 + d->time;
    sample.q = w.fromQpos(d->qpos);
    sample.zmp = zmp[s];
    const ContactReading c = readContacts(w, obstacles, sample.t, out, touched);
    sample.cop = c.cop;
    sample.force = c.force;
    out.samples.push_back(sample);

    const Eigen::Vector3d p(d->qpos[0], d->qpos[1], d->qpos[2]);
    const Eigen::Vector3d p_plan = plan.qpos[s].head<3>();
    const Eigen::Quaterniond r = baseQuat(d->qpos), r_plan = baseQuat(plan.qpos[s].data());
    out.max_base_position_error = std::max(out.max_base_position_error, (p - p_plan).norm());
    out.max_base_orientation_error =
        std::max(out.max_base_orientation_error, r.angularDistance(r_plan));
    if (p.z() < p_plan.z() - o.fall_height || tilt(r, r_plan) > o.fall_tilt) {
      out.fell = true;
      out.fell_at = sample.t;
      break;
    }
    if (c.total > 0.5 * weight) {
      const double e = (c.cop - sample.zmp).norm();
      sq += e * e;
      ++counted;
      out.cop_zmp_max = std::max(out.cop_zmp_max, e);
    }
    for (int side : {0, 1}) {
      const bool stance =
          planned.support == walk::Support::kDouble ||
          planned.support == (side == 0 ? walk::Support::kLeft : walk::Support::kRight);
      if (!stance) {
        anchored[side] = false;
        continue;
      }
      const Eigen::Vector2d at = w.soleCenter(d, side).head<2>();
      if (!anchored[side] && c.force[side] > 0.1 * weight) anchored[side] = true, anchor[side] = at;
      if (anchored[side]) out.max_slip = std::max(out.max_slip, (at - anchor[side]).norm());
    }
    if (progress && !progress(static_cast<double>(step + 1) / static_cast<double>(steps))) break;
  }
  out.dropped_contacts = d->warning[mjWARN_CONTACTFULL].number;
  out.cop_zmp_rms = counted ? std::sqrt(sq / static_cast<double>(counted)) : 0.0;
  out.duration = d->time;
  out.wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  return out;
}

}  // namespace glissade::sim
