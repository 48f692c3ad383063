#include "sim/nav/mission_command.h"

namespace faultbench::sim::nav {

const char* mission_command_name(MissionCommandKind kind) {
  switch (kind) {
    case MissionCommandKind::kResume:
      return "resume";
    case MissionCommandKind::kSlowDown:
      return "slow_down";
    case MissionCommandKind::kReplan:
      return "replan";
    case MissionCommandKind::kGoTo:
      return "go_to";
    case MissionCommandKind::kStop:
      return "stop";
  }
  return "unknown";
}

const char* mission_effect_name(MissionEffect effect) {
  switch (effect) {
    case MissionEffect::kNoChange:
      return "no_change";
    case MissionEffect::kHeld:
      return "held";
    case MissionEffect::kResumedRoute:
      return "resumed_route";
    case MissionEffect::kSpeedScaled:
      return "speed_scaled";
    case MissionEffect::kGoalResent:
      return "goal_resent";
    case MissionEffect::kGoalSent:
      return "goal_sent";
    case MissionEffect::kIgnoredHeld:
      return "ignored_held";
    case MissionEffect::kIgnoredNoGoal:
      return "ignored_no_goal";
  }
  return "unknown";
}

}  // namespace faultbench::sim::nav
