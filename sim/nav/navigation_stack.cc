#include "sim/nav/navigation_stack.h"

#include <charconv>
#include <cmath>

#include "base/check.h"
#include "base/sim_time.h"
#include "robots/topics.h"

namespace faultbench::sim::nav {

namespace {

using base::period_ns;
using base::seconds;

// Variance reported for the unobserved axes of a planar estimate (z, roll, pitch).
constexpr double kUnobservedVariance = 1e6;

robots::Pose to_pose(const Pose2& p) {
  return {{p.x, p.y, 0.0}, {0.0, 0.0, std::sin(p.yaw / 2), std::cos(p.yaw / 2)}};
}

double yaw_of(const robots::Quaternion& q) {
  return std::atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z));
}

// Places a planar 3x3 covariance over (x, y, yaw) into ROS's 6x6 over (x, y, z, r, p, yaw).
template <class M>
std::array<double, 36> planar_covariance(const M& c3) {
  std::array<double, 36> out{};
  const int idx[3] = {0, 1, 5};
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) out[idx[r] * 6 + idx[c]] = c3(r, c);
  }
  for (int k : {2, 3, 4}) out[k * 6 + k] = kUnobservedVariance;
  return out;
}

std::string number_text(double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

void emit(std::vector<robots::TopicMessage>& out, const char* topic, std::int64_t t_ns,
          robots::AnyMessage msg) {
  out.push_back({topic, t_ns, std::move(msg)});
}

}  // namespace

NavigationStack::NavigationStack(const NavigationConfig& config, const KnownMap& map,
                                 std::vector<Pose2> waypoints, const Pose2& X_MB0,
                                 const Pose2& X_BL, std::uint64_t seed)
    : config_(config),
      planner_(map, config.planner),
      follower_(config.controller),
      goals_(std::move(waypoints), config.goals),
      velocity_controller_(config.velocity_controller),
      ekf_(config.ekf, 0.0, Pose2{}),
      localiser_(map, config.localiser, X_MB0),
      X_BL_(X_BL),
      seed_(seed) {
  cmd_drive_.mode = robots::Drive::kModeVelocity;
  next_ekf_ns_ = period_ns(config.ekf_rate);
  next_controller_ns_ = period_ns(config.controller_rate);
  next_drive_ns_ = period_ns(config.drive_rate);
  next_status_ns_ = period_ns(config.status_rate);
  next_diagnostics_ns_ = period_ns(config.diagnostics_rate);
}

Pose2 NavigationStack::X_MB() const { return localiser_.X_MB(ekf_.state().X_OB); }

void NavigationStack::on_message(const robots::TopicMessage& msg,
                                 std::vector<robots::TopicMessage>& out) {
  if (const auto* feedback = std::get_if<robots::Feedback>(&msg.message);
      feedback && msg.topic == robots::topics::kFeedback) {
    on_feedback(msg.time_ns, *feedback, out);
  } else if (const auto* imu = std::get_if<robots::Imu>(&msg.message);
             imu && msg.topic == robots::topics::kImu) {
    on_imu(msg.time_ns, *imu);
  } else if (const auto* scan = std::get_if<robots::LaserScan>(&msg.message);
             scan && msg.topic == robots::topics::kScan) {
    on_scan(msg.time_ns, *scan, out);
  }
}

void NavigationStack::on_feedback(std::int64_t t_ns, const robots::Feedback& m,
                                  std::vector<robots::TopicMessage>& out) {
  last_feedback_ns_ = t_ns;
  const double t = seconds(t_ns);
  velocity_controller_.update_odometry(t, m.drivers[0].measured_travel,
                                       m.drivers[1].measured_travel);
  robots::Odometry odom;
  odom.header = {odom_seq_++, t_ns, "odom"};
  odom.child_frame_id = "base_link";
  odom.pose.pose = to_pose(velocity_controller_.X_OB());
  const double v = velocity_controller_.linear_velocity(),
               w = velocity_controller_.angular_velocity();
  odom.twist.twist.linear.x = v;
  odom.twist.twist.angular.z = w;
  // The Jackal's pose and twist covariance diagonals (jackal_control/config/control.yaml).
  const double pose_diag[6] = {0.001, 0.001, 1e6, 1e6, 1e6, 0.03};
  const double twist_diag[6] = {
      config_.wheel_vx_variance, config_.wheel_vy_variance, 0.001, 1e6, 1e6,
      config_.wheel_wz_variance};
  for (int k = 0; k < 6; ++k) {
    odom.pose.covariance[k * 7] = pose_diag[k];
    odom.twist.covariance[k * 7] = twist_diag[k];
  }
  emit(out, robots::topics::kWheelOdom, t_ns, odom);
  ekf_.update_wheel_twist(t, v, 0.0, w, config_.wheel_vx_variance, config_.wheel_vy_variance,
                          config_.wheel_wz_variance);
}

