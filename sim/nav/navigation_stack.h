#pragma once
// The robot's onboard software, wired as on a Jackal: the velocity controller (wheel odometry
// and cmd_vel -> cmd_drive), the EKF (odometry/filtered), the localiser (amcl_pose, map->odom),
// move_base (global planner, local controller, actionlib status) and the mission that sends the
// square's waypoints in turn, taking mission commands from a supervisor. It only sees messages
// and commands, never the simulator.

#include <cstdint>
#include <deque>
#include <string>
#include <vector>

#include "robots/messages.h"
#include "sim/nav/known_map.h"
#include "sim/nav/mission_command.h"
#include "sim/nav/navigation_config.h"

namespace faultbench::sim::nav {

class NavigationStack {
 public:
  // map: what the robot knows; waypoints: WP1..WPn (map); X_MB0: the start pose it is told
  // (as AMCL's initial pose); X_BL: the lidar's mount on the base; seed: the planner's stream.
  NavigationStack(const NavigationConfig& config, const KnownMap& map, std::vector<Pose2> waypoints,
                  const Pose2& X_MB0, const Pose2& X_BL, std::uint64_t seed);

  // Takes a sensor message (feedback, imu/data, scan); other topics are ignored. Messages
  // derived from it (wheel odometry, amcl_pose) are appended to out.
  void on_message(const robots::TopicMessage& msg, std::vector<robots::TopicMessage>& out);
  // Runs whatever is due at now_ns and appends what it publishes to out.
  void tick(std::int64_t now_ns, std::vector<robots::TopicMessage>& out);

  // Queues a mission command; it is carried out at the next controller tick (within
  // 1 / controller_rate of simulated time), in the order given, and logged in mission_events().
  void command(MissionCommand command);
  // Every command carried out, with what it did.
  const std::vector<MissionEvent>& mission_events() const { return mission_events_; }
  // True while a stop holds zero cmd_drive.
  bool holding() const { return holding_; }

  // The latest wheel command (what the velocity controller sends to the MCU).
  const robots::Drive& cmd_drive() const { return cmd_drive_; }
  // The robot's estimate of its pose in the map: X_MO (localiser) * X_OB (EKF).
  Pose2 X_MB() const;
  const GoalManager& goals() const { return goals_; }
  const Ekf& ekf() const { return ekf_; }

 private:
  void on_feedback(std::int64_t t_ns, const robots::Feedback& m,
                   std::vector<robots::TopicMessage>& out);
  void on_imu(std::int64_t t_ns, const robots::Imu& m);
  void on_scan(std::int64_t t_ns, const robots::LaserScan& m,
               std::vector<robots::TopicMessage>& out);
  void run_controller(std::int64_t now_ns, std::vector<robots::TopicMessage>& out);
  MissionEffect carry_out(const MissionCommand& command, double t, const Pose2& X_MB_now);
  void publish_status(std::int64_t now_ns, std::vector<robots::TopicMessage>& out);
  void publish_diagnostics(std::int64_t now_ns, std::vector<robots::TopicMessage>& out);
  void publish_filtered(std::int64_t now_ns, std::vector<robots::TopicMessage>& out);
  robots::GoalStatus goal_status_message() const;

  NavigationConfig config_;
  GlobalPlanner planner_;
  PathFollower follower_;
  GoalManager goals_;
  DiffDriveController velocity_controller_;
  Ekf ekf_;
  MapLocaliser localiser_;
  Pose2 X_BL_;
  std::uint64_t seed_;
  robots::Drive cmd_drive_;
  std::deque<MissionCommand> pending_commands_;
  std::vector<MissionEvent> mission_events_;
  bool holding_ = false;

  std::int64_t next_ekf_ns_ = 0, next_controller_ns_ = 0, next_drive_ns_ = 0, next_status_ns_ = 0,
               next_diagnostics_ns_ = 0;
  std::uint64_t seen_goal_sequence_ = 0, seen_result_sequence_ = 0;
  std::uint32_t odom_seq_ = 0, filtered_seq_ = 0, amcl_seq_ = 0, status_seq_ = 0, goal_seq_ = 0,
                feedback_seq_ = 0, result_seq_ = 0, diagnostics_seq_ = 0;
  // Last arrival (ns) of each input topic, for the frequency diagnostics; -1: never.
  std::int64_t last_feedback_ns_ = -1, last_imu_ns_ = -1, last_scan_ns_ = -1;
  std::int64_t last_valid_scan_ns_ = -1;
  int plans_failed_ = 0;
};

}  // namespace faultbench::sim::nav
