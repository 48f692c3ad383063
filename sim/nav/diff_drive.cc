#include "sim/nav/diff_drive.h"

#include <algorithm>
#include <cmath>

#include "base/check.h"

namespace faultbench::sim::nav {
namespace {

// Below this heading change (rad) the exact arc formula divides by nearly zero; use RK2 instead.
constexpr double kExactIntegrationMinAngle = 1e-6;
// s: shorter odometry intervals give no usable speed estimate (diff_drive_controller's bound).
constexpr double kMinVelocityInterval = 0.0001;

// As diff_drive_controller's SpeedLimiter: acceleration first, then velocity.
double limit_speed(double target, double previous, double max_acceleration, double period,
                   double max_velocity) {
  const double max_step = max_acceleration * period;
  const double stepped = std::clamp(target, previous - max_step, previous + max_step);
  return std::clamp(stepped, -max_velocity, max_velocity);
}

double mean(const std::vector<double>& values) {
  double sum = 0.0;
  for (double v : values) sum += v;
  return values.empty() ? 0.0 : sum / static_cast<double>(values.size());
}

}  // namespace

DiffDriveController::DiffDriveController(const DiffDriveConfig& config) : config_(config) {
  FB_CHECK(separation() > 0.0 && radius() > 0.0);
  FB_CHECK(config_.cmd_vel_timeout >= 0.0 && config_.control_period > 0.0);
  FB_CHECK(config_.max_linear_velocity >= 0.0 && config_.max_linear_acceleration >= 0.0);
  FB_CHECK(config_.max_angular_velocity >= 0.0 && config_.max_angular_acceleration >= 0.0);
  FB_CHECK(config_.velocity_rolling_window_size > 0);
  linear_samples_.reserve(static_cast<std::size_t>(config_.velocity_rolling_window_size));
  angular_samples_.reserve(static_cast<std::size_t>(config_.velocity_rolling_window_size));
}

double DiffDriveController::separation() const {
  return config_.wheel_separation * config_.wheel_separation_multiplier;
}

double DiffDriveController::radius() const {
  return config_.wheel_radius * config_.wheel_radius_multiplier;
}

void DiffDriveController::set_cmd_vel(double stamp, double linear_x, double angular_z) {
  if (!std::isfinite(stamp) || !std::isfinite(linear_x) || !std::isfinite(angular_z)) {
    ++rejected_cmd_vel_;
    return;
  }
  cmd_stamp_ = stamp;
  cmd_linear_ = linear_x;
  cmd_angular_ = angular_z;
  has_cmd_ = true;
}

DiffDriveController::WheelCommand DiffDriveController::command(double stamp) {
  FB_CHECK(std::isfinite(stamp));
  FB_CHECK(!has_commanded_ || stamp >= last_command_stamp_);
  const double period = has_commanded_ ? stamp - last_command_stamp_ : config_.control_period;

  double v = cmd_linear_, w = cmd_angular_;
  if (!has_cmd_ || stamp - cmd_stamp_ > config_.cmd_vel_timeout) {
    v = 0.0;
    w = 0.0;
  }
  v = limit_speed(v, last_linear_, config_.max_linear_acceleration, period,
                  config_.max_linear_velocity);
  w = limit_speed(w, last_angular_, config_.max_angular_acceleration, period,
                  config_.max_angular_velocity);

  last_linear_ = v;
  last_angular_ = w;
  last_command_stamp_ = stamp;
  has_commanded_ = true;
  const double half_track = 0.5 * separation();
  return {(v - w * half_track) / radius(), (v + w * half_track) / radius()};
}

DiffDriveController::WheelCommand DiffDriveController::command(double stamp, double linear_x,
                                                               double angular_z) {
  set_cmd_vel(stamp, linear_x, angular_z);
  return command(stamp);
}

void DiffDriveController::update_odometry(double stamp, double left_travel_rad,
                                          double right_travel_rad) {
  if (!std::isfinite(stamp) || !std::isfinite(left_travel_rad) ||
      !std::isfinite(right_travel_rad)) {
    ++rejected_encoder_;
    return;
  }
  const double left = left_travel_rad * radius(), right = right_travel_rad * radius();
  if (!has_reference_) {
    left_old_ = left;
    right_old_ = right;
    odom_stamp_ = stamp;
    has_reference_ = true;
    return;
  }
  const double d_left = left - left_old_, d_right = right - right_old_;
  left_old_ = left;
  right_old_ = right;

  const double linear = 0.5 * (d_right + d_left);            // m along the arc
  const double angular = (d_right - d_left) / separation();  // rad of heading change
  if (std::abs(angular) < kExactIntegrationMinAngle) {
    // Runge-Kutta 2: move along the mid-step heading.
    const double direction = heading_ + 0.5 * angular;
    x_ += linear * std::cos(direction);
    y_ += linear * std::sin(direction);
    heading_ += angular;
  } else {
    // Exact: a circular arc of radius linear / angular.
    const double heading_old = heading_;
    const double r = linear / angular;
    heading_ += angular;
    x_ += r * (std::sin(heading_) - std::sin(heading_old));
    y_ -= r * (std::cos(heading_) - std::cos(heading_old));
  }

  const double dt = stamp - odom_stamp_;
  if (dt < kMinVelocityInterval) return;
  odom_stamp_ = stamp;
  const auto window = static_cast<std::size_t>(config_.velocity_rolling_window_size);
  if (linear_samples_.size() < window) {
    linear_samples_.push_back(linear / dt);
    angular_samples_.push_back(angular / dt);
  } else {
    linear_samples_[next_sample_] = linear / dt;
    angular_samples_[next_sample_] = angular / dt;
  }
  next_sample_ = (next_sample_ + 1) % window;
  linear_velocity_ = mean(linear_samples_);
  angular_velocity_ = mean(angular_samples_);
}

Pose2 DiffDriveController::X_OB() const { return {x_, y_, wrap_angle(heading_)}; }

}  // namespace faultbench::sim::nav