void NavigationStack::on_imu(std::int64_t t_ns, const robots::Imu& m) {
  last_imu_ns_ = t_ns;
  ekf_.update_imu(seconds(t_ns), yaw_of(m.orientation), m.angular_velocity.z,
                  m.orientation_covariance[8], m.angular_velocity_covariance[8]);
}

void NavigationStack::on_scan(std::int64_t t_ns, const robots::LaserScan& m,
                              std::vector<robots::TopicMessage>& out) {
  last_scan_ns_ = t_ns;
  ekf_.predict_to(seconds(t_ns));
  const LaserScanView view{m.angle_min, m.angle_increment, m.range_min, m.range_max, &m.ranges};
  if (!localiser_.update(view, X_BL_, ekf_.state().X_OB)) return;
  last_valid_scan_ns_ = t_ns;
  robots::PoseWithCovarianceStamped pose;
  pose.header = {amcl_seq_++, t_ns, "map"};
  pose.pose.pose = to_pose(X_MB());
  pose.pose.covariance = planar_covariance(localiser_.last_match().covariance);
  emit(out, robots::topics::kAmclPose, t_ns, pose);
}

void NavigationStack::tick(std::int64_t now_ns, std::vector<robots::TopicMessage>& out) {
  if (now_ns >= next_ekf_ns_) {
    publish_filtered(now_ns, out);
    next_ekf_ns_ += period_ns(config_.ekf_rate);
  }
  if (now_ns >= next_controller_ns_) {
    run_controller(now_ns, out);
    next_controller_ns_ += period_ns(config_.controller_rate);
  }
  if (now_ns >= next_drive_ns_) {
    const auto cmd = velocity_controller_.command(seconds(now_ns));
    cmd_drive_.drivers = {static_cast<float>(cmd.left), static_cast<float>(cmd.right)};
    // A hold commands the MCU to zero wheel speed at once (it brakes), not along the ramp.
    if (holding_) cmd_drive_.drivers = {0.0F, 0.0F};
    emit(out, robots::topics::kCmdDrive, now_ns, cmd_drive_);
    next_drive_ns_ += period_ns(config_.drive_rate);
  }
  if (now_ns >= next_status_ns_) {
    publish_status(now_ns, out);
    next_status_ns_ += period_ns(config_.status_rate);
  }
  if (now_ns >= next_diagnostics_ns_) {
    publish_diagnostics(now_ns, out);
    next_diagnostics_ns_ += period_ns(config_.diagnostics_rate);
  }
}

void NavigationStack::publish_filtered(std::int64_t now_ns,
                                       std::vector<robots::TopicMessage>& out) {
  ekf_.predict_to(seconds(now_ns));
  const EkfState& s = ekf_.state();
  robots::Odometry m;
  m.header = {filtered_seq_++, now_ns, "odom"};
  m.child_frame_id = "base_link";
  m.pose.pose = to_pose(s.X_OB);
  m.pose.covariance = planar_covariance(s.covariance.block<3, 3>(0, 0));
  m.twist.twist.linear.x = s.vx;
  m.twist.twist.linear.y = s.vy;
  m.twist.twist.angular.z = s.wz;
  m.twist.covariance = planar_covariance(s.covariance.block<3, 3>(3, 3));
  emit(out, robots::topics::kOdometryFiltered, now_ns, m);
}

