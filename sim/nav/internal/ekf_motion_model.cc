#include "sim/nav/internal/ekf_motion_model.h"

#include <cmath>

namespace faultbench::sim::nav::internal {
namespace {
constexpr int kX = 0, kY = 1, kYaw = 2, kVx = 3, kVy = 4, kWz = 5;
}  // namespace

EkfVector propagate(const EkfVector& state, double dt) {
  const double c = std::cos(state(kYaw)), s = std::sin(state(kYaw));
  const double vx = state(kVx), vy = state(kVy);
  EkfVector next = state;
  // The base_link velocity rotated into odom.
  next(kX) += (c * vx - s * vy) * dt;
  next(kY) += (s * vx + c * vy) * dt;
  next(kYaw) += state(kWz) * dt;
  return next;
}

EkfMatrix propagation_jacobian(const EkfVector& state, double dt) {
  const double c = std::cos(state(kYaw)), s = std::sin(state(kYaw));
  const double vx = state(kVx), vy = state(kVy);
  EkfMatrix F = EkfMatrix::Identity();
  F(kX, kYaw) = (-s * vx - c * vy) * dt;
  F(kX, kVx) = c * dt;
  F(kX, kVy) = -s * dt;
  F(kY, kYaw) = (c * vx - s * vy) * dt;
  F(kY, kVx) = s * dt;
  F(kY, kVy) = c * dt;
  F(kYaw, kWz) = dt;
  return F;
}

}  // namespace faultbench::sim::nav::internal
