#include "sim/nav/ekf.h"

#include <algorithm>
#include <cmath>

#include "base/check.h"
#include "sim/nav/internal/ekf_motion_model.h"

namespace faultbench::sim::nav {
namespace {

using Matrix6 = internal::EkfMatrix;
using Vector6 = internal::EkfVector;

constexpr int kX = 0, kY = 1, kYaw = 2, kVx = 3, kVy = 4, kWz = 5;
// A reported variance below this is raised to it, as robot_localization does, so that a sensor
// claiming certainty cannot make the innovation covariance singular.
constexpr double kMinVariance = 1e-9;
// A corrupt stamp far in the future must cost bounded time: beyond this many steps they lengthen.
constexpr double kMaxPredictionSteps = 1e5;

Vector6 as_vector(const EkfStateDiagonal& d) {
  Vector6 v;
  v << d.x, d.y, d.yaw, d.vx, d.vy, d.wz;
  return v;
}

// The state as [x, y, yaw, vx, vy, wz], and back.
Vector6 mean_of(const EkfState& s) {
  Vector6 v;
  v << s.X_OB.x, s.X_OB.y, s.X_OB.yaw, s.vx, s.vy, s.wz;
  return v;
}

void set_mean(const Vector6& v, EkfState& s) {
  s.X_OB = {v(kX), v(kY), wrap_angle(v(kYaw))};
  s.vx = v(kVx);
  s.vy = v(kVy);
  s.wz = v(kWz);
}

bool all_non_negative(const Vector6& v) { return (v.array() >= 0.0).all() && v.allFinite(); }

bool valid_variance(double v) { return std::isfinite(v) && v >= 0.0; }

}  // namespace

Ekf::Ekf(const EkfConfig& config, double start_stamp, const Pose2& X_OB0) : config_(config) {
  FB_CHECK(std::isfinite(start_stamp));
  FB_CHECK(config.max_prediction_step > 0.0);
  FB_CHECK(all_non_negative(as_vector(config.process_noise)));
  FB_CHECK(all_non_negative(as_vector(config.initial_covariance)));
  state_.stamp = start_stamp;
  state_.X_OB = {X_OB0.x, X_OB0.y, wrap_angle(X_OB0.yaw)};
  state_.covariance = as_vector(config.initial_covariance).asDiagonal();
}

void Ekf::predict_to(double stamp) {
  if (!std::isfinite(stamp) || stamp <= state_.stamp) return;
  const double total = stamp - state_.stamp;
  const int steps = static_cast<int>(
      std::min(std::ceil(total / config_.max_prediction_step), kMaxPredictionSteps));
  const double dt = total / steps;
  for (int i = 0; i < steps; ++i) predict_step(dt);
  // Set, not accumulated, so that the stamp is exactly the one asked for.
  state_.stamp = stamp;
}

void Ekf::predict_step(double dt) {
  const Vector6 x = mean_of(state_);
  // The Jacobian at the state before the step, as the EKF linearises.
  const Matrix6 F = internal::propagation_jacobian(x, dt);
  set_mean(internal::propagate(x, dt), state_);

  // Process noise scales with the step length, as in robot_localization.
  Matrix6 P = F * state_.covariance * F.transpose();
  P.diagonal() += as_vector(config_.process_noise) * dt;
  state_.covariance = 0.5 * (P + P.transpose());
}

void Ekf::fuse_element(int index, double value, double variance) {
  FB_CHECK(index >= 0 && index < 6);
  const double r = std::max(variance, kMinVariance);
  const Matrix6& P = state_.covariance;
  const Vector6 x = mean_of(state_);

  double innovation = value - x(index);
  // A heading of +pi and one of -pi are the same heading.
  if (index == kYaw) innovation = wrap_angle(innovation);

  // H selects one element, so S = P(i,i) + r and K = P(:,i) / S.
  const double S = P(index, index) + r;
  const Vector6 K = P.col(index) / S;
  set_mean(x + K * innovation, state_);

  // Joseph form, (I - K H) P (I - K H)^T + K r K^T, keeps P positive semi-definite under rounding.
  Matrix6 A = Matrix6::Identity();
  A.col(index) -= K;
  const Matrix6 P_new = A * P * A.transpose() + K * r * K.transpose();
  state_.covariance = 0.5 * (P_new + P_new.transpose());
}

bool Ekf::update_wheel_twist(double stamp, double vx, double vy, double wz, double var_vx,
                             double var_vy, double var_wz) {
  const bool valid = std::isfinite(stamp) && stamp >= state_.stamp && std::isfinite(vx) &&
                     std::isfinite(vy) && std::isfinite(wz) && valid_variance(var_vx) &&
                     valid_variance(var_vy) && valid_variance(var_wz);
  if (!valid) {
    ++rejected_;
    return false;
  }
  predict_to(stamp);
  // A diagonal R and a selecting H make sequential scalar updates equal to the batch update.
  fuse_element(kVx, vx, var_vx);
  fuse_element(kVy, vy, var_vy);
  fuse_element(kWz, wz, var_wz);
  return true;
}

bool Ekf::update_imu(double stamp, double yaw, double wz, double var_yaw, double var_wz) {
  const bool valid = std::isfinite(stamp) && stamp >= state_.stamp && std::isfinite(yaw) &&
                     std::isfinite(wz) && valid_variance(var_yaw) && valid_variance(var_wz);
  if (!valid) {
    ++rejected_;
    return false;
  }
  predict_to(stamp);
  if (!config_.imu_yaw_relative) {
    fuse_element(kYaw, wrap_angle(yaw), var_yaw);
  } else if (have_imu_yaw_offset_) {
    fuse_element(kYaw, wrap_angle(yaw - imu_yaw_offset_), var_yaw);
  } else {
    // The first yaw defines where the IMU's heading zero lies in odom; it says nothing about
    // the odom yaw itself, so it is not fused.
    imu_yaw_offset_ = wrap_angle(yaw - state_.X_OB.yaw);
    have_imu_yaw_offset_ = true;
  }
  fuse_element(kWz, wz, var_wz);
  return true;
}

}  // namespace faultbench::sim::nav
