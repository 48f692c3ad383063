#pragma once
// The EKF's motion model on its own, so that its Jacobian can be checked against differences.

#include <Eigen/Core>

namespace faultbench::sim::nav::internal {

// [x m, y m, yaw rad] of base_link in odom, then [vx m/s, vy m/s, wz rad/s] in base_link.
using EkfVector = Eigen::Matrix<double, 6, 1>;
using EkfMatrix = Eigen::Matrix<double, 6, 6>;

// The state after dt (s) of constant body twist: one Euler step of robot_localization's
// omnidirectional model in 2D. The yaw is not wrapped.
EkfVector propagate(const EkfVector& state, double dt);

// The Jacobian d propagate(state, dt) / d state.
EkfMatrix propagation_jacobian(const EkfVector& state, double dt);

}  // namespace faultbench::sim::nav::internal
