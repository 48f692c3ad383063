#include "scenarios/internal/navigation_loader.h"

#include "base/number_text.h"

namespace faultbench::scenarios::internal {

namespace {

using robots::ConfigNode;

constexpr double kMaxVariance = 1e6;  // m^2, rad^2, (m/s)^2, (rad/s)^2

void read_diagonal(const ConfigNode& n, const std::string& key, sim::nav::EkfStateDiagonal& d) {
  std::vector<double> v;
  n.read(key, v);
  if (v.empty()) return;
  if (v.size() != 6) n.fail_at(key, "expected 6 values: x, y, yaw, vx, vy, wz");
  // A variance beyond kMaxVariance is no information at all, and its products overflow the
  // filter's arithmetic into NaN; infinities and NaN are no variances.
  for (double x : v) {
    if (!(x >= 0.0 && x <= kMaxVariance))
      n.fail_at(key, "variances must lie in [0, " + base::fixed(kMaxVariance, 0) + "]");
  }
  d = {v[0], v[1], v[2], v[3], v[4], v[5]};
}

void read_ekf(const ConfigNode& n, sim::nav::EkfConfig& c) {
  read_diagonal(n, "process_noise", c.process_noise);
  read_diagonal(n, "initial_covariance", c.initial_covariance);
  n.read("imu_yaw_relative", c.imu_yaw_relative);
  n.read("max_prediction_step", c.max_prediction_step, 1e-4, 1.0);
  n.finish();
}

void read_localiser(const ConfigNode& n, sim::nav::ScanMatcherConfig& c) {
  n.read("max_iterations", c.max_iterations, 1, 1000);
  n.read("association_gate", c.association_gate, 0.001, 10.0);
  n.read("min_inliers", c.min_inliers, 3, 100000);
  n.read("point_stride", c.point_stride, 1, 1000);
  n.read("huber_threshold", c.huber_threshold, 1e-4, 10.0);
  n.read("max_correction_xy", c.max_correction_xy, 0.0, 100.0);
  n.read("max_correction_yaw", c.max_correction_yaw, 0.0, 10.0);
  n.read("correction_gain", c.correction_gain, 0.001, 1.0);
  n.finish();
}

void read_planner(const ConfigNode& n, sim::nav::PlannerConfig& c) {
  n.read("inflation_radius", c.inflation_radius, 0.0, 10.0);
  n.read("max_iterations", c.max_iterations, 1, 10000000);
  n.read("validity_resolution", c.validity_resolution, 1e-4, 1.0);
  n.read("extend_distance", c.extend_distance, 1e-3, 100.0);
  n.finish();
}

void read_controller(const ConfigNode& n, sim::nav::FollowerConfig& c) {
  n.read("max_linear", c.max_linear, 0.01, 2.0);
  n.read("max_angular", c.max_angular, 0.01, 4.0);
  n.read("lookahead", c.lookahead, 0.01, 10.0);
  n.read("rotate_in_place_above", c.rotate_in_place_above, 0.0, 3.2);
  n.read("rotate_in_place_below", c.rotate_in_place_below, 0.0, 3.2);
  // Turning in place starts above one heading error and stops below the other: the stop must
  // not lie above the start.
  if (c.rotate_in_place_below > c.rotate_in_place_above)
    n.fail_at("rotate_in_place_below", "must not exceed rotate_in_place_above (" +
                                           base::fixed(c.rotate_in_place_above, 3) + " rad)");
  n.read("linear_accel", c.linear_accel, 0.01, 20.0);
  n.read("angular_accel", c.angular_accel, 0.01, 25.0);
  n.read("goal_tolerance", c.goal_tolerance, 0.001, 10.0);
  n.finish();
}

void read_goals(const ConfigNode& n, sim::nav::GoalManagerConfig& c) {
  n.read("goal_tolerance", c.goal_tolerance, 0.001, 10.0);
  n.read("progress_timeout", c.progress_timeout, 0.1, 3600.0);
  n.read("progress_distance", c.progress_distance, 0.0, 10.0);
  n.read("retry_delay", c.retry_delay, 0.0, 3600.0);
  n.finish();
}

void read_velocity_controller(const ConfigNode& n, sim::nav::DiffDriveConfig& c) {
  n.read("wheel_separation", c.wheel_separation, 0.01, 10.0);
  n.read("wheel_separation_multiplier", c.wheel_separation_multiplier, 0.1, 10.0);
  n.read("wheel_radius", c.wheel_radius, 0.001, 10.0);
  n.read("wheel_radius_multiplier", c.wheel_radius_multiplier, 0.1, 10.0);
  n.read("cmd_vel_timeout", c.cmd_vel_timeout, 0.001, 60.0);
  n.read("max_linear_velocity", c.max_linear_velocity, 0.01, 100.0);
  n.read("max_linear_acceleration", c.max_linear_acceleration, 0.01, 1000.0);
  n.read("max_angular_velocity", c.max_angular_velocity, 0.01, 100.0);
  n.read("max_angular_acceleration", c.max_angular_acceleration, 0.01, 1000.0);
  n.read("velocity_rolling_window_size", c.velocity_rolling_window_size, 1, 1000);
  n.finish();
}

}  // namespace

void read_navigation(const ConfigNode& n, sim::nav::NavigationConfig& c) {
  n.read("ekf_rate", c.ekf_rate, 0.1, 1000.0);
  n.read("controller_rate", c.controller_rate, 0.1, 1000.0);
  n.read("drive_rate", c.drive_rate, 0.1, 1000.0);
  n.read("status_rate", c.status_rate, 0.1, 1000.0);
  n.read("diagnostics_rate", c.diagnostics_rate, 0.01, 1000.0);
  n.read("stale_after", c.stale_after, 0.001, 3600.0);
  n.read("wheel_vx_variance", c.wheel_vx_variance, 1e-12, 1e6);
  n.read("wheel_vy_variance", c.wheel_vy_variance, 1e-12, 1e6);
  n.read("wheel_wz_variance", c.wheel_wz_variance, 1e-12, 1e6);
  if (auto s = n.optional_child("ekf")) read_ekf(*s, c.ekf);
  if (auto s = n.optional_child("localiser")) read_localiser(*s, c.localiser);
  if (auto s = n.optional_child("planner")) read_planner(*s, c.planner);
  if (auto s = n.optional_child("controller")) read_controller(*s, c.controller);
  if (auto s = n.optional_child("goals")) read_goals(*s, c.goals);
  if (auto s = n.optional_child("velocity_controller"))
    read_velocity_controller(*s, c.velocity_controller);
  n.finish();
}

}  // namespace faultbench::scenarios::internal