robots::GoalStatus NavigationStack::goal_status_message() const {
  robots::GoalStatus s;
  s.goal_id.stamp_ns = base::nanoseconds(goals_.goal_stamp());
  s.goal_id.id = goals_.goal_id();
  s.status = static_cast<std::uint8_t>(goals_.status());
  s.text = goal_status_name(goals_.status());
  return s;
}

void NavigationStack::command(MissionCommand command) {
  FB_CHECK(command.kind != MissionCommandKind::kSlowDown ||
           (command.speed_scale > 0.0 && command.speed_scale <= 1.0));
  pending_commands_.push_back(std::move(command));
}

MissionEffect NavigationStack::carry_out(const MissionCommand& command, double t,
                                         const Pose2& X_MB_now) {
  switch (command.kind) {
    case MissionCommandKind::kStop:
      if (holding_) return MissionEffect::kNoChange;
      holding_ = true;
      goals_.cancel(t);
      follower_.halt();
      return MissionEffect::kHeld;
    case MissionCommandKind::kResume: {
      const bool normal =
          !holding_ && !goals_.off_route() && !goals_.cancelled() && follower_.speed_scale() == 1.0;
      follower_.set_speed_scale(1.0);
      if (normal) return MissionEffect::kNoChange;
      holding_ = false;
      goals_.send_route_goal(t, X_MB_now);
      return MissionEffect::kResumedRoute;
    }
    case MissionCommandKind::kSlowDown:
      if (follower_.speed_scale() == command.speed_scale) return MissionEffect::kNoChange;
      follower_.set_speed_scale(command.speed_scale);
      return MissionEffect::kSpeedScaled;
    case MissionCommandKind::kReplan:
      if (holding_) return MissionEffect::kIgnoredHeld;
      if (goals_.off_route() && goals_.status() == GoalStatus::kSucceeded) {
        return MissionEffect::kIgnoredNoGoal;
      }
      goals_.resend(t, X_MB_now);
      return MissionEffect::kGoalResent;
    case MissionCommandKind::kGoTo: {
      const Pose2& current = goals_.goal_pose();
      const bool same_goal = goals_.off_route() && !goals_.cancelled() &&
                             current.x == command.goal.x && current.y == command.goal.y;
      if (same_goal && !holding_) return MissionEffect::kNoChange;
      holding_ = false;
      goals_.send_off_route_goal(t, X_MB_now, command.goal);
      return MissionEffect::kGoalSent;
    }
  }
  return MissionEffect::kNoChange;
}

void NavigationStack::run_controller(std::int64_t now_ns, std::vector<robots::TopicMessage>& out) {
  const double t = seconds(now_ns);
  const Pose2 X_MB_now = X_MB();
  while (!pending_commands_.empty()) {
    const MissionEffect effect = carry_out(pending_commands_.front(), t, X_MB_now);
    mission_events_.push_back({t, std::move(pending_commands_.front()), effect});
    pending_commands_.pop_front();
  }
  goals_.update(t, X_MB_now);
  // Every result since the last tick: a command may end a goal (PREEMPTED) in the same tick
  // as the goal manager ends another.
  for (; seen_result_sequence_ < goals_.result_sequence(); ++seen_result_sequence_) {
    const GoalEvent& e = goals_.events()[seen_result_sequence_];
    robots::MoveBaseActionResult result;
    result.header = {result_seq_++, now_ns, ""};
    result.status.goal_id.id = e.goal_id;
    result.status.status = static_cast<std::uint8_t>(e.status);
    result.status.text = goal_status_name(e.status);
    emit(out, robots::topics::kMoveBaseResult, now_ns, result);
    follower_.set_path({});
  }
  if (goals_.goal_sequence() != seen_goal_sequence_) {
    seen_goal_sequence_ = goals_.goal_sequence();
    const Pose2& goal = goals_.goal_pose();
    PlannedPath path = planner_.plan(X_MB_now, goal, seed_ + seen_goal_sequence_);
    if (!path.found) {
      // Drive at the goal directly: move_base would re-plan; the goal manager aborts on no
      // progress.
      ++plans_failed_;
      path.poses = {X_MB_now, goal};
    }
    follower_.set_path(path.poses);
    robots::PoseStamped current;
    current.header = {goal_seq_++, now_ns, "map"};
    current.pose = to_pose(goal);
    emit(out, robots::topics::kMoveBaseCurrentGoal, now_ns, current);
  }
  const double dt = 1.0 / config_.controller_rate;
  // Between an abort and its retry the path is empty, so the follower brakes to rest.
  // A hold sends zero: move_base's cmd_vel after a cancel.
  const VelocityCommand cmd = holding_ ? VelocityCommand{} : follower_.compute(X_MB_now, dt);
  robots::Twist twist;
  twist.linear.x = cmd.linear_x;
  twist.angular.z = cmd.angular_z;
  emit(out, robots::topics::kCmdVel, now_ns, twist);
  emit(out, robots::topics::kVelocityControllerCmdVel, now_ns, twist);
  velocity_controller_.set_cmd_vel(t, cmd.linear_x, cmd.angular_z);
  if (goals_.status() == GoalStatus::kActive) {
    robots::MoveBaseActionFeedback feedback;
    feedback.header = {feedback_seq_++, now_ns, ""};
    feedback.status = goal_status_message();
    feedback.base_position.header = {feedback.header.seq, now_ns, "map"};
    feedback.base_position.pose = to_pose(X_MB_now);
    emit(out, robots::topics::kMoveBaseFeedback, now_ns, feedback);
  }
}

