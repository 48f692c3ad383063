#pragma once
// An IMU with an onboard orientation filter: angular velocity with noise and a drifting bias,
// specific force with noise, and an orientation whose yaw wanders slowly as a filter without a
// reliable magnetometer does.

#include <Eigen/Geometry>

#include "base/random.h"
#include "robots/messages.h"
#include "robots/robot_params.h"

namespace faultbench::sim::internal {

// What the IMU experiences, from the simulator's truth.
struct ImuTruth {
  Eigen::Quaterniond q_WI = Eigen::Quaterniond::Identity();  // IMU frame in the world
  Eigen::Vector3d w_I = Eigen::Vector3d::Zero();             // rad/s, angular velocity, IMU frame
  Eigen::Vector3d f_I = Eigen::Vector3d::Zero();  // m/s^2, specific force (a - g), IMU frame
};

class ImuModel {
 public:
  ImuModel(const robots::ImuParams& params, base::Rng rng);
  // One sample, dt (s) after the previous one; fills everything but the header.
  robots::Imu sample(const ImuTruth& truth, double dt);

 private:
  robots::ImuParams params_;
  base::Rng rng_;
  Eigen::Vector3d gyro_bias_ = Eigen::Vector3d::Zero();   // rad/s, random walk
  Eigen::Vector3d accel_bias_ = Eigen::Vector3d::Zero();  // m/s^2, constant, drawn at start
  double yaw_drift_ = 0.0;                                // rad
};

}  // namespace faultbench::sim::internal
