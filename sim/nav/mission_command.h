#pragma once
// What a supervisor (an operator, a diagnoser) may tell the robot's mission while it drives:
// stop and hold, resume the route, slow down, replan now, or drive to a given pose and stop
// there. The navigation stack carries a command out at its next controller tick and logs what
// it did to the mission. docs/navigation.md describes each command's effect.

#include <cstdint>
#include <string>
#include <utility>

#include "sim/nav/pose2.h"

namespace faultbench::sim::nav {

enum class MissionCommandKind : std::uint8_t {
  kResume,    // back to normal: full speed, the route, no hold
  kSlowDown,  // scale the follower's speed limits; the goal is left alone
  kReplan,    // re-send the current goal now, so it is planned afresh from where the robot is
  kGoTo,      // preempt the route, drive to `goal` and stop there
  kStop,      // preempt the goal and hold zero cmd_drive until a resume or a go-to
};

// "resume", "slow_down", "replan", "go_to", "stop".
const char* mission_command_name(MissionCommandKind kind);

struct MissionCommand {
  MissionCommandKind kind = MissionCommandKind::kResume;
  double speed_scale = 1.0;  // kSlowDown: fraction (0, 1] of the follower's speed limits
  std::string goal_name;     // kGoTo: the pose's name, for logs and summaries
  Pose2 goal;                // kGoTo: X_MG, map frame

  static MissionCommand resume() { return {}; }
  static MissionCommand stop() { return {MissionCommandKind::kStop, 1.0, {}, {}}; }
  static MissionCommand replan() { return {MissionCommandKind::kReplan, 1.0, {}, {}}; }
  static MissionCommand slow_down(double scale) {
    return {MissionCommandKind::kSlowDown, scale, {}, {}};
  }
  static MissionCommand go_to(std::string name, const Pose2& X_MG) {
    return {MissionCommandKind::kGoTo, 1.0, std::move(name), X_MG};
  }
};

// What a command did, once carried out.
enum class MissionEffect : std::uint8_t {
  kNoChange,       // the mission already was as asked (repeated commands are idempotent)
  kHeld,           // goal preempted (if one was active), zero cmd_drive held
  kResumedRoute,   // the route's current goal re-sent, speed limits restored
  kSpeedScaled,    // speed limits changed
  kGoalResent,     // the current goal preempted and re-sent: a fresh plan from the robot's pose
  kGoalSent,       // the route preempted, a goal sent to the commanded pose
  kIgnoredHeld,    // a replan while holding: nothing to plan
  kIgnoredNoGoal,  // a replan with no goal to pursue (arrived at a go-to pose)
};

// "no_change", "held", "resumed_route", "speed_scaled", "goal_resent", "goal_sent",
// "ignored_held", "ignored_no_goal".
const char* mission_effect_name(MissionEffect effect);

// A command as carried out.
struct MissionEvent {
  double stamp = 0.0;  // s, the controller tick that carried it out
  MissionCommand command;
  MissionEffect effect = MissionEffect::kNoChange;
};

}  // namespace faultbench::sim::nav
