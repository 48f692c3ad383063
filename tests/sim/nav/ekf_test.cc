#include "sim/nav/ekf.h"

#include <gtest/gtest.h>
#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <cmath>
#include <limits>
#include <numbers>

#include "base/random.h"

namespace faultbench::sim::nav {
namespace {

constexpr int kYaw = 2;
using std::numbers::pi;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

// Values typical of the Jackal's diff_drive_controller and IMU.
constexpr double kVarV = 1e-3;     // (m/s)^2
constexpr double kVarWz = 0.03;    // (rad/s)^2
constexpr double kVarYaw = 1e-4;   // rad^2
constexpr double kVarGyro = 1e-4;  // (rad/s)^2

// A configuration for a robot already moving when the filter starts: its velocity is unknown.
EkfConfig moving_start_config() {
  EkfConfig config;
  config.initial_covariance.vx = 1.0;
  config.initial_covariance.vy = 1.0;
  config.initial_covariance.wz = 1.0;
  return config;
}

bool states_equal(const EkfState& a, const EkfState& b) {
  return a.stamp == b.stamp && a.X_OB.x == b.X_OB.x && a.X_OB.y == b.X_OB.y &&
         a.X_OB.yaw == b.X_OB.yaw && a.vx == b.vx && a.vy == b.vy && a.wz == b.wz &&
         a.covariance == b.covariance;
}

TEST(Ekf, ConstantForwardTwistIntegratesToVelocityTimesTime) {
  Ekf ekf(moving_start_config(), 0.0);
  constexpr double kV = 0.5;  // m/s
  for (int i = 0; i <= 500; ++i) {
    ASSERT_TRUE(ekf.update_wheel_twist(0.02 * i, kV, 0.0, 0.0, 1e-4, 1e-4, 1e-4));
  }
  const EkfState& s = ekf.state();
  EXPECT_DOUBLE_EQ(s.stamp, 10.0);
  EXPECT_NEAR(s.X_OB.x, kV * 10.0, 1e-4);
  EXPECT_NEAR(s.X_OB.y, 0.0, 1e-12);
  EXPECT_NEAR(s.X_OB.yaw, 0.0, 1e-12);
  EXPECT_NEAR(s.vx, kV, 1e-6);
}

TEST(Ekf, BodyTwistIsRotatedIntoOdomByTheHeading) {
  // At heading h a constant body twist (vx, vy) moves the robot by R(h) (vx, vy) t.
  constexpr double kHeading = 0.6, kVx = 0.3, kVy = 0.2, kT = 10.0;
  Ekf ekf(moving_start_config(), 0.0, {1.0, -1.0, kHeading});
  for (int i = 0; i <= 500; ++i) {
    ASSERT_TRUE(ekf.update_wheel_twist(0.02 * i, kVx, kVy, 0.0, 1e-4, 1e-4, 1e-4));
  }
  const double c = std::cos(kHeading), s = std::sin(kHeading);
  EXPECT_NEAR(ekf.state().X_OB.x, 1.0 + (c * kVx - s * kVy) * kT, 1e-4);
  EXPECT_NEAR(ekf.state().X_OB.y, -1.0 + (s * kVx + c * kVy) * kT, 1e-4);
  EXPECT_NEAR(ekf.state().X_OB.yaw, kHeading, 1e-12);
}

TEST(Ekf, YawUncertaintySpreadsIntoLateralPositionAsVelocityTimesTime) {
  // With no process noise, a known speed v and an uncertain constant heading (variance p), the
  // linearised lateral variance after T seconds is (v T)^2 p: a check of the Jacobian.
  EkfConfig config;
  config.process_noise = {0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
  config.initial_covariance = {0.0, 0.0, 0.01, 1.0, 0.0, 0.0};
  Ekf ekf(config, 0.0);
  ASSERT_TRUE(ekf.update_wheel_twist(0.0, 0.8, 0.0, 0.0, 0.0, 0.0, 0.0));
  ekf.predict_to(5.0);
  const auto& P = ekf.state().covariance;
  // The 1e-9 floor on the measured speed's variance adds T^2 * ~1e-9 to x only.
  EXPECT_NEAR(P(1, 1), std::pow(0.8 * 5.0, 2) * 0.01, 1e-9);
  EXPECT_NEAR(P(1, kYaw), 0.8 * 5.0 * 0.01, 1e-9);
  EXPECT_NEAR(P(0, 0), 25.0 * 1e-9, 1e-10);
}

TEST(Ekf, YawVarianceGrowsWithoutBoundOnWheelTwistAlone) {
  // Measuring wz says nothing about the heading's own random walk, so its variance is at least
  // process_noise.yaw * t: the signature of IMU loss.
  const EkfConfig config;
  Ekf ekf(config, 0.0);
  double previous = ekf.state().covariance(kYaw, kYaw);
  for (int i = 1; i <= 6000; ++i) {
    const double t = 0.02 * i;
    ASSERT_TRUE(ekf.update_wheel_twist(t, 0.5, 0.0, 0.2, kVarV, kVarV, kVarWz));
    const double var_yaw = ekf.state().covariance(kYaw, kYaw);
    ASSERT_GT(var_yaw, previous);
    ASSERT_GE(var_yaw, config.process_noise.yaw * t * (1.0 - 1e-9));
    previous = var_yaw;
  }
  EXPECT_GE(previous, 0.06 * 120.0 * (1.0 - 1e-9));
}

TEST(Ekf, YawVarianceStaysBoundedWithImuUpdates) {
  Ekf ekf(EkfConfig{}, 0.0);
  // The first message only fixes the IMU's heading offset.
  ASSERT_TRUE(ekf.update_imu(0.0, 0.0, 0.0, kVarYaw, kVarGyro));
  double at_60s = 0.0;
  for (int i = 1; i <= 6000; ++i) {
    const double t = 0.02 * i;
    ASSERT_TRUE(ekf.update_wheel_twist(t, 0.5, 0.0, 0.2, kVarV, kVarV, kVarWz));
    ASSERT_TRUE(ekf.update_imu(t, 0.2 * t, 0.2, kVarYaw, kVarGyro));
    const double var_yaw = ekf.state().covariance(kYaw, kYaw);
    // A scalar update leaves a variance below the measurement's own.
    ASSERT_LT(var_yaw, kVarYaw);
    if (i == 3000) at_60s = var_yaw;
  }
  // Steady state: no growth between 60 s and 120 s.
  EXPECT_NEAR(ekf.state().covariance(kYaw, kYaw), at_60s, 1e-9);
}

TEST(Ekf, YawMeasurementAcrossPiIsASmallInnovation) {
  // State at -pi + 0.01, measurement at pi - 0.01: the innovation is -0.02 rad, not 2 pi - 0.02.
  // With uncorrelated yaw variance p and measurement variance r the gain is p / (p + r).
  EkfConfig config;
  config.imu_yaw_relative = false;
  config.initial_covariance.yaw = 0.01;
  Ekf ekf(config, 3.0, {0.0, 0.0, -pi + 0.01});
  ASSERT_TRUE(ekf.update_imu(3.0, pi - 0.01, 0.0, 0.03, kVarGyro));
  const double expected = -pi + 0.01 - 0.25 * 0.02;
  EXPECT_NEAR(wrap_angle(ekf.state().X_OB.yaw - expected), 0.0, 1e-12);
  EXPECT_NEAR(ekf.state().covariance(kYaw, kYaw), 0.01 * 0.03 / 0.04, 1e-12);
}

TEST(Ekf, FirstImuYawDefinesTheOffsetAndLaterYawsAreRelative) {
  EkfConfig config;
  config.initial_covariance.yaw = 0.01;
  Ekf ekf(config, 0.0);
  // The IMU's heading zero is 1.2 rad away from odom's; the first message does not move the yaw.
  ASSERT_TRUE(ekf.update_imu(0.0, 1.2, 0.0, 0.01, kVarGyro));
  EXPECT_EQ(ekf.state().X_OB.yaw, 0.0);
  EXPECT_EQ(ekf.state().covariance(kYaw, kYaw), 0.01);
  // A later 1.3 rad is 0.1 rad in odom; equal variances split the difference.
  ASSERT_TRUE(ekf.update_imu(0.0, 1.3, 0.0, 0.01, kVarGyro));
  EXPECT_NEAR(ekf.state().X_OB.yaw, 0.05, 1e-12);
}

TEST(Ekf, RejectsNonFiniteAndOutOfOrderMeasurementsLeavingStateUnchanged) {
  Ekf ekf(EkfConfig{}, 0.0);
  ASSERT_TRUE(ekf.update_wheel_twist(1.0, 0.4, 0.0, 0.1, kVarV, kVarV, kVarWz));
  ASSERT_TRUE(ekf.update_imu(1.0, 0.3, 0.1, kVarYaw, kVarGyro));
  const EkfState before = ekf.state();

  EXPECT_FALSE(ekf.update_wheel_twist(1.5, kNaN, 0.0, 0.1, kVarV, kVarV, kVarWz));
  EXPECT_FALSE(ekf.update_wheel_twist(1.5, 0.4, 0.0, kInf, kVarV, kVarV, kVarWz));
  EXPECT_FALSE(ekf.update_wheel_twist(1.5, 0.4, 0.0, 0.1, kVarV, kNaN, kVarWz));
  EXPECT_FALSE(ekf.update_wheel_twist(1.5, 0.4, 0.0, 0.1, -kVarV, kVarV, kVarWz));
  EXPECT_FALSE(ekf.update_imu(1.5, kNaN, 0.1, kVarYaw, kVarGyro));
  EXPECT_FALSE(ekf.update_imu(1.5, 0.3, -kInf, kVarYaw, kVarGyro));
  EXPECT_FALSE(ekf.update_imu(kNaN, 0.3, 0.1, kVarYaw, kVarGyro));
  // Older than the state.
  EXPECT_FALSE(ekf.update_wheel_twist(0.99, 0.4, 0.0, 0.1, kVarV, kVarV, kVarWz));
  EXPECT_FALSE(ekf.update_imu(0.5, 0.3, 0.1, kVarYaw, kVarGyro));
  ekf.predict_to(0.5);
  ekf.predict_to(kNaN);

  EXPECT_EQ(ekf.rejected_measurements(), 9);
  EXPECT_TRUE(states_equal(ekf.state(), before));
}

TEST(Ekf, CovarianceStaysSymmetricPositiveDefiniteOverLongRandomSequence) {
  base::Rng rng(20260501);
  Ekf ekf(EkfConfig{}, 0.0);
  double t = 0.0;
  for (int i = 0; i < 20000; ++i) {
    // Every tenth measurement shares the previous stamp.
    if (i % 10 != 0) t += rng.uniform(0.0, 0.05);
    bool accepted = false;
    if (rng.uniform() < 0.6) {
      accepted = ekf.update_wheel_twist(t, rng.normal(0.5, 0.3), rng.normal(0.0, 0.05),
                                        rng.normal(0.0, 0.5), rng.uniform(1e-6, 0.5),
                                        rng.uniform(1e-6, 0.5), rng.uniform(1e-6, 0.5));
    } else {
      accepted = ekf.update_imu(t, rng.uniform(-pi, pi), rng.normal(0.0, 0.5),
                                rng.uniform(1e-6, 0.5), rng.uniform(1e-6, 0.5));
    }
    ASSERT_TRUE(accepted);
    const Eigen::Matrix<double, 6, 6>& P = ekf.state().covariance;
    ASSERT_TRUE(P == P.transpose()) << "step " << i;
    using Matrix6 = Eigen::Matrix<double, 6, 6>;
    ASSERT_EQ(Eigen::LLT<Matrix6>(P).info(), Eigen::Success) << "step " << i;
    const Eigen::SelfAdjointEigenSolver<Matrix6> eig(P);
    ASSERT_GT(eig.eigenvalues().minCoeff(), 0.0) << "step " << i;
  }
  EXPECT_EQ(ekf.rejected_measurements(), 0);
}

}  // namespace
}  // namespace faultbench::sim::nav
