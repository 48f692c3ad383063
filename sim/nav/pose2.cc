#include "sim/nav/pose2.h"

#include <cmath>
#include <numbers>

namespace faultbench::sim::nav {

Pose2 compose(const Pose2& X_AB, const Pose2& X_BC) {
  const double c = std::cos(X_AB.yaw), s = std::sin(X_AB.yaw);
  return {X_AB.x + c * X_BC.x - s * X_BC.y, X_AB.y + s * X_BC.x + c * X_BC.y,
          wrap_angle(X_AB.yaw + X_BC.yaw)};
}

Pose2 inverse(const Pose2& X_AB) {
  const double c = std::cos(X_AB.yaw), s = std::sin(X_AB.yaw);
  return {-c * X_AB.x - s * X_AB.y, s * X_AB.x - c * X_AB.y, wrap_angle(-X_AB.yaw)};
}

double wrap_angle(double a) {
  constexpr double kPi = std::numbers::pi;
  a = std::remainder(a, 2.0 * kPi);  // in [-pi, pi]
  return a <= -kPi ? a + 2.0 * kPi : a;
}

}  // namespace faultbench::sim::nav
