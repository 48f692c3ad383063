#include "sim/nav/path_follower.h"

#include <gtest/gtest.h>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

namespace faultbench::sim::nav {
namespace {

constexpr double kDt = 0.02;  // s, the 50 Hz control loop

// An ideal unicycle, integrated exactly along the arc, independent of the follower.
Pose2 drive(const Pose2& X_MB, const VelocityCommand& command, double dt) {
  const double turn = command.angular_z * dt;
  if (turn == 0.0) {
    return {X_MB.x + command.linear_x * dt * std::cos(X_MB.yaw),
            X_MB.y + command.linear_x * dt * std::sin(X_MB.yaw), X_MB.yaw};
  }
  const double r = command.linear_x / command.angular_z;
  return {X_MB.x + r * (std::sin(X_MB.yaw + turn) - std::sin(X_MB.yaw)),
          X_MB.y - r * (std::cos(X_MB.yaw + turn) - std::cos(X_MB.yaw)),
          wrap_angle(X_MB.yaw + turn)};
}

// m, from (x, y) to the nearest point of the polyline.
double distance_to_polyline(const std::vector<Pose2>& path, double x, double y) {
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    const double dx = path[i + 1].x - path[i].x, dy = path[i + 1].y - path[i].y;
    const double t =
        std::clamp(((x - path[i].x) * dx + (y - path[i].y) * dy) / (dx * dx + dy * dy), 0.0, 1.0);
    best = std::min(best, std::hypot(path[i].x + t * dx - x, path[i].y + t * dy - y));
  }
  return best;
}

struct Drive {
  Pose2 X_MB;                             // where the robot came to rest
  std::vector<VelocityCommand> commands;  // every command, in order
  double max_deviation = 0.0;             // m, furthest from the path
  bool reached = false;                   // goal_reached() was true at some step
  bool stopped = false;                   // came to rest after reaching the goal
};

// Drives the unicycle with the follower until it rests after the goal, or max_time (s) passes.
Drive drive_along(const std::vector<Pose2>& path, Pose2 X_MB, const FollowerConfig& config,
                  double max_time) {
  PathFollower follower(config);
  follower.set_path(path);
  Drive out;
  for (int step = 0; step * kDt < max_time; ++step) {
    const VelocityCommand command = follower.compute(X_MB, kDt);
    out.commands.push_back(command);
    X_MB = drive(X_MB, command, kDt);
    out.max_deviation = std::max(out.max_deviation, distance_to_polyline(path, X_MB.x, X_MB.y));
    out.reached = out.reached || follower.goal_reached(X_MB);
    if (out.reached && command.linear_x == 0.0 && command.angular_z == 0.0) {
      out.stopped = true;
      break;
    }
  }
  out.X_MB = X_MB;
  return out;
}

// Speed and acceleration limits over a command sequence, with rounding slack only.
void expect_within_limits(const std::vector<VelocityCommand>& commands,
                          const FollowerConfig& config) {
  VelocityCommand previous;
  for (const VelocityCommand& c : commands) {
    EXPECT_GE(c.linear_x, 0.0);
    EXPECT_LE(c.linear_x, config.max_linear);
    EXPECT_LE(std::abs(c.angular_z), config.max_angular);
    EXPECT_LE(std::abs(c.linear_x - previous.linear_x), config.linear_accel * kDt + 1e-12);
    EXPECT_LE(std::abs(c.angular_z - previous.angular_z), config.angular_accel * kDt + 1e-12);
    previous = c;
  }
}

TEST(PathFollower, DrivesAStraightPathToRestWithinTolerance) {
  const FollowerConfig config;
  const std::vector<Pose2> path = {{0.0, 0.0, 0.0}, {2.0, 0.0, 0.0}};
  const Drive run = drive_along(path, {0.0, 0.0, 0.0}, config, 30.0);
  ASSERT_TRUE(run.stopped);
  EXPECT_LE(std::hypot(run.X_MB.x - 2.0, run.X_MB.y), config.goal_tolerance);
  EXPECT_EQ(run.X_MB.y, 0.0);
  expect_within_limits(run.commands, config);
  double top_speed = 0.0;
  for (const VelocityCommand& c : run.commands) top_speed = std::max(top_speed, c.linear_x);
  EXPECT_EQ(top_speed, config.max_linear);
}

TEST(PathFollower, DrivesAnLShapedPathThroughTheCornerToRest) {
  const FollowerConfig config;
  const std::vector<Pose2> path = {
      {0.0, 0.0, 0.0}, {1.6, 0.0, std::numbers::pi / 2}, {1.6, 1.6, std::numbers::pi / 2}};
  const Drive run = drive_along(path, {0.0, 0.0, 0.0}, config, 60.0);
  ASSERT_TRUE(run.stopped);
  EXPECT_LE(std::hypot(run.X_MB.x - 1.6, run.X_MB.y - 1.6), config.goal_tolerance);
  // Pure pursuit cuts the corner, but never by more than its lookahead.
  EXPECT_LT(run.max_deviation, config.lookahead);
  expect_within_limits(run.commands, config);
}

TEST(PathFollower, NinetyDegreeHeadingErrorTurnsInPlace) {
  const FollowerConfig config;
  PathFollower follower(config);
  follower.set_path({{0.0, 0.0, std::numbers::pi / 2}, {0.0, 2.0, std::numbers::pi / 2}});
  Pose2 X_MB{0.0, 0.0, 0.0};
  const VelocityCommand first = follower.compute(X_MB, kDt);
  EXPECT_TRUE(follower.rotating_in_place());
  EXPECT_EQ(first.linear_x, 0.0);
  // Counter-clockwise towards +y, at the first step the angular acceleration allows.
  EXPECT_DOUBLE_EQ(first.angular_z, config.angular_accel * kDt);
  X_MB = drive(X_MB, first, kDt);
  int steps = 1;
  while (follower.rotating_in_place() && steps < 1000) {
    const VelocityCommand c = follower.compute(X_MB, kDt);
    if (!follower.rotating_in_place()) break;
    EXPECT_EQ(c.linear_x, 0.0);
    EXPECT_GT(c.angular_z, 0.0);
    X_MB = drive(X_MB, c, kDt);
    ++steps;
  }
  EXPECT_FALSE(follower.rotating_in_place());
  EXPECT_EQ(X_MB.x, 0.0);
  EXPECT_EQ(X_MB.y, 0.0);
  EXPECT_LT(std::abs(X_MB.yaw - std::numbers::pi / 2), config.rotate_in_place_below);
}

TEST(PathFollower, AccelerationLimitsHoldAcrossAPathReversal) {
  const FollowerConfig config;
  PathFollower follower(config);
  follower.set_path({{0.0, 0.0, 0.0}, {3.0, 0.0, 0.0}});
  Pose2 X_MB{0.0, 0.0, 0.0};
  std::vector<VelocityCommand> commands;
  for (int step = 0; step < 600; ++step) {
    // At full speed, the goal jumps behind the robot.
    if (step == 150) follower.set_path({{X_MB.x, X_MB.y, std::numbers::pi}, {-1.0, 0.5, 0.0}});
    commands.push_back(follower.compute(X_MB, kDt));
    X_MB = drive(X_MB, commands.back(), kDt);
  }
  EXPECT_EQ(commands[149].linear_x, config.max_linear);
  expect_within_limits(commands, config);
}

TEST(PathFollower, ReachesTheGoalAtSpeedSoTheNextPathContinuesTheDrive) {
  const FollowerConfig config;
  PathFollower follower(config);
  follower.set_path({{0.0, 0.0, 0.0}, {1.5, 0.0, 0.0}});
  Pose2 X_MB{0.0, 0.0, 0.0};
  VelocityCommand c;
  while (!follower.goal_reached(X_MB)) {
    c = follower.compute(X_MB, kDt);
    X_MB = drive(X_MB, c, kDt);
  }
  // The last command was set at most 0.01 m (one step) outside the tolerance circle, where
  // stopping at the goal still allows -a dt / 2 + sqrt((a dt / 2)^2 + 2 a 0.1) = 0.437 m/s.
  EXPECT_GT(c.linear_x, 0.42);
  follower.set_path({{X_MB.x, X_MB.y, 0.0}, {3.0, 0.0, 0.0}});
  const VelocityCommand next = follower.compute(X_MB, kDt);
  EXPECT_GT(next.linear_x, c.linear_x);
}

TEST(PathFollower, WithoutAPathItBrakesToRest) {
  const FollowerConfig config;
  PathFollower follower(config);
  follower.set_path({{0.0, 0.0, 0.0}, {3.0, 0.0, 0.0}});
  Pose2 X_MB{0.0, 0.0, 0.0};
  for (int step = 0; step < 50; ++step) X_MB = drive(X_MB, follower.compute(X_MB, kDt), kDt);
  const double v = follower.last_command().linear_x;
  follower.set_path({});
  const VelocityCommand c = follower.compute(X_MB, kDt);
  EXPECT_DOUBLE_EQ(c.linear_x, std::max(0.0, v - config.linear_accel * kDt));
  EXPECT_EQ(follower.distance_to_goal(X_MB), std::numeric_limits<double>::infinity());
}

}  // namespace
}  // namespace faultbench::sim::nav

