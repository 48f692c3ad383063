#pragma once
// The Bullet world of one run: the arena, the robot's rigid bodies and wheel hinges built from
// its URDF model, and any objects dropped in later. The only file set that sees Bullet types.

#include <Eigen/Geometry>
#include <memory>
#include <string>
#include <vector>

#include "sim/wheel_truth.h"
#include "sim/world_spec.h"

namespace faultbench::sim::internal {

// The chassis (base_link frame) after a step.
struct BaseState {
  Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();
  Eigen::Vector3d v_WB = Eigen::Vector3d::Zero();  // m/s, base_link origin, world frame
  Eigen::Vector3d w_WB = Eigen::Vector3d::Zero();  // rad/s, world frame
};

// A dynamic object added during the run (the unseen obstacle), world frame.
struct DroppedBox {
  std::string name;
  Eigen::Isometry3d X_WO = Eigen::Isometry3d::Identity();
  Eigen::Vector3d size = Eigen::Vector3d::Zero();
  double mass = 0.0;
  double friction = 0.5;
};

class BulletScene {
 public:
  explicit BulletScene(const WorldSpec& spec);
  ~BulletScene();
  BulletScene(const BulletScene&) = delete;
  BulletScene& operator=(const BulletScene&) = delete;

  // Velocity targets (rad/s) for the left and right motors, each limited to max_torque (N m
  // per side at the wheels, shared by the side's wheels).
  void set_drive(double left, double right, double max_torque_per_side);
  // Rolling radius of wheel i as a fraction of its URDF radius (tyre deflation).
  void set_wheel_radius_scale(std::size_t i, double scale);
  // Rolling resistance coefficient of wheel i (force / load).
  void set_rolling_resistance(std::size_t i, double coefficient);
  // Adds a dynamic box resting where it is put.
  void drop_box(const DroppedBox& box);

  // Advances one fixed step of dt seconds.
  void step();

  double dt() const { return dt_; }
  const BaseState& base() const { return base_; }
  const std::vector<WheelTruth>& wheels() const { return wheels_; }
  // Pose of a dropped box (world frame), by index of drop order.
  Eigen::Isometry3d dropped_box_pose(std::size_t i) const;
  std::size_t dropped_box_count() const;
  // Whether dropped box i pressed on the robot (chassis or a wheel) during the last step.
  bool dropped_box_touches_robot(std::size_t i) const;
  // The distance (m) along the ray from `from` to `to` (world frame) to the first surface that
  // is not part of the robot, or +inf when nothing is hit.
  double cast_ray(const Eigen::Vector3d& from, const Eigen::Vector3d& to) const;
  // distances[i] = cast_ray(from, to[i]) for every i, bit for bit (resized to match).
  void cast_rays(const Eigen::Vector3d& from, const std::vector<Eigen::Vector3d>& to,
                 std::vector<double>& distances) const;

 private:
  struct Impl;
  void read_state();

  std::unique_ptr<Impl> impl_;
  double dt_ = 0.002;
  BaseState base_;
  std::vector<WheelTruth> wheels_;
  std::vector<bool> dropped_touching_;  // per dropped box, from the last step's contacts
};

}  // namespace faultbench::sim::internal
