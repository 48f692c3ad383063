#pragma once
// The robot's onboard navigation software settings: each component's tuning and the rates at
// which the stack runs (Jackal defaults: move_base controller 20 Hz, EKF and velocity
// controller 50 Hz, actionlib status 5 Hz).

#include "sim/nav/diff_drive.h"
#include "sim/nav/ekf.h"
#include "sim/nav/global_planner.h"
#include "sim/nav/goal_manager.h"
#include "sim/nav/path_follower.h"
#include "sim/nav/scan_matcher.h"

namespace faultbench::sim::nav {

struct NavigationConfig {
  EkfConfig ekf;
  ScanMatcherConfig localiser;
  PlannerConfig planner;
  FollowerConfig controller;
  GoalManagerConfig goals;
  DiffDriveConfig velocity_controller;
  double ekf_rate = 50.0;         // Hz, odometry/filtered
  double controller_rate = 20.0;  // Hz, cmd_vel
  double drive_rate = 50.0;       // Hz, cmd_drive
  double status_rate = 5.0;       // Hz, move_base/status
  double diagnostics_rate = 1.0;  // Hz, diagnostics
  // Wheel-odometry twist variances fused by the EKF (the Jackal's twist_covariance_diagonal).
  double wheel_vx_variance = 0.001;  // (m/s)^2
  double wheel_vy_variance = 0.001;  // (m/s)^2, the non-holonomic vy = 0
  double wheel_wz_variance = 0.03;   // (rad/s)^2
  // An input topic silent for this long is reported stale on `diagnostics`.
  double stale_after = 0.5;  // s
};

}  // namespace faultbench::sim::nav
