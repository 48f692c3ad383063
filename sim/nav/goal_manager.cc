#include "sim/nav/goal_manager.h"

#include <cinttypes>
#include <cmath>
#include <cstdio>
#include <limits>
#include <utility>

#include "base/check.h"
#include "base/sim_time.h"

namespace faultbench::sim::nav {

const char* goal_status_name(GoalStatus status) {
  switch (status) {
    case GoalStatus::kPending:
      return "PENDING";
    case GoalStatus::kActive:
      return "ACTIVE";
    case GoalStatus::kPreempted:
      return "PREEMPTED";
    case GoalStatus::kSucceeded:
      return "SUCCEEDED";
    case GoalStatus::kAborted:
      return "ABORTED";
    case GoalStatus::kRejected:
      return "REJECTED";
    case GoalStatus::kPreempting:
      return "PREEMPTING";
    case GoalStatus::kRecalling:
      return "RECALLING";
    case GoalStatus::kRecalled:
      return "RECALLED";
    case GoalStatus::kLost:
      return "LOST";
  }
  return "UNKNOWN";
}

GoalManager::GoalManager(std::vector<Pose2> waypoints, const GoalManagerConfig& config)
    : waypoints_(std::move(waypoints)), config_(config) {
  FB_CHECK(waypoints_.size() >= 2);
  FB_CHECK(config_.goal_tolerance >= 0.0 && config_.progress_distance >= 0.0);
  FB_CHECK(config_.progress_timeout > 0.0 && config_.retry_delay >= 0.0);
}

void GoalManager::update(double stamp, const Pose2& X_MB) {
  FB_CHECK(std::isfinite(stamp) && stamp >= 0.0);
  FB_CHECK(goal_sequence_ == 0 || stamp >= last_stamp_);
  last_stamp_ = stamp;
  if (cancelled_) return;
  if (goal_sequence_ == 0) {
    send_goal(stamp, X_MB);
    return;
  }

  const Pose2& goal = goal_pose();
  const double distance = std::hypot(goal.x - X_MB.x, goal.y - X_MB.y);
  switch (status_) {
    case GoalStatus::kActive:
      if (distance <= config_.goal_tolerance && off_route_) {
        // The off-route goal is the last: the robot stays there.
        finish_goal(stamp, GoalStatus::kSucceeded);
      } else if (distance <= config_.goal_tolerance) {
        finish_goal(stamp, GoalStatus::kSucceeded);
        if (goal_index_ == 0) ++laps_;
        // Continuous driving: the next goal goes out in the same step.
        goal_index_ = (goal_index_ + 1) % static_cast<int>(waypoints_.size());
        send_goal(stamp, X_MB);
      } else if (distance <= best_distance_ - config_.progress_distance) {
        best_distance_ = distance;
        progress_stamp_ = stamp;
      } else if (stamp - progress_stamp_ >= config_.progress_timeout) {
        finish_goal(stamp, GoalStatus::kAborted);
        abort_stamp_ = stamp;
      }
      break;
    case GoalStatus::kAborted:
      if (stamp - abort_stamp_ >= config_.retry_delay) send_goal(stamp, X_MB);
      break;
    default:
      break;
  }
}

void GoalManager::cancel(double stamp) {
  FB_CHECK(std::isfinite(stamp) && stamp >= last_stamp_);
  last_stamp_ = stamp;
  if (status_ == GoalStatus::kActive) finish_goal(stamp, GoalStatus::kPreempted);
  cancelled_ = true;
}

void GoalManager::send_route_goal(double stamp, const Pose2& X_MB) {
  cancel(stamp);
  off_route_ = false;
  send_goal(stamp, X_MB);
}

void GoalManager::resend(double stamp, const Pose2& X_MB) {
  cancel(stamp);
  send_goal(stamp, X_MB);
}

void GoalManager::send_off_route_goal(double stamp, const Pose2& X_MB, const Pose2& X_MG) {
  cancel(stamp);
  off_route_ = true;
  off_route_goal_ = X_MG;
  send_goal(stamp, X_MB);
}

void GoalManager::send_goal(double stamp, const Pose2& X_MB) {
  cancelled_ = false;
  ++goal_sequence_;
  goal_stamp_ = stamp;
  // Like actionlib's GoalIDGenerator: node name, goal count, stamp; nanoseconds zero-padded so
  // that ids sort and never collide across stamps.
  const long long ns = base::nanoseconds(stamp), ns_per_s = base::kNsPerSecond;
  char id[64];
  std::snprintf(id, sizeof id, "/move_base-%" PRIu64 "-%lld.%09lld", goal_sequence_, ns / ns_per_s,
                ns % ns_per_s);
  goal_id_ = id;
  status_ = GoalStatus::kActive;
  const Pose2& goal = goal_pose();
  const double distance = std::hypot(goal.x - X_MB.x, goal.y - X_MB.y);
  // An unknown pose leaves the reference open, so the first known one counts as progress.
  best_distance_ = std::isfinite(distance) ? distance : std::numeric_limits<double>::infinity();
  progress_stamp_ = stamp;
}

void GoalManager::finish_goal(double stamp, GoalStatus status) {
  status_ = status;
  events_.push_back({stamp, off_route_ ? kOffRoute : goal_index_, status, goal_id_});
}

}  // namespace faultbench::sim::nav
