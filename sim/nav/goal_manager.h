#pragma once
// The mission and move_base's actionlib goal state machine for the continuous waypoint route:
// goals WP2, WP3, ..., WPn, WP1 (a lap), then round again, aborting a goal that makes no
// progress and re-sending it after a delay, as a mission node on top of move_base does. A
// supervisor may cancel the goal (PREEMPTED), re-send it, or send one goal off the route (the
// emergency waypoint), after which the route resumes only when asked.

#include <cstdint>
#include <string>
#include <vector>

#include "sim/nav/pose2.h"

namespace faultbench::sim::nav {

// actionlib_msgs/GoalStatus codes, with their ROS values.
enum class GoalStatus : std::uint8_t {
  kPending = 0,
  kActive = 1,
  kPreempted = 2,
  kSucceeded = 3,
  kAborted = 4,
  kRejected = 5,
  kPreempting = 6,
  kRecalling = 7,
  kRecalled = 8,
  kLost = 9,
};

// The ROS constant name of a status ("SUCCEEDED", ...), for telemetry and logs.
const char* goal_status_name(GoalStatus status);

// Goal tolerances and patience.
struct GoalManagerConfig {
  double goal_tolerance = 0.15;    // m, base origin to the waypoint for SUCCEEDED
  double progress_timeout = 8.0;   // s without getting progress_distance closer -> ABORTED, like
                                   // move_base's planner_patience / oscillation_timeout
  double progress_distance = 0.1;  // m closer to the goal that counts as progress
  double retry_delay = 2.0;        // s after an abort before the same goal is re-sent
};

// A goal reaching a terminal status (an arrival or an abort).
struct GoalEvent {
  double stamp = 0.0;      // s, simulated time
  int waypoint_index = 0;  // 0-based: 0 is WP1; kOffRoute for a goal off the route
  GoalStatus status = GoalStatus::kPending;
  std::string goal_id;  // the actionlib goal id of the goal that ended
};

// Drives the route. The caller calls update() every control step and watches goal_sequence()
// (re-plan, publish move_base/current_goal) and result_sequence() (publish move_base/result).
class GoalManager {
 public:
  // GoalEvent::waypoint_index of a goal off the route.
  static constexpr int kOffRoute = -1;

  // waypoints: WP1..WPn (n >= 2), map frame; the robot starts at WP1, so the first goal is WP2.
  GoalManager(std::vector<Pose2> waypoints, const GoalManagerConfig& config);

  // Advances the state machine to stamp (s, non-decreasing) with the robot at X_MB (base in
  // map). A non-finite pose counts as no progress. The first call sends the first goal.
  void update(double stamp, const Pose2& X_MB);

  // Cancels the current goal: an ACTIVE goal ends PREEMPTED; an aborted one is not retried.
  // Nothing happens until send_route_goal, resend or send_off_route_goal.
  void cancel(double stamp);
  // (Re-)sends the route's current waypoint with a fresh id, cancelling the current goal first.
  void send_route_goal(double stamp, const Pose2& X_MB);
  // Re-sends the current goal (route or off-route) with a fresh id, cancelling it first.
  void resend(double stamp, const Pose2& X_MB);
  // Cancels the current goal and sends X_MG (map frame); when it succeeds no goal follows.
  void send_off_route_goal(double stamp, const Pose2& X_MB, const Pose2& X_MG);

  // 0-based index of the route waypoint the route goes to next (the current goal's when on
  // the route).
  int goal_index() const { return goal_index_; }
  // True while the current goal is the off-route one.
  bool off_route() const { return off_route_; }
  // True after cancel() until a goal is sent again.
  bool cancelled() const { return cancelled_; }
  // X_MG: the current goal in the map frame.
  const Pose2& goal_pose() const {
    return off_route_ ? off_route_goal_ : waypoints_[static_cast<std::size_t>(goal_index_)];
  }
  // s, when the current goal was sent.
  double goal_stamp() const { return goal_stamp_; }
  // The current goal's actionlib id, "/move_base-<n>-<sec>.<nsec>"; empty before the first.
  const std::string& goal_id() const { return goal_id_; }
  // The current goal's status; PENDING before the first update.
  GoalStatus status() const { return status_; }
  // Laps closed: arrivals at WP1.
  int laps_completed() const { return laps_; }
  // Every SUCCEEDED and ABORTED, in order.
  const std::vector<GoalEvent>& events() const { return events_; }
  // Goals sent so far; changes exactly when a new goal (or a retry) was sent.
  std::uint64_t goal_sequence() const { return goal_sequence_; }
  // Results reached so far; changes exactly when a goal reached SUCCEEDED or ABORTED.
  std::uint64_t result_sequence() const { return events_.size(); }

 private:
  // Sends the goal at goal_index_ with a fresh id and starts its progress clock.
  void send_goal(double stamp, const Pose2& X_MB);
  // Records the terminal status of the current goal.
  void finish_goal(double stamp, GoalStatus status);

  std::vector<Pose2> waypoints_;
  GoalManagerConfig config_;
  int goal_index_ = 1;
  bool off_route_ = false;
  bool cancelled_ = false;
  Pose2 off_route_goal_;
  double goal_stamp_ = 0.0;
  std::string goal_id_;
  GoalStatus status_ = GoalStatus::kPending;
  int laps_ = 0;
  std::vector<GoalEvent> events_;
  std::uint64_t goal_sequence_ = 0;
  double last_stamp_ = 0.0;
  double best_distance_ = 0.0;   // m, closest approach that counted as progress
  double progress_stamp_ = 0.0;  // s, when progress was last made
  double abort_stamp_ = 0.0;     // s, when the current goal aborted
};

}  // namespace faultbench::sim::nav
