#pragma once
// Planar poses for the navigation stack: a frame's position (m) and heading (rad) in a parent.

namespace faultbench::sim::nav {

// X_AB: frame B expressed in frame A, planar. yaw is counter-clockwise about +z.
struct Pose2 {
  double x = 0.0;    // m
  double y = 0.0;    // m
  double yaw = 0.0;  // rad
};

// X_AC = X_AB * X_BC.
Pose2 compose(const Pose2& X_AB, const Pose2& X_BC);
// X_BA from X_AB.
Pose2 inverse(const Pose2& X_AB);
// The angle a wrapped into (-pi, pi].
double wrap_angle(double a);

}  // namespace faultbench::sim::nav