void NavigationStack::publish_status(std::int64_t now_ns, std::vector<robots::TopicMessage>& out) {
  if (goals_.goal_id().empty()) return;
  robots::GoalStatusArray m;
  m.header = {status_seq_++, now_ns, ""};
  m.status_list.push_back(goal_status_message());
  emit(out, robots::topics::kMoveBaseStatus, now_ns, m);
}

void NavigationStack::publish_diagnostics(std::int64_t now_ns,
                                          std::vector<robots::TopicMessage>& out) {
  robots::DiagnosticArray m;
  m.header = {diagnostics_seq_++, now_ns, ""};
  auto topic_status = [&](const char* name, std::int64_t last_ns) {
    robots::DiagnosticStatus s;
    s.name = std::string("jackal_node: ") + name + " topic";
    s.hardware_id = "jackal";
    const double age = last_ns < 0 ? seconds(now_ns) : seconds(now_ns - last_ns);
    const bool stale = age > config_.stale_after;
    s.level = stale ? robots::DiagnosticStatus::kError : robots::DiagnosticStatus::kOk;
    s.message = stale ? "No data" : "OK";
    s.values.push_back({"seconds_since_last_message", number_text(age)});
    m.status.push_back(s);
  };
  topic_status(robots::topics::kFeedback, last_feedback_ns_);
  topic_status(robots::topics::kImu, last_imu_ns_);
  topic_status(robots::topics::kScan, last_scan_ns_);

  robots::DiagnosticStatus loc;
  loc.name = "localisation: scan matching";
  loc.hardware_id = "jackal";
  const bool lost = localiser_.consecutive_failures() > 10;
  loc.level = lost ? robots::DiagnosticStatus::kWarn : robots::DiagnosticStatus::kOk;
  loc.message = lost ? "Scans do not match the map" : "OK";
  loc.values.push_back({"consecutive_failures", std::to_string(localiser_.consecutive_failures())});
  loc.values.push_back({"inliers", std::to_string(localiser_.last_match().inliers)});
  m.status.push_back(loc);

  robots::DiagnosticStatus ekf;
  ekf.name = "ekf_localization: covariance";
  ekf.hardware_id = "jackal";
  const auto& c = ekf_.state().covariance;
  ekf.level = robots::DiagnosticStatus::kOk;
  ekf.message = "OK";
  ekf.values.push_back({"position_variance", number_text(c(0, 0) + c(1, 1))});
  ekf.values.push_back({"yaw_variance", number_text(c(2, 2))});
  ekf.values.push_back({"rejected_measurements", std::to_string(ekf_.rejected_measurements())});
  m.status.push_back(ekf);
  emit(out, robots::topics::kDiagnostics, now_ns, m);
}

}  // namespace faultbench::sim::nav
