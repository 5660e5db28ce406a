#include <gtest/gtest.h>

#include <cmath>

#include "core/constraints/projector.h"
#include "core/constraints/stability.h"
#include "core/model/configuration.h"
#include "core/model/errors.h"
#include "core/model/kinematics.h"
#include "core/model/robot_loader.h"
#include "core/walk/footsteps.h"
#include "core/walk/multibody_zmp.h"
#include "core/walk/preview_control.h"
#include "core/walk/swing_foot.h"
#include "core/walk/walk_csv.h"
#include "core/walk/walk_generator.h"
#include "core/walk/walk_in_place.h"
#include "walk_fixtures.h"

namespace glissade::walk {
namespace {

TEST(PreviewControl, RiccatiSolutionSatisfiesItsEquation) {
  for (double zc : {0.6, 0.814, 1.0}) {
    PreviewParameters p;
    p.zc = zc;
    const PreviewGains g = computePreviewGains(p);
    EXPECT_LT(g.riccatiResidual(), 1e-12) << zc;
    EXPECT_EQ(g.Gp.size(), 320u);  // 1.6 s at 5 ms
    EXPECT_GT(g.Ks, 0);
    EXPECT_DOUBLE_EQ(g.Gp[0], -g.Ks);  // Gp(1) = -Ks (Katayama)
    // The preview gains fade with the horizon.
    EXPECT_LT(std::abs(g.Gp.back()), 0.01 * std::abs(*std::min_element(g.Gp.begin(), g.Gp.end())));
  }
  EXPECT_THROW(computePreviewGains({0.8, 0.0}), std::invalid_argument);
}

TEST(PreviewControl, TracksAZmpStepAndComesToRest) {
  const PreviewGains g = computePreviewGains({0.814});
  std::vector<double> ref(1200, 0.0);
  for (size_t k = 400; k < ref.size(); ++k) ref[k] = k < 420 ? 0.1 * (k - 400) / 20.0 : 0.1;
  const AxisTrajectory t = previewTrack(g, ref, 0);
  double err = 0;
  for (size_t k = 0; k < ref.size(); ++k) err = std::max(err, std::abs(t.zmp[k] - ref[k]));
  EXPECT_LT(err, 3e-3);
  EXPECT_NEAR(t.c.back(), 0.1, 1e-4);
  EXPECT_NEAR(t.dc.back(), 0, 1e-4);
  // The cart-table ZMP is what the trajectory implies: p = c - zc/g c''.
  for (size_t k = 0; k < ref.size(); k += 50)
    EXPECT_NEAR(t.zmp[k], t.c[k] - g.params.zc / g.params.g * t.ddc[k], 1e-12);
}

// A weight shift after 0.6 s standing, then 0.9 s to stop: the plain preview is still settling
// at the end; with resting ends the CoM leaves rest at c0 and comes to rest on the last
// reference, smoothly, and in between is the preview begun 0.6 s earlier.
TEST(PreviewControl, StartsAndStopsAtRestWithinTheWalksOwnTimes) {
  const PreviewGains g = computePreviewGains({0.814});
  std::vector<double> ref(300, 0.1);
  for (size_t k = 0; k < 200; ++k) ref[k] = k < 120 ? 0 : 0.1 * (k - 120) / 80.0;
  const RestingEnds ends{120, 120, 100};
  const AxisTrajectory plain = previewTrack(g, ref, 0);
  EXPECT_GT(std::abs(plain.c.back() - 0.1), 1e-3);  // 0.5 s after the reference stops
  const AxisTrajectory t = previewTrackAtRest(g, ref, 0, ends);
  ASSERT_EQ(t.c.size(), ref.size());
  EXPECT_EQ(t.c[0], 0);
  EXPECT_EQ(t.dc[0], 0);
  EXPECT_EQ(t.ddc[0], 0);
  EXPECT_NEAR(t.c.back(), 0.1, 1e-12);
  EXPECT_NEAR(t.dc.back(), 0, 1e-12);
  EXPECT_NEAR(t.ddc.back(), 0, 1e-12);
  std::vector<double> led(ends.lead, 0.0);
  led.insert(led.end(), ref.begin(), ref.end());
  const AxisTrajectory early = previewTrack(g, led, 0);
  for (size_t k = ends.head; k + 1 + ends.tail < ref.size(); ++k)
    EXPECT_NEAR(t.c[k], early.c[k + ends.lead], 1e-12) << k;
  const double dt = g.params.dt;
  double jump = 0, off = 0;
  for (size_t k = 0; k + 1 < ref.size(); ++k) {
    // Continuous acceleration: consecutive samples differ by a bounded jerk.
    jump = std::max(jump, std::abs(t.ddc[k + 1] - t.ddc[k]) / dt);
    EXPECT_NEAR(t.c[k + 1] - t.c[k], 0.5 * (t.dc[k] + t.dc[k + 1]) * dt, 1e-6) << k;
    off = std::max(off, std::abs(t.zmp[k] - ref[k]));
    EXPECT_NEAR(t.zmp[k], t.c[k] - g.params.zc / g.params.g * t.ddc[k], 1e-12);
  }
  EXPECT_LT(jump, 20.0);  // m/s^3
  // The cart's ZMP leaves the reference to start and stop sooner: by 1.6 cm at the start, and
  // at the end by 2.7 cm, where this quick shift leaves the CoM 2.7 cm behind (a walk's last
  // transfer, from a sway of a few centimetres, leaves it less). Both feet are down.
  EXPECT_LT(off, 0.03);
}

TEST(SwingFoot, LiftsToItsHeightAndLandsFlatAtRest) {
  Footprint a{model::kRight, 0, -0.1, 0, 0}, b{model::kRight, 0.2, -0.12, 0.3, 1};
  const double h = 0.05, e = 1e-4;
  EXPECT_TRUE(swingPose(a, b, h, 0).translation().isApprox(Eigen::Vector3d(0, -0.1, 0)));
  EXPECT_TRUE(swingPose(a, b, h, 1).translation().isApprox(Eigen::Vector3d(0.2, -0.12, 0)));
  EXPECT_NEAR(swingPose(a, b, h, 0.5).translation().z(), h, 1e-12);
  for (double tau : {0.0, 1.0}) {
    // Zero velocity at lift-off and touch-down (one-sided differences).
    const double t2 = tau == 0 ? e : 1 - e;
    EXPECT_LT((swingPose(a, b, h, t2).translation() - swingPose(a, b, h, tau).translation()).norm(),
              1e-6);
  }
  EXPECT_NEAR(swingPose(a, b, h, 0.7).linear().col(2).z(), 1, 1e-12);  // flat all along
}

using test::StraightPath;

TEST(Footsteps, AlternateWithinTheLimitsAndEndSideBySide) {
  StraightPath sp;
  ASSERT_TRUE(sp.ok);
  const FootstepLimits lim = footstepLimits(*sp.m, sp.m->gait);
  const auto steps = placeFootsteps(*sp.m, sp.path, 0, sp.path.length(), lim);
  ASSERT_GE(steps.size(), 6u);  // 1.2 m in steps of at most 0.2 m past the other foot
  auto feet = footprintsAt(*sp.m, sp.path, 0);
  for (size_t i = 0; i < steps.size(); ++i) {
    if (i > 0) {
      EXPECT_NE(steps[i].side, steps[i - 1].side);
    }
    const auto& stance = feet[1 - steps[i].side];
    EXPECT_TRUE(lim.allows(stance, steps[i])) << i;
    EXPECT_GE(steps[i].s, feet[steps[i].side].s);
    feet[steps[i].side] = steps[i];
  }
  EXPECT_DOUBLE_EQ(feet[0].s, sp.path.length());
  EXPECT_DOUBLE_EQ(feet[1].s, sp.path.length());
  EXPECT_NEAR(feet[0].x, feet[1].x, 1e-9);
}

// The base goes straight on while the robot turns to face its right (as where a path turns
// to pass sideways): greedy steps would put the leading foot so far ahead that the other one
// then shuffles on by millimetres. Each step keeps the other foot able to come alongside.
TEST(Footsteps, TurningWhileWalkingOnDoesNotShuffle) {
  StraightPath sp(24, -0.08);
  ASSERT_TRUE(sp.ok);
  const FootstepLimits lim = footstepLimits(*sp.m, sp.m->gait);
  const auto steps = placeFootsteps(*sp.m, sp.path, 0, sp.path.length(), lim);
  ASSERT_FALSE(steps.empty());
  auto feet = footprintsAt(*sp.m, sp.path, 0);
  int shuffles = 0;
  for (size_t i = 0; i < steps.size(); ++i) {
    const Footprint& p = steps[i];
    EXPECT_TRUE(lim.allows(feet[1 - p.side], p)) << i;
    const double moved = std::hypot(p.x - feet[p.side].x, p.y - feet[p.side].y);
    const double turned = std::abs(p.yaw - feet[p.side].yaw);
    shuffles += i + 1 < steps.size() && moved < 0.01 && turned < 0.02;
    feet[p.side] = p;
  }
  EXPECT_EQ(shuffles, 0) << steps.size() << " steps";
  EXPECT_DOUBLE_EQ(feet[0].s, sp.path.length());
  EXPECT_DOUBLE_EQ(feet[1].s, sp.path.length());
}

// Straight on for 0.5 m, then turning right 0.08 rad every 5 cm: the first stride into the turn
// is whole (twice x_max, from behind the stance foot to ahead of it), as the other foot can
// still come alongside it, though its first landings on the way there lie too near the turned
// foot: a scan that stopped at those (it did) shortened the stride to 0.375 m.
TEST(Footsteps, AStrideIntoATurnIsWhole) {
  StraightPath sp(24, -0.08, 10);
  ASSERT_TRUE(sp.ok);
  const FootstepLimits lim = footstepLimits(*sp.m, sp.m->gait);
  const auto steps = placeFootsteps(*sp.m, sp.path, 0, sp.path.length(), lim);
  auto feet = footprintsAt(*sp.m, sp.path, 0);
  const double turn_starts = sp.path.s[10];
  bool first = true;
  for (const Footprint& p : steps) {
    EXPECT_TRUE(lim.allows(feet[1 - p.side], p));
    if (first && p.s > turn_starts) {
      EXPECT_NEAR(std::hypot(p.x - feet[p.side].x, p.y - feet[p.side].y), 2 * lim.x_max, 1e-6);
      first = false;
    }
    feet[p.side] = p;
  }
  EXPECT_FALSE(first);
  EXPECT_DOUBLE_EQ(feet[0].s, sp.path.length());
  EXPECT_DOUBLE_EQ(feet[1].s, sp.path.length());
}

// A stride profile: nominal, a quarter from s = 0.4, nominal again from 0.8. Each stride takes
// the scale where its foot stood and never lands past the start of shorter strides.
TEST(Footsteps, FollowAStrideProfile) {
  StraightPath sp;
  ASSERT_TRUE(sp.ok);
  const FootstepLimits lim = footstepLimits(*sp.m, sp.m->gait);
  const StrideProfile profile{{0.0, 0.4, 0.8}, {1.0, 0.25, 1.0}};
  const auto steps = placeFootsteps(*sp.m, sp.path, 0, sp.path.length(), lim, profile);
  ASSERT_FALSE(steps.empty());
  auto feet = footprintsAt(*sp.m, sp.path, 0);
  int short_steps = 0;
  for (const Footprint& p : steps) {
    const Footprint& from = feet[p.side];
    const double scale = profile.at(from.s);
    EXPECT_TRUE(scaledLimits(lim, scale).allows(feet[1 - p.side], p));
    if (scale < 1) {  // nominal strides are bounded by the stance foot alone
      EXPECT_LE(std::hypot(p.x - from.x, p.y - from.y), scale * lim.x_max + 1e-9) << from.s;
    }
    EXPECT_LE(p.s, profile.nextDrop(from.s) + 1e-12) << from.s;
    short_steps += scale < 1;
    feet[p.side] = p;
  }
  EXPECT_GE(short_steps, 6);  // 0.4 m of strides of at most 5 cm, two feet
  EXPECT_DOUBLE_EQ(feet[0].s, sp.path.length());
  EXPECT_DOUBLE_EQ(feet[1].s, sp.path.length());
  EXPECT_DOUBLE_EQ(profile.at(0.5), 0.25);
  EXPECT_DOUBLE_EQ(profile.nextDrop(0.1), 0.4);
  EXPECT_TRUE(std::isinf(profile.nextDrop(0.5)));
}

TEST(WalkGenerator, StraightWalkMeetsItsTasksAndTracksTheZmp) {
  StraightPath sp;
  const Eigen::VectorXd& q0 = sp.path.configurations.front();
  model::RobotData d(*sp.m);
  model::forwardKinematics(*sp.m, d, q0);
  PreviewParameters pp;
  pp.zc = model::centerOfMass(*sp.m, d).z();
  const PreviewGains gains = computePreviewGains(pp);
  const scene::WalkParameters wp = scene::walkParameters(*sp.m);
  AnimationOptions plain;
  plain.zmp_correction_below = 0;  // one preview pass: the cart-table ZMP tracks the reference
  const PieceResult r = animatePiece(sp.m, sp.path, 0, sp.path.length(), q0, wp, gains, plain);
  ASSERT_TRUE(r.ok) << r.message;
  const WalkTrajectory& t = r.trajectory;
  EXPECT_LE(t.residuals.feet, 1e-5);
  EXPECT_LE(t.residuals.com_xy, 1e-5);
  EXPECT_LE(t.residuals.com_z, 1e-5);
  EXPECT_LE(t.residuals.waist, 1e-5);
  // From the first lift-off to the last landing; standing at each end, the CoM leaves rest and
  // comes to it sooner than the preview alone would, the ZMP off the reference meanwhile.
  ASSERT_FALSE(t.steps.empty());
  double zmp_max = 0, zmp_rms = 0, ends_max = 0;
  int walking = 0;
  for (const auto& w : t.samples) {
    const double e = (w.zmp_cart - w.zmp_ref).norm();
    if (w.t < t.steps.front().t_lift || w.t > t.steps.back().t_land) {
      ends_max = std::max(ends_max, e);
      continue;
    }
    zmp_max = std::max(zmp_max, e);
    zmp_rms += e * e;
    ++walking;
  }
  zmp_rms = std::sqrt(zmp_rms / walking);
  EXPECT_LT(zmp_rms, 0.003);  // a few millimetres,
  EXPECT_LT(zmp_max, 0.02);   // more where the short last step's 25 ms double support jumps
  EXPECT_LT(ends_max, 0.04);
  // The correction pass brings the multibody ZMP nearer the reference.
  AnimationOptions corrected;
  corrected.zmp_correction_below = 1;  // always
  const PieceResult c = animatePiece(sp.m, sp.path, 0, sp.path.length(), q0, wp, gains, corrected);
  ASSERT_TRUE(c.ok) << c.message;
  auto multibodyError = [&](const WalkTrajectory& w) {
    std::vector<Eigen::VectorXd> qs;
    for (const auto& s : w.samples) qs.push_back(s.q);
    const auto mb = multibodyZmp(*sp.m, qs, w.dt);
    double rms = 0;
    for (size_t k = 0; k < mb.size(); ++k) rms += (mb[k] - w.samples[k].zmp_ref).squaredNorm();
    return std::sqrt(rms / mb.size());
  };
  EXPECT_LT(multibodyError(c.trajectory), 0.7 * multibodyError(t));
  // The robot ends where the path ends, at rest, and a stance foot never slips.
  EXPECT_NEAR(t.samples.back().q[0], sp.path.configurations.back()[0], 0.01);
  for (size_t k = 1; k < t.samples.size(); ++k) {
    const auto& a = t.samples[k - 1];
    const auto& b = t.samples[k];
    if (a.support == Support::kDouble || b.support == Support::kDouble) continue;
    const int stance = b.support == Support::kLeft ? model::kLeft : model::kRight;
    model::forwardKinematics(*sp.m, d, a.q);
    const Eigen::Vector3d pa = d.oMf[sp.m->feet[stance].frame].translation();
    model::forwardKinematics(*sp.m, d, b.q);
    EXPECT_LT((d.oMf[sp.m->feet[stance].frame].translation() - pa).norm(), 1e-4) << b.t;
  }
}

namespace {

PieceResult animateStraight(const StraightPath& sp, double length, const AnimationOptions& o) {
  const Eigen::VectorXd& q0 = sp.path.configurations.front();
  model::RobotData d(*sp.m);
  model::forwardKinematics(*sp.m, d, q0);
  PreviewParameters pp;
  pp.zc = model::centerOfMass(*sp.m, d).z();
  return animatePiece(sp.m, sp.path, 0, length, q0, scene::walkParameters(*sp.m),
                      computePreviewGains(pp), o);
}

}  // namespace

// A swing foot passes the stance foot low: from beside and behind it, the swing clears; from
// behind it, across to its side, the sole sweeps through the stance sole.
TEST(Footsteps, ASwingClearsTheStanceSoleOnlyWhenItPassesBesideIt) {
  StraightPath sp(0);
  const FootstepLimits lim = footstepLimits(*sp.m, sp.m->gait);
  const Footprint stance{model::kRight, 0, -0.095, 0, 0};
  const Footprint beside{model::kLeft, -0.2, 0.095, 0, 0}, ahead{model::kLeft, 0.2, 0.095, 0, 1};
  const Footprint behind{model::kLeft, -0.28, -0.075, 0, 0};
  EXPECT_TRUE(lim.swingClears(stance, beside, ahead));
  EXPECT_FALSE(lim.swingClears(stance, behind, {model::kLeft, 0, 0.095, 0, 1}));
  EXPECT_TRUE(lim.allows(stance, ahead));
}

// The base goes straight on while it turns from 0.8 rad to its left to 2 rad to its right, 0.12
// rad each 5 cm: a foot turned far ahead of the other could leave it behind its heel, to swing
// through its sole. Each landing leaves the other foot a clear swing to come alongside it.
TEST(Footsteps, ALandingLeavesTheOtherFootAClearSwingAlongside) {
  StraightPath sp(24, -0.12, 0, 0.8);
  ASSERT_TRUE(sp.ok);
  const FootstepLimits lim = footstepLimits(*sp.m, sp.m->gait);
  const auto steps = placeFootsteps(*sp.m, sp.path, 0, sp.path.length(), lim);
  ASSERT_FALSE(steps.empty());
  auto feet = footprintsAt(*sp.m, sp.path, 0);
  for (const Footprint& p : steps) {
    const model::Side other = model::otherSide(p.side);
    EXPECT_TRUE(lim.allows(feet[other], p)) << p.s;
    EXPECT_TRUE(lim.swingClears(p, feet[other], footprintsAt(*sp.m, sp.path, p.s)[other])) << p.s;
    feet[p.side] = p;
  }
  EXPECT_DOUBLE_EQ(feet[0].s, sp.path.length());
  EXPECT_DOUBLE_EQ(feet[1].s, sp.path.length());
}

// A turn of 1.6 rad on the spot. Turned about the base's centre, the turning sole's heel meets
// the other sole at about 0.35 rad, half the gait's outward limit: the foot steps out to turn
// to its limit, the walk takes fewer steps, and its feet reach what they are set to.
TEST(Footsteps, TurningOnTheSpotStepsOutToTheYawLimit) {
  StraightPath sp(0);
  ASSERT_TRUE(sp.ok);
  constraints::Projector proj(sp.m,
                              {{constraints::staticStability(*sp.m, sp.path.at(*sp.m, 0)), true}});
  sp.path.configurations.clear();
  for (int i = 0; i <= 16; ++i) {
    Eigen::VectorXd q = sp.m->halfSittingAt(0, 0, 0.1 * i);
    ASSERT_TRUE(proj.project(q).success);
    sp.path.configurations.push_back(q);
  }
  planning::computeParameter(*sp.m, sp.path);
  const FootstepLimits lim = footstepLimits(*sp.m, sp.m->gait);
  const double end = sp.path.length();
  const auto steps = placeFootsteps(*sp.m, sp.path, 0, end, lim);
  ASSERT_FALSE(steps.empty());
  auto feet = footprintsAt(*sp.m, sp.path, 0);
  double outward = 0;  // the largest turn out from the stance foot
  for (const Footprint& p : steps) {
    const Footprint& stance = feet[1 - p.side];
    EXPECT_TRUE(lim.allows(stance, p)) << p.s;
    EXPECT_TRUE(lim.swingClears(stance, feet[p.side], p)) << p.s;
    const double turn = std::remainder(p.yaw - stance.yaw, 2 * M_PI);
    outward = std::max(outward, p.side == model::kLeft ? turn : -turn);
    feet[p.side] = p;
  }
  EXPECT_GT(outward, 0.9 * -lim.yaw_min);
  EXPECT_LE(steps.size(), 6u);  // 1.6 rad at 0.885 rad a step pair, and a last one alongside
  const auto last = footprintsAt(*sp.m, sp.path, end);
  for (int side : {0, 1}) {
    EXPECT_NEAR(feet[side].x, last[side].x, 1e-9);
    EXPECT_NEAR(feet[side].y, last[side].y, 1e-9);
  }
  const PieceResult r = animateStraight(sp, end, {});
  ASSERT_TRUE(r.ok) << r.message;
  EXPECT_LE(r.trajectory.residuals.feet, 1e-5);
}

// The paper's small-space argument, as Algorithm 1 uses it: shorter strides are faster and
// sway the CoM less about the sliding path (y = 0 here).
TEST(WalkGenerator, ShorterStridesSwayLess) {
  StraightPath sp(8);
  double previous = 1;
  for (double scale : {1.0, 0.25, 1.0 / 16}) {
    AnimationOptions o;
    o.step_scale = scale;
    const PieceResult r = animateStraight(sp, 0.2, o);
    ASSERT_TRUE(r.ok) << r.message;
    double sway = 0;
    for (const auto& w : r.trajectory.samples) sway = std::max(sway, std::abs(w.com.y()));
    EXPECT_LT(sway, 0.6 * previous) << "step scale " << scale;
    for (const auto& st : r.trajectory.steps)
      EXPECT_LE(std::hypot(st.to.x - st.from.x, st.to.y - st.from.y), 0.2 * scale + 1e-6);
    previous = sway;
  }
  // A few millimetres with 12.5 mm strides, the weight moved at the nominal double support's pace.
  EXPECT_LT(previous, 0.006);
}

// The path raises the right arm 1.2 rad while it walks 0.8 m. The posture moves during the swings
// (minimum jerk) and each swing lasts long enough for its peak speed to stay under
// posture_speed, or the joint's own URDF limit where lower. That limit paces this walk: at twice
// the limit the walk is shorter and moves the arm faster than the lower limit allows, and at
// either the limit holds.
TEST(WalkGenerator, TheArmsSpeedLimitPacesTheSwings) {
  StraightPath sp(16);
  ASSERT_TRUE(sp.ok);
  const int arm = sp.m->links[sp.m->jointLink("RARM_JOINT0")].idx_q;
  const Eigen::VectorXd ref = sp.path.configurations.front();
  constraints::Projector p(sp.m, {{constraints::staticStability(*sp.m, ref), true}});
  const double n = static_cast<double>(sp.path.size() - 1);
  for (size_t i = 0; i < sp.path.size(); ++i) {
    sp.path.configurations[i][arm] -= 1.2 * static_cast<double>(i) / n;
    ASSERT_TRUE(p.project(sp.path.configurations[i]).success);
  }
  planning::computeParameter(*sp.m, sp.path);
  auto walk = [&](double speed, double& peak) {
    AnimationOptions o;
    o.posture_speed = speed;
    const PieceResult r = animateStraight(sp, sp.path.length(), o);
    EXPECT_TRUE(r.ok) << r.message;
    peak = 0;
    const auto& w = r.trajectory.samples;
    for (size_t k = 1; k < w.size(); ++k)
      peak = std::max(peak, std::abs(w[k].q[arm] - w[k - 1].q[arm]) / r.trajectory.dt);
    return r.trajectory.duration();
  };
  double slow_peak, fast_peak;
  const double slow = walk(0.5, slow_peak), fast = walk(1.0, fast_peak);
  EXPECT_LE(slow_peak, 0.5 * 1.05);
  EXPECT_LE(fast_peak, 1.0 * 1.05);
  EXPECT_GT(fast_peak, 0.5 * 1.05) << "the slow limit binds nowhere: " << fast_peak << " rad/s";
  EXPECT_LT(fast, slow - 0.5) << fast << " s against " << slow << " s";
  // An arm whose URDF limit is 0.5 rad/s keeps to it under the 1 rad/s limit.
  auto limited = std::make_shared<model::RobotModel>(*sp.m);
  limited->velocity_limit[limited->links[limited->jointLink("RARM_JOINT0")].idx_v] = 0.5;
  sp.m = limited;
  double limited_peak;
  EXPECT_NEAR(walk(1.0, limited_peak), slow, 1e-9);
  EXPECT_LE(limited_peak, 0.5 * 1.05);
}

// The path's yaw turns a corner: straight, then 1.6 rad/m from its ninth configuration on.
// Taken in one sample, a corner jerks the hips' yaw and the multibody ZMP with them (a 4 cm
// spike in one sample of a kestrel_apartment walk, which then failed); the waist rounds it over
// +-50 ms, and keeps within 6 mrad of the path's yaw (the rounding's lag at the walk's own turn
// rate: its first stride into the turn is whole).
TEST(WalkGenerator, TheWaistRoundsTheCornersOfThePathsYaw) {
  StraightPath sp(16, -0.08, 8);
  ASSERT_TRUE(sp.ok);
  auto walk = [&](double smoothing) {
    AnimationOptions o;
    o.zmp_correction_below = 0;
    o.waist_smoothing = smoothing;
    const PieceResult r = animateStraight(sp, sp.path.length(), o);
    EXPECT_TRUE(r.ok) << r.message;
    return r.trajectory;
  };
  auto peakAcceleration = [](const WalkTrajectory& t) {  // of the waist's yaw (rad/s^2)
    auto turn = [&](size_t k) {                          // from sample k - 1 to k
      return std::remainder(model::baseYaw(t.samples[k].q) - model::baseYaw(t.samples[k - 1].q),
                            2 * M_PI);
    };
    double peak = 0;
    for (size_t k = 1; k + 1 < t.samples.size(); ++k)
      peak = std::max(peak, std::abs(turn(k + 1) - turn(k)) / (t.dt * t.dt));
    return peak;
  };
  const WalkTrajectory sharp = walk(0), rounded = walk(0.05);
  ASSERT_FALSE(rounded.samples.empty());
  EXPECT_LT(peakAcceleration(rounded), 0.25 * peakAcceleration(sharp)) << peakAcceleration(sharp);
  double off = 0;
  for (const auto& w : rounded.samples) {
    const double path_yaw = model::baseYaw(sp.path.at(*sp.m, w.s));
    off = std::max(off, std::abs(std::remainder(model::baseYaw(w.q) - path_yaw, 2 * M_PI)));
  }
  EXPECT_LT(off, 0.006);
}

TEST(WalkCsv, RoundTripsAndNamesABadSupport) {
  StraightPath sp(4);
  const PieceResult r = animateStraight(sp, sp.path.length(), {});
  ASSERT_TRUE(r.ok) << r.message;
  const std::string dir = test::tempDir("walk_csv");
  const std::string text = walkCsv(*sp.m, r.trajectory);
  const WalkTrajectory back = readWalkCsv(*sp.m, test::writeFile(dir + "/walk.csv", text));
  ASSERT_EQ(back.samples.size(), r.trajectory.samples.size());
  EXPECT_NEAR(back.dt, r.trajectory.dt, 1e-12);
  for (size_t k = 0; k < back.samples.size(); k += 97) {
    const auto& a = r.trajectory.samples[k];
    const auto& b = back.samples[k];
    EXPECT_LT((a.q - b.q).cwiseAbs().maxCoeff(), 1e-9);
    EXPECT_LT((a.com - b.com).norm(), 1e-9);
    EXPECT_EQ(a.support, b.support);
  }
  std::string bad = text;
  bad.replace(bad.rfind(",double"), 7, ",both");
  try {
    readWalkCsv(*sp.m, test::writeFile(dir + "/bad.csv", bad));
    ADD_FAILURE() << "no error";
  } catch (const LoadError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("bad.csv:" + std::to_string(back.samples.size() + 1)), std::string::npos)
        << what;
    EXPECT_NE(what.find("'both'"), std::string::npos) << what;
  }
}

// Standing still, the ZMP is under the CoM; translating the whole robot at constant
// acceleration a, it is the cart-table's c - (c_z / g) a.
TEST(MultibodyZmp, MatchesTheClosedFormsOfRigidMotions) {
  const auto m = model::loadRobot(test::robotProfile());
  model::RobotData d(*m);
  const Eigen::VectorXd q0 = m->halfSittingAt(0.3, -0.2, 0.4);
  model::forwardKinematics(*m, d, q0);
  const Eigen::Vector3d com = model::centerOfMass(*m, d);
  const double dt = 0.005, a = 1.5;
  const std::vector<Eigen::VectorXd> still(5, q0);
  const auto zs = multibodyZmp(*m, still, dt);
  EXPECT_LT((zs[2] - com.head<2>()).norm(), 1e-12);
  std::vector<Eigen::VectorXd> moving;
  for (int k = 0; k < 7; ++k) {
    Eigen::VectorXd q = q0;
    q[0] += 0.5 * a * (k * dt) * (k * dt);
    moving.push_back(q);
  }
  const auto zm = multibodyZmp(*m, moving, dt);
  model::forwardKinematics(*m, d, moving[3]);
  const Eigen::Vector3d c3 = model::centerOfMass(*m, d);
  EXPECT_NEAR(zm[3].x(), c3.x() - c3.z() / 9.81 * a, 1e-6);
  EXPECT_NEAR(zm[3].y(), c3.y(), 1e-9);
}

TEST(MultibodyZmp, SupportPolygonMargins) {
  WalkSample s;
  s.feet[model::kLeft] = {model::kLeft, 0, 0.1, 0, 0};
  s.feet[model::kRight] = {model::kRight, 0, -0.1, 0, 0};
  const Eigen::Vector2d sole(0.24, 0.14);
  s.support = Support::kDouble;
  const auto both = supportPolygon(s, sole);
  EXPECT_EQ(both.size(), 4u);  // the hull of two aligned rectangles
  EXPECT_NEAR(polygonMargin(both, {0, 0}), 0.12, 1e-12);
  EXPECT_NEAR(polygonMargin(both, {0, 0.17}), 0, 1e-12);
  s.support = Support::kLeft;
  const auto left = supportPolygon(s, sole);
  EXPECT_NEAR(polygonMargin(left, {0, 0.1}), 0.07, 1e-12);
  EXPECT_NEAR(polygonMargin(left, {0, 0}), -0.03, 1e-12);  // between the feet: outside
}

TEST(WalkInPlace, ComStaysWithinEpsilonAndZmpInsideTheSupport) {
  for (double eps : {0.002, 0.01, 0.03}) {
    WalkInPlaceParameters p;
    p.epsilon = eps;
    const WalkInPlace w = walkInPlace(p);
    EXPECT_LE(w.max_abs_y, eps + 1e-12) << eps;
    EXPECT_GT(w.min_margin, 0) << eps;
    EXPECT_GT(w.single_support_share, 0.05) << eps;  // the feet do leave the floor
    EXPECT_NEAR(w.w, w.w0 * std::sqrt(p.L / eps - 1), 1e-12);
    // In steady state (after the transient) the ZMP swings out to the feet centres.
    double zmax = 0;
    for (size_t i = 0; i < w.t.size(); ++i)
      if (w.t[i] > w.T) zmax = std::max(zmax, std::abs(w.zmp[i]));
    EXPECT_NEAR(zmax, p.L, 0.01 * p.L) << eps;
  }
  EXPECT_THROW(walkInPlace({0.2}), std::invalid_argument);  // epsilon beyond the feet
}

TEST(WalkInPlace, PreviewComAmplitudeFallsWithStepFrequency) {
  const WalkInPlaceParameters p;
  double last = 1;
  for (double f : {0.8, 1.2, 2.0, 3.0}) {
    const double a = previewComAmplitude(f, p);
    EXPECT_LT(a, last) << f;
    EXPECT_LT(a, p.L);
    last = a;
  }
}

}  // namespace
}  // namespace glissade::walk
