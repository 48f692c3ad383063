#include "sim/nav/path_follower.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "base/check.h"

namespace faultbench::sim::nav {
namespace {

// The highest speed from which braking at `accel`, one command per dt, stops within `distance`.
// Commands v, v - a dt, ..., 0 held for dt each cover v^2 / (2 a) + v dt / 2.
double stopping_speed(double distance, double accel, double dt) {
  const double half = 0.5 * accel * dt;
  return -half + std::sqrt(half * half + 2.0 * accel * std::max(distance, 0.0));
}

// value moved towards target by at most max_step, then clamped to [-limit, limit].
double limited(double target, double previous, double max_step, double limit) {
  const double stepped = std::clamp(target, previous - max_step, previous + max_step);
  return std::clamp(stepped, -limit, limit);
}

}  // namespace

PathFollower::PathFollower(const FollowerConfig& config) : config_(config) {
  FB_CHECK(config_.max_linear > 0.0 && config_.max_angular > 0.0);
  FB_CHECK(config_.lookahead > 0.0);
  FB_CHECK(config_.rotate_in_place_below >= 0.0 &&
           config_.rotate_in_place_below <= config_.rotate_in_place_above);
  FB_CHECK(config_.linear_accel > 0.0 && config_.angular_accel > 0.0);
  FB_CHECK(config_.goal_tolerance >= 0.0);
}

void PathFollower::set_path(std::vector<Pose2> path_map) {
  path_ = std::move(path_map);
  arc_.assign(path_.size(), 0.0);
  for (std::size_t i = 1; i < path_.size(); ++i) {
    arc_[i] = arc_[i - 1] + std::hypot(path_[i].x - path_[i - 1].x, path_[i].y - path_[i - 1].y);
  }
  progress_ = 0.0;
  rotating_ = false;
}

void PathFollower::set_speed_scale(double scale) {
  FB_CHECK(scale > 0.0 && scale <= 1.0);
  speed_scale_ = scale;
}

void PathFollower::halt() {
  set_path({});
  last_ = {};
}

double PathFollower::distance_to_goal(const Pose2& X_MB) const {
  if (path_.empty()) return std::numeric_limits<double>::infinity();
  return std::hypot(path_.back().x - X_MB.x, path_.back().y - X_MB.y);
}

bool PathFollower::goal_reached(const Pose2& X_MB) const {
  return distance_to_goal(X_MB) <= config_.goal_tolerance;
}

double PathFollower::project(double x, double y) const {
  // Only a window ahead of the progress, so a path that passes near itself is not cut short.
  const double lo = progress_, hi = progress_ + 2.0 * config_.lookahead;
  double best_s = progress_;
  double best_d2 = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i + 1 < path_.size(); ++i) {
    const double length = arc_[i + 1] - arc_[i];
    if (arc_[i + 1] < lo || arc_[i] > hi || length <= 0.0) continue;
    const double dx = path_[i + 1].x - path_[i].x, dy = path_[i + 1].y - path_[i].y;
    const double t_lo = std::max(0.0, (lo - arc_[i]) / length);
    const double t_hi = std::min(1.0, (hi - arc_[i]) / length);
    const double t_raw = ((x - path_[i].x) * dx + (y - path_[i].y) * dy) / (length * length);
    const double t = std::clamp(t_raw, t_lo, t_hi);
    const double ex = path_[i].x + t * dx - x, ey = path_[i].y + t * dy - y;
    const double d2 = ex * ex + ey * ey;
    if (d2 < best_d2) {
      best_d2 = d2;
      best_s = arc_[i] + t * length;
    }
  }
  return best_s;
}

Pose2 PathFollower::point_at(double s) const {
  FB_CHECK(!path_.empty());
  for (std::size_t i = 0; i + 1 < path_.size(); ++i) {
    const double length = arc_[i + 1] - arc_[i];
    if (s <= arc_[i + 1] && length > 0.0) {
      const double t = std::clamp((s - arc_[i]) / length, 0.0, 1.0);
      return {path_[i].x + t * (path_[i + 1].x - path_[i].x),
              path_[i].y + t * (path_[i + 1].y - path_[i].y), path_[i].yaw};
    }
  }
  return path_.back();
}

VelocityCommand PathFollower::compute(const Pose2& X_MB, double dt) {
  FB_CHECK(dt > 0.0);
  // x * 1.0 == x exactly, so an unscaled follower drives exactly as without the scale.
  const double max_linear = config_.max_linear * speed_scale_;
  const double max_angular = config_.max_angular * speed_scale_;
  VelocityCommand target;  // zero: brake to rest
  const bool pose_finite =
      std::isfinite(X_MB.x) && std::isfinite(X_MB.y) && std::isfinite(X_MB.yaw);
  if (!path_.empty() && pose_finite && !goal_reached(X_MB)) {
    progress_ = std::max(progress_, project(X_MB.x, X_MB.y));
    const Pose2 X_MP = point_at(progress_ + config_.lookahead);
    const Pose2 X_BP = compose(inverse(X_MB), {X_MP.x, X_MP.y, 0.0});
    const double heading_error = std::atan2(X_BP.y, X_BP.x);

    if (rotating_ && std::abs(heading_error) < config_.rotate_in_place_below) {
      rotating_ = false;
    } else if (!rotating_ && std::abs(heading_error) > config_.rotate_in_place_above) {
      rotating_ = true;
    }

    if (rotating_) {
      // Turn as fast as still allows braking to zero heading error.
      const double w =
          std::min(max_angular, stopping_speed(std::abs(heading_error), config_.angular_accel, dt));
      target.angular_z = std::copysign(w, heading_error);
    } else {
      // Pure pursuit: the arc through the lookahead point has curvature 2 y / L^2 (base frame).
      const double l2 = X_BP.x * X_BP.x + X_BP.y * X_BP.y;
      const double curvature = l2 > 0.0 ? 2.0 * X_BP.y / l2 : 0.0;
      // Slow down only as much as needed to be able to stop at the goal; the caller may hand
      // over the next path before then.
      const double remaining = std::max(arc_.back() - progress_, distance_to_goal(X_MB));
      double v = std::min(max_linear, stopping_speed(remaining, config_.linear_accel, dt));
      // Keep the arc's curvature rather than saturating the turn rate.
      if (std::abs(curvature) * v > max_angular) {
        v = max_angular / std::abs(curvature);
      }
      target = {v, v * curvature};
    }
  }

  const VelocityCommand command{
      limited(target.linear_x, last_.linear_x, config_.linear_accel * dt, max_linear),
      limited(target.angular_z, last_.angular_z, config_.angular_accel * dt, max_angular)};
  last_ = command;
  return command;
}

}  // namespace faultbench::sim::nav
