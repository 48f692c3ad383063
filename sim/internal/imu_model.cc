#include "sim/internal/imu_model.h"

#include <cmath>

namespace faultbench::sim::internal {

ImuModel::ImuModel(const robots::ImuParams& params, base::Rng rng) : params_(params), rng_(rng) {
  for (int k = 0; k < 3; ++k) accel_bias_[k] = rng_.normal(0.0, params_.accel_bias);
}

robots::Imu ImuModel::sample(const ImuTruth& truth, double dt) {
  const double walk = std::sqrt(std::max(dt, 0.0));
  for (int k = 0; k < 3; ++k) gyro_bias_[k] += rng_.normal(0.0, params_.gyro_bias_walk * walk);
  yaw_drift_ += rng_.normal(0.0, params_.yaw_drift_walk * walk);

  const double sigma_o = params_.orientation_noise;
  const Eigen::Quaterniond noise(
      Eigen::AngleAxisd(yaw_drift_ + rng_.normal(0.0, sigma_o), Eigen::Vector3d::UnitZ()) *
      Eigen::AngleAxisd(rng_.normal(0.0, sigma_o), Eigen::Vector3d::UnitY()) *
      Eigen::AngleAxisd(rng_.normal(0.0, sigma_o), Eigen::Vector3d::UnitX()));
  const Eigen::Quaterniond q = (noise * truth.q_WI).normalized();

  robots::Imu m;
  m.orientation = {q.x(), q.y(), q.z(), q.w()};
  m.angular_velocity = {truth.w_I.x() + gyro_bias_.x() + rng_.normal(0.0, params_.gyro_noise),
                        truth.w_I.y() + gyro_bias_.y() + rng_.normal(0.0, params_.gyro_noise),
                        truth.w_I.z() + gyro_bias_.z() + rng_.normal(0.0, params_.gyro_noise)};
  m.linear_acceleration = {truth.f_I.x() + accel_bias_.x() + rng_.normal(0.0, params_.accel_noise),
                           truth.f_I.y() + accel_bias_.y() + rng_.normal(0.0, params_.accel_noise),
                           truth.f_I.z() + accel_bias_.z() + rng_.normal(0.0, params_.accel_noise)};
  const double vo = sigma_o * sigma_o, vg = params_.gyro_noise * params_.gyro_noise,
               va = params_.accel_noise * params_.accel_noise;
  for (int k = 0; k < 3; ++k) {
    m.orientation_covariance[4 * k] = vo;
    m.angular_velocity_covariance[4 * k] = vg;
    m.linear_acceleration_covariance[4 * k] = va;
  }
  return m;
}

}  // namespace faultbench::sim::internal
