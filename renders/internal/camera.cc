#include "renders/internal/camera.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace faultbench::renders::internal {

namespace {

// gluLookAt's matrix: the eye at the origin looking down its -z, `up` towards its +y.
Eigen::Matrix4d look_at(const Eigen::Vector3d& eye, const Eigen::Vector3d& target,
                        const Eigen::Vector3d& up) {
  const Eigen::Vector3d f = (target - eye).normalized();
  const Eigen::Vector3d s = f.cross(up).normalized();
  const Eigen::Vector3d u = s.cross(f);
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.block<1, 3>(0, 0) = s.transpose();
  m.block<1, 3>(1, 0) = u.transpose();
  m.block<1, 3>(2, 0) = -f.transpose();
  m(0, 3) = -s.dot(eye);
  m(1, 3) = -u.dot(eye);
  m(2, 3) = f.dot(eye);
  return m;
}

// glOrtho's matrix.
Eigen::Matrix4d ortho(double l, double r, double b, double t, double n, double f) {
  Eigen::Matrix4d m = Eigen::Matrix4d::Zero();
  m(0, 0) = 2 / (r - l);
  m(1, 1) = 2 / (t - b);
  m(2, 2) = -2 / (f - n);
  m(0, 3) = -(r + l) / (r - l);
  m(1, 3) = -(t + b) / (t - b);
  m(2, 3) = -(f + n) / (f - n);
  m(3, 3) = 1;
  return m;
}

// gluPerspective's matrix; fovy in radians.
Eigen::Matrix4d perspective(double fovy, double aspect, double n, double f) {
  const double c = 1.0 / std::tan(fovy / 2);
  Eigen::Matrix4d m = Eigen::Matrix4d::Zero();
  m(0, 0) = c / aspect;
  m(1, 1) = c;
  m(2, 2) = (f + n) / (n - f);
  m(2, 3) = 2 * f * n / (n - f);
  m(3, 2) = -1;
  return m;
}

}  // namespace

Camera top_down_camera(double x_min, double x_max, double y_min, double y_max, int width,
                       int height) {
  Camera c;
  c.width = width;
  c.height = height;
  const double cx = (x_min + x_max) / 2, cy = (y_min + y_max) / 2;
  const double aspect = static_cast<double>(width) / height;
  const double half_h = std::max((y_max - y_min) / 2, (x_max - x_min) / 2 / aspect);
  const double half_w = half_h * aspect;
  constexpr double kHeight = 20.0;  // m above the floor: above anything in an arena
  c.view = look_at({cx, cy, kHeight}, {cx, cy, 0}, Eigen::Vector3d::UnitY());
  c.projection = ortho(-half_w, half_w, -half_h, half_h, 0.1, 2 * kHeight);
  return c;
}

Camera chase_camera(const Eigen::Isometry3d& X_WB, int width, int height) {
  Camera c;
  c.width = width;
  c.height = height;
  Eigen::Vector3d heading = X_WB.linear() * Eigen::Vector3d::UnitX();
  heading.z() = 0;
  if (heading.norm() < 1e-6) heading = Eigen::Vector3d::UnitX();  // pointing straight up
  heading.normalize();
  const Eigen::Vector3d p = X_WB.translation();
  const Eigen::Vector3d eye = p - 1.6 * heading + Eigen::Vector3d(0, 0, 1.1);
  const Eigen::Vector3d target = p + 0.8 * heading;
  c.view = look_at(eye, target, Eigen::Vector3d::UnitZ());
  c.projection =
      perspective(55.0 * std::numbers::pi / 180, static_cast<double>(width) / height, 0.05, 30.0);
  return c;
}

Eigen::Vector2d pixel_of(const Camera& camera, const Eigen::Vector3d& p_W) {
  const Eigen::Vector4d clip = camera.projection * camera.view * p_W.homogeneous();
  const Eigen::Vector3d ndc = clip.head<3>() / clip.w();
  return {(ndc.x() + 1) / 2 * camera.width, (1 - ndc.y()) / 2 * camera.height};
}

}  // namespace faultbench::renders::internal