namespace faultbench::sim::nav {
namespace {

TEST(PathFollowerSpeedScale, HalfScaleHalvesTheTopSpeedAndTurnRate) {
  FollowerConfig config;
  const std::vector<Pose2> path = {{0.0, 0.0, 0.0}, {3.0, 0.0, 0.0}};
  PathFollower follower(config);
  follower.set_path(path);
  follower.set_speed_scale(0.5);
  Pose2 X_MB{0.0, 0.0, 0.0};
  double top_speed = 0.0;
  for (int step = 0; step < 800; ++step) {  // 16 s: 3 m at 0.25 m/s takes 12 s
    const VelocityCommand c = follower.compute(X_MB, kDt);
    EXPECT_LE(std::abs(c.angular_z), 0.5 * config.max_angular);
    top_speed = std::max(top_speed, c.linear_x);
    X_MB = drive(X_MB, c, kDt);
  }
  EXPECT_EQ(top_speed, 0.5 * config.max_linear);
  // Slower, but it still gets there.
  EXPECT_TRUE(follower.goal_reached(X_MB));
}

TEST(PathFollowerSpeedScale, ScaleOneDrivesExactlyAsTheUnscaledFollower) {
  const FollowerConfig config;
  const std::vector<Pose2> path = {
      {0.0, 0.0, 0.0}, {1.6, 0.0, std::numbers::pi / 2}, {1.6, 1.6, std::numbers::pi / 2}};
  PathFollower plain(config), restored(config);
  plain.set_path(path);
  restored.set_path(path);
  restored.set_speed_scale(0.3);
  restored.set_speed_scale(1.0);
  Pose2 a{0.0, 0.0, 0.0}, b = a;
  for (int step = 0; step < 500; ++step) {
    const VelocityCommand ca = plain.compute(a, kDt), cb = restored.compute(b, kDt);
    ASSERT_EQ(ca.linear_x, cb.linear_x) << step;
    ASSERT_EQ(ca.angular_z, cb.angular_z) << step;
    a = drive(a, ca, kDt);
    b = drive(b, cb, kDt);
  }
}

TEST(PathFollowerHalt, ForgetsThePathAndStartsAgainFromRest) {
  const FollowerConfig config;
  PathFollower follower(config);
  follower.set_path({{0.0, 0.0, 0.0}, {3.0, 0.0, 0.0}});
  Pose2 X_MB{0.0, 0.0, 0.0};
  for (int step = 0; step < 100; ++step) X_MB = drive(X_MB, follower.compute(X_MB, kDt), kDt);
  ASSERT_EQ(follower.last_command().linear_x, config.max_linear);
  follower.halt();
  EXPECT_EQ(follower.last_command().linear_x, 0.0);
  EXPECT_TRUE(std::isinf(follower.distance_to_goal(X_MB)));
  // Without a path it stays at rest; with one it accelerates from zero.
  EXPECT_EQ(follower.compute(X_MB, kDt).linear_x, 0.0);
  follower.set_path({X_MB, {3.0, 0.0, 0.0}});
  EXPECT_DOUBLE_EQ(follower.compute(X_MB, kDt).linear_x, config.linear_accel * kDt);
}

}  // namespace
}  // namespace faultbench::sim::nav
