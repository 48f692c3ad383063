#pragma once
// The odometry filter (odometry/filtered): a planar extended Kalman filter fusing the wheel
// twist and the IMU, as robot_localization's ekf_localization_node runs it on the Jackal in
// two_d_mode. Follows Thrun, Burgard and Fox, Probabilistic Robotics (2005), the EKF of ch. 3.3,
// with robot_localization's omnidirectional constant-velocity motion model reduced to 2D.

#include <Eigen/Core>

#include "sim/nav/pose2.h"

namespace faultbench::sim::nav {

// One value per state element, in the state order [x, y, yaw, vx, vy, wz].
struct EkfStateDiagonal {
  double x = 0.0;
  double y = 0.0;
  double yaw = 0.0;
  double vx = 0.0;
  double vy = 0.0;
  double wz = 0.0;
};

// The filter's tuning. Defaults are robot_localization's process_noise_covariance and
// initial_estimate_covariance diagonals.
struct EkfConfig {
  // Variance added per second of prediction: x, y in m^2/s (odom); yaw in rad^2/s;
  // vx, vy in (m/s)^2/s and wz in (rad/s)^2/s (base_link).
  EkfStateDiagonal process_noise{0.05, 0.05, 0.06, 0.025, 0.025, 0.02};
  // Variance of the start state: m^2, m^2, rad^2, (m/s)^2, (m/s)^2, (rad/s)^2.
  EkfStateDiagonal initial_covariance{1e-9, 1e-9, 1e-9, 1e-9, 1e-9, 1e-9};
  // When true the first IMU yaw only fixes the IMU-to-odom heading offset (the odom frame starts
  // at the robot's pose, like imu0_relative); later yaws are fused relative to it. When false
  // the IMU yaw is taken as the yaw in the odom frame.
  bool imu_yaw_relative = true;
  // s; longer predictions are split into steps no longer than this, so turns integrate as arcs.
  double max_prediction_step = 0.02;
};

// The filter's estimate at one instant.
struct EkfState {
  double stamp = 0.0;  // s, simulated time
  Pose2 X_OB;          // base_link in odom
  double vx = 0.0;     // m/s, base_link
  double vy = 0.0;     // m/s, base_link
  double wz = 0.0;     // rad/s, base_link
  // Of [x, y, yaw, vx, vy, wz], in the units of those elements.
  Eigen::Matrix<double, 6, 6> covariance = Eigen::Matrix<double, 6, 6>::Zero();
};

// The planar EKF. Bad measurements (NaN/inf values, negative variances, stamps older than the
// state) are rejected and counted, never fused and never fatal: telemetry faults are data.
class Ekf {
 public:
  // A filter whose state is X_OB0 at rest at start_stamp (s).
  explicit Ekf(const EkfConfig& config, double start_stamp, const Pose2& X_OB0 = {});

  // Propagates the state to stamp (s) without a measurement; a stamp that is not later than the
  // state's, or not finite, leaves the state as it is.
  void predict_to(double stamp);

  // Fuses a wheel odometry twist (jackal_velocity_controller/odom), base_link: vx, vy in m/s,
  // wz in rad/s, with their variances. Predicts to stamp first. False if rejected.
  bool update_wheel_twist(double stamp, double vx, double vy, double wz, double var_vx,
                          double var_vy, double var_wz);

  // Fuses imu/data: orientation yaw (rad) and angular velocity about z (rad/s), with their
  // variances (rad^2, (rad/s)^2). Predicts to stamp first. False if rejected.
  bool update_imu(double stamp, double yaw, double wz, double var_yaw, double var_wz);

  // The estimate at the latest prediction or fused measurement.
  const EkfState& state() const { return state_; }
  // How many measurements were refused since construction.
  int rejected_measurements() const { return rejected_; }

 private:
  void predict_step(double dt);
  // Fuses one directly measured state element (index into [x, y, yaw, vx, vy, wz]).
  void fuse_element(int index, double value, double variance);

  EkfConfig config_;
  EkfState state_;
  int rejected_ = 0;
  bool have_imu_yaw_offset_ = false;
  double imu_yaw_offset_ = 0.0;  // rad, IMU yaw minus odom yaw
};

}  // namespace faultbench::sim::nav
