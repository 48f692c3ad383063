#pragma once
// The jackal_velocity_controller analogue (ros_controllers' diff_drive_controller): cmd_vel to
// wheel speeds for jackal_msgs/Drive in MODE_VELOCITY, and wheel odometry from the encoders for
// jackal_velocity_controller/odom.

#include <cstdint>
#include <vector>

#include "sim/nav/pose2.h"

namespace faultbench::sim::nav {

// The controller's parameters, with the Jackal's control.yaml values.
struct DiffDriveConfig {
  double wheel_separation = 0.37559;         // m, track between left and right wheel centres
  double wheel_separation_multiplier = 1.5;  // skid-steer slip: the effective track is wider
  double wheel_radius = 0.098;               // m
  double wheel_radius_multiplier = 1.0;      // tyre wear or pressure scales the radius
  double cmd_vel_timeout = 0.25;             // s since the last cmd_vel before braking to zero
  double max_linear_velocity = 2.0;          // m/s, |linear.x|
  double max_linear_acceleration = 20.0;     // m/s^2
  double max_angular_velocity = 4.0;         // rad/s, |angular.z|
  double max_angular_acceleration = 25.0;    // rad/s^2
  double control_period = 0.02;              // s (50 Hz), the period of the first command
  int velocity_rolling_window_size = 10;     // odometry twist: mean of the last N estimates
};

// One controller instance per robot and run; all stamps are seconds of simulated time.
class DiffDriveController {
 public:
  // Wheel angular velocities (rad/s, positive drives the robot forward).
  struct WheelCommand {
    double left = 0.0;
    double right = 0.0;
  };

  explicit DiffDriveController(const DiffDriveConfig& config);

  // Stores the latest cmd_vel (linear.x m/s, angular.z rad/s, base frame) received at stamp (s).
  // A non-finite command is ignored and counted, as diff_drive_controller does.
  void set_cmd_vel(double stamp, double linear_x, double angular_z);
  // The wheel command at control time stamp (s, non-decreasing): the latest cmd_vel, zero once
  // older than cmd_vel_timeout, limited in acceleration then velocity.
  WheelCommand command(double stamp);
  // set_cmd_vel(stamp, linear_x, angular_z) then command(stamp).
  WheelCommand command(double stamp, double linear_x, double angular_z);

  // The twist actually commanded by the last command() (m/s, rad/s), after limits.
  double commanded_linear() const { return last_linear_; }
  double commanded_angular() const { return last_angular_; }
  // cmd_vel messages ignored for non-finite values.
  std::uint64_t rejected_cmd_vel_count() const { return rejected_cmd_vel_; }

  // Integrates odometry from the cumulative wheel angles (rad, as the encoders give) at stamp
  // (s). The first finite reading is the reference. Non-finite readings are ignored and counted.
  void update_odometry(double stamp, double left_travel_rad, double right_travel_rad);

  // X_OB: base in the odom frame, starting at the identity.
  Pose2 X_OB() const;
  // Odometry twist in the base frame: rolling means of the per-update estimates (m/s, rad/s).
  double linear_velocity() const { return linear_velocity_; }
  double angular_velocity() const { return angular_velocity_; }
  // Encoder readings ignored for non-finite values.
  std::uint64_t rejected_encoder_count() const { return rejected_encoder_; }

 private:
  // Effective track and radius: nominal values times their multipliers (m).
  double separation() const;
  double radius() const;

  DiffDriveConfig config_;

  // Command side.
  double cmd_stamp_ = 0.0;
  double cmd_linear_ = 0.0;
  double cmd_angular_ = 0.0;
  bool has_cmd_ = false;
  bool has_commanded_ = false;
  double last_command_stamp_ = 0.0;
  double last_linear_ = 0.0;
  double last_angular_ = 0.0;
  std::uint64_t rejected_cmd_vel_ = 0;

  // Odometry side.
  bool has_reference_ = false;
  double left_old_ = 0.0;   // m of wheel travel
  double right_old_ = 0.0;  // m of wheel travel
  double odom_stamp_ = 0.0;
  double x_ = 0.0, y_ = 0.0, heading_ = 0.0;  // m, m, rad (unwrapped), odom frame
  std::vector<double> linear_samples_;        // ring buffers for the rolling means
  std::vector<double> angular_samples_;
  std::size_t next_sample_ = 0;
  double linear_velocity_ = 0.0;
  double angular_velocity_ = 0.0;
  std::uint64_t rejected_encoder_ = 0;
};

}  // namespace faultbench::sim::nav
