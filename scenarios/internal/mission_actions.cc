#include "scenarios/internal/mission_actions.h"

namespace faultbench::scenarios::internal {

sim::nav::MissionCommand mission_command(diagnosis::Action action, const MissionSpec& mission) {
  using sim::nav::MissionCommand;
  switch (action) {
    case diagnosis::Action::kContinue:
      return MissionCommand::resume();
    case diagnosis::Action::kSlowDown:
      return MissionCommand::slow_down(mission.slow_down_scale);
    case diagnosis::Action::kChangePlan:
      return MissionCommand::replan();
    case diagnosis::Action::kReturnToEmergencyWaypoint: {
      const Waypoint& e = mission.emergency_waypoint;
      return MissionCommand::go_to(e.name, {e.x, e.y, 0.0});
    }
    case diagnosis::Action::kStop:
      return MissionCommand::stop();
  }
  return MissionCommand::resume();
}

}  // namespace faultbench::scenarios::internal
