#include "core/model/configuration.h"

#include <gtest/gtest.h>

#include "core/model/lie.h"
#include "core/model/robot_loader.h"
#include "test_util.h"

namespace glissade::model {
namespace {

TEST(Configuration, DifferenceInvertsIntegrate) {
  const RobotModelPtr m = loadRobot(test::robotProfile());
  std::mt19937_64 rng(7);
  std::normal_distribution<double> n(0, 0.8);
  for (int t = 0; t < 50; ++t) {
    const Eigen::VectorXd q =
        randomConfiguration(*m, rng, Eigen::Vector3d::Constant(-2), Eigen::Vector3d::Constant(2));
    Eigen::VectorXd v(m->nv);
    for (int i = 0; i < m->nv; ++i) v[i] = n(rng);
    if (v.segment<3>(3).norm() > 3.0) continue;  // log is unique below pi
    const Eigen::VectorXd q1 = integrate(*m, q, v);
    EXPECT_LT((difference(*m, q, q1) - v).norm(), 1e-9);
    EXPECT_NEAR(q1.segment<4>(3).norm(), 1.0, 1e-12);
  }
}

TEST(Configuration, IntegrateInvertsDifference) {
  const RobotModelPtr m = loadRobot(test::robotProfile());
  std::mt19937_64 rng(8);
  for (int t = 0; t < 50; ++t) {
    const auto lo = Eigen::Vector3d::Constant(-2), hi = Eigen::Vector3d::Constant(2);
    const Eigen::VectorXd q0 = randomConfiguration(*m, rng, lo, hi);
    const Eigen::VectorXd q1 = randomConfiguration(*m, rng, lo, hi);
    const Eigen::VectorXd back = integrate(*m, q0, difference(*m, q0, q1));
    EXPECT_LT((back.head<3>() - q1.head<3>()).norm(), 1e-9);
    // q and -q are the same rotation.
    EXPECT_NEAR(std::abs(back.segment<4>(3).dot(q1.segment<4>(3))), 1.0, 1e-9);
    EXPECT_LT((back.tail(m->nq - 7) - q1.tail(m->nq - 7)).norm(), 1e-12);
    EXPECT_NEAR(distance(*m, q0, q1), difference(*m, q0, q1).norm(), 1e-12);
  }
}

TEST(Configuration, InterpolateHitsEndpointsAndMidpointIsEquidistant) {
  const RobotModelPtr m = loadRobot(test::robotProfile());
  std::mt19937_64 rng(9);
  const auto lo = Eigen::Vector3d::Constant(-1), hi = Eigen::Vector3d::Constant(1);
  const Eigen::VectorXd a = randomConfiguration(*m, rng, lo, hi);
  const Eigen::VectorXd b = randomConfiguration(*m, rng, lo, hi);
  EXPECT_LT(distance(*m, interpolate(*m, a, b, 0), a), 1e-9);
  EXPECT_LT(distance(*m, interpolate(*m, a, b, 1), b), 1e-9);
  const Eigen::VectorXd mid = interpolate(*m, a, b, 0.5);
  EXPECT_NEAR(distance(*m, a, mid), distance(*m, mid, b), 1e-8);
}

TEST(Configuration, RandomConfigurationsRespectLimits) {
  const RobotModelPtr m = loadRobot(test::robotProfile());
  std::mt19937_64 rng(10);
  for (int t = 0; t < 200; ++t) {
    const Eigen::VectorXd q =
        randomConfiguration(*m, rng, Eigen::Vector3d(-1, -2, 0), Eigen::Vector3d(1, 2, 1));
    EXPECT_TRUE(withinLimits(*m, q));
    EXPECT_NEAR(q.segment<4>(3).norm(), 1.0, 1e-12);
    EXPECT_GE(q[1], -2);
    EXPECT_LE(q[2], 1);
  }
}

TEST(Configuration, SameSeedSameSamples) {
  const RobotModelPtr m = loadRobot(test::robotProfile());
  std::mt19937_64 a(42), b(42);
  const auto lo = Eigen::Vector3d::Zero(), hi = Eigen::Vector3d::Ones();
  EXPECT_EQ(randomConfiguration(*m, a, lo, hi), randomConfiguration(*m, b, lo, hi));
}

}  // namespace
}  // namespace glissade::model

namespace glissade::model {
namespace {

TEST(Rotation, RpyRoundTripsAndMatchesUrdfConvention) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int i = 0; i < 100; ++i) {
    const Eigen::Vector3d rpy(M_PI * u(rng), 0.5 * M_PI * 0.999 * u(rng), M_PI * u(rng));
    EXPECT_LT((toRpy(fromRpy(rpy)) - rpy).norm(), 1e-9) << rpy.transpose();
  }
  // Yaw alone turns x toward y; roll alone turns y toward z.
  EXPECT_LT(
      (fromRpy({0, 0, M_PI / 2}) * Eigen::Vector3d::UnitX() - Eigen::Vector3d::UnitY()).norm(),
      1e-12);
  EXPECT_LT(
      (fromRpy({M_PI / 2, 0, 0}) * Eigen::Vector3d::UnitY() - Eigen::Vector3d::UnitZ()).norm(),
      1e-12);
}

}  // namespace
}  // namespace glissade::model
