#include "sim/nav/diff_drive.h"

#include <gtest/gtest.h>
#include <algorithm>
#include <cmath>
#include <limits>

namespace faultbench::sim::nav {
namespace {

constexpr double kPeriod = 0.02;  // s, the 50 Hz controller

TEST(DiffDriveController, ForwardCommandGivesEqualWheelSpeeds) {
  const DiffDriveConfig config;
  DiffDriveController controller(config);
  // 0.3 m/s is within one period's acceleration (20 m/s^2 * 0.02 s = 0.4 m/s).
  const auto wheels = controller.command(0.0, 0.3, 0.0);
  EXPECT_DOUBLE_EQ(wheels.left, 0.3 / 0.098);
  EXPECT_DOUBLE_EQ(wheels.right, 0.3 / 0.098);
}

TEST(DiffDriveController, TurnCommandGivesOppositeWheelSpeedsOnTheEffectiveTrack) {
  const DiffDriveConfig config;
  DiffDriveController controller(config);
  // 0.5 rad/s is exactly one period's angular acceleration (25 rad/s^2 * 0.02 s).
  const auto wheels = controller.command(0.0, 0.0, 0.5);
  const double expected = 0.5 * 0.37559 * 1.5 / (2.0 * 0.098);
  EXPECT_DOUBLE_EQ(wheels.right, expected);
  EXPECT_DOUBLE_EQ(wheels.left, -expected);
}

TEST(DiffDriveController, AccelerationThenVelocityLimitsShapeTheTwist) {
  const DiffDriveConfig config;
  DiffDriveController controller(config);
  for (int k = 0; k < 10; ++k) {
    controller.command(k * kPeriod, 3.0, -10.0);
    const double steps = k + 1;
    EXPECT_NEAR(controller.commanded_linear(), std::min(2.0, steps * 0.4), 1e-12);
    EXPECT_NEAR(controller.commanded_angular(), -std::min(4.0, steps * 0.5), 1e-12);
  }
}

TEST(DiffDriveController, StaleCmdVelBrakesAfterTheTimeout) {
  const DiffDriveConfig config;
  DiffDriveController controller(config);
  controller.set_cmd_vel(0.0, 0.2, 0.0);
  controller.command(0.0);
  controller.command(0.25);  // exactly the timeout: still fresh
  EXPECT_DOUBLE_EQ(controller.commanded_linear(), 0.2);
  const auto wheels = controller.command(0.26);
  EXPECT_EQ(controller.commanded_linear(), 0.0);
  EXPECT_EQ(wheels.left, 0.0);
  EXPECT_EQ(wheels.right, 0.0);
  // A fresh cmd_vel drives again.
  controller.command(0.28, 0.2, 0.0);
  EXPECT_DOUBLE_EQ(controller.commanded_linear(), 0.2);
}

TEST(DiffDriveController, NonFiniteCmdVelIsIgnoredAndCounted) {
  DiffDriveController controller(DiffDriveConfig{});
  controller.command(0.0, 0.2, 0.0);
  controller.command(0.02, std::numeric_limits<double>::quiet_NaN(), 0.0);
  controller.command(0.04, 0.1, std::numeric_limits<double>::infinity());
  EXPECT_EQ(controller.rejected_cmd_vel_count(), 2u);
  EXPECT_DOUBLE_EQ(controller.commanded_linear(), 0.2);
  EXPECT_EQ(controller.commanded_angular(), 0.0);
}

TEST(DiffDriveController, EqualWheelTravelIntegratesAStraightLineOfRadiusTimesAngle) {
  const DiffDriveConfig config;
  DiffDriveController controller(config);
  for (int k = 0; k <= 100; ++k) controller.update_odometry(k * kPeriod, 0.1 * k, 0.1 * k);
  const Pose2 X_OB = controller.X_OB();
  EXPECT_NEAR(X_OB.x, 0.098 * 10.0, 1e-12);
  EXPECT_EQ(X_OB.y, 0.0);
  EXPECT_EQ(X_OB.yaw, 0.0);
  EXPECT_NEAR(controller.linear_velocity(), 0.098 * 0.1 / kPeriod, 1e-9);
  EXPECT_EQ(controller.angular_velocity(), 0.0);
}

TEST(DiffDriveController, ConstantDifferentialIntegratesACircleOfClosedFormRadius) {
  const DiffDriveConfig config;
  DiffDriveController controller(config);
  const double left_step = 0.1, right_step = 0.2;  // rad of wheel per update
  const int steps = 200;
  for (int k = 0; k <= steps; ++k) {
    controller.update_odometry(k * kPeriod, left_step * k, right_step * k);
  }
  const double r = 0.098, track = 0.37559 * 1.5;
  // Turn radius of the base origin and total heading change, from the wheel arcs.
  const double radius = 0.5 * track * (right_step + left_step) / (right_step - left_step);
  const double heading = r * (right_step - left_step) * steps / track;
  const Pose2 X_OB = controller.X_OB();
  EXPECT_NEAR(X_OB.x, radius * std::sin(heading), 1e-9);
  EXPECT_NEAR(X_OB.y, radius * (1.0 - std::cos(heading)), 1e-9);
  EXPECT_NEAR(X_OB.yaw, wrap_angle(heading), 1e-9);
  EXPECT_NEAR(controller.angular_velocity(), r * (right_step - left_step) / track / kPeriod, 1e-9);
}

TEST(DiffDriveController, NonFiniteEncoderReadingIsIgnoredAndCounted) {
  DiffDriveController clean(DiffDriveConfig{});
  DiffDriveController faulty(DiffDriveConfig{});
  for (int k = 0; k <= 20; ++k) {
    clean.update_odometry(k * kPeriod, 0.1 * k, 0.1 * k);
    const double left = k == 10 ? std::numeric_limits<double>::quiet_NaN() : 0.1 * k;
    const double right = k == 11 ? std::numeric_limits<double>::infinity() : 0.1 * k;
    faulty.update_odometry(k * kPeriod, left, right);
  }
  EXPECT_EQ(faulty.rejected_encoder_count(), 2u);
  EXPECT_EQ(clean.rejected_encoder_count(), 0u);
  EXPECT_NEAR(faulty.X_OB().x, clean.X_OB().x, 1e-12);
  EXPECT_EQ(faulty.X_OB().y, 0.0);
}

TEST(DiffDriveController, FirstEncoderReadingIsTheReference) {
  DiffDriveController controller(DiffDriveConfig{});
  controller.update_odometry(0.0, 5.0, -3.0);
  controller.update_odometry(0.02, 5.5, -2.5);
  EXPECT_NEAR(controller.X_OB().x, 0.098 * 0.5, 1e-12);
}

}  // namespace
}  // namespace faultbench::sim::nav
