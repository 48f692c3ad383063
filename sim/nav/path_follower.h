#pragma once
// The local controller (move_base's local planner analogue): pure pursuit along the global path,
// turning in place when the path lies far off the heading, as a skid-steer robot does at corners.

#include <vector>

#include "sim/nav/pose2.h"

namespace faultbench::sim::nav {

// Follower limits and gains. Speeds are the Jackal move_base settings.
struct FollowerConfig {
  double max_linear = 0.5;             // m/s, forward only
  double max_angular = 1.5;            // rad/s
  double lookahead = 0.35;             // m along the path, ahead of the robot's projection
  double rotate_in_place_above = 0.6;  // rad: heading error to the lookahead point that starts
                                       // turning in place
  double rotate_in_place_below = 0.2;  // rad: heading error that ends it (hysteresis)
  double linear_accel = 1.0;           // m/s^2, both speeding up and braking
  double angular_accel = 3.0;          // rad/s^2, both speeding up and braking
  double goal_tolerance = 0.10;        // m, base origin to the path's last vertex
};

// A twist in the base frame, as geometry_msgs/Twist on cmd_vel.
struct VelocityCommand {
  double linear_x = 0.0;   // m/s along base x
  double angular_z = 0.0;  // rad/s about base z
};

// Tracks one path at a time; a new path may be handed over while driving, and the commands stay
// continuous (acceleration-limited) across the change.
class PathFollower {
 public:
  explicit PathFollower(const FollowerConfig& config);

  // Replaces the path. path_map: vertices X_MP in the map frame, from the start to the goal.
  void set_path(std::vector<Pose2> path_map);

  // The command for the robot at X_MB (base in map) for the next dt seconds (dt > 0). Brakes to
  // rest, within the acceleration limits, once the goal is reached or when there is no path.
  VelocityCommand compute(const Pose2& X_MB, double dt);

  // True when the base origin is within goal_tolerance of the path's last vertex.
  bool goal_reached(const Pose2& X_MB) const;
  // m, from the base origin to the path's last vertex; +inf without a path.
  double distance_to_goal(const Pose2& X_MB) const;

  // Scales max_linear and max_angular by scale (0, 1] from the next compute(), as a slowed
  // mission drives; the acceleration limits stay. 1 restores the configured limits.
  void set_speed_scale(double scale);
  double speed_scale() const { return speed_scale_; }
  // Forgets the path and the previous command, so the next compute() starts from rest (the
  // robot was stopped by a hold, not by braking through this follower).
  void halt();

  // The previous command (zero before the first).
  const VelocityCommand& last_command() const { return last_; }
  // True while turning in place.
  bool rotating_in_place() const { return rotating_; }

 private:
  // m, arc length of the path point closest to (x, y) within the search window ahead.
  double project(double x, double y) const;
  // The path point at arc length s (m), clamped to the path.
  Pose2 point_at(double s) const;

  FollowerConfig config_;
  std::vector<Pose2> path_;
  std::vector<double> arc_;  // m, arc length at each vertex
  double progress_ = 0.0;    // m, arc length reached so far; never moves back
  bool rotating_ = false;
  double speed_scale_ = 1.0;
  VelocityCommand last_;
};

}  // namespace faultbench::sim::nav
