#include "diagnosis/diagnosis_event.h"

namespace faultbench::diagnosis {

std::string_view action_name(Action action) {
  switch (action) {
    case Action::kContinue:
      return "continue";
    case Action::kSlowDown:
      return "slow_down";
    case Action::kChangePlan:
      return "change_plan";
    case Action::kReturnToEmergencyWaypoint:
      return "return_to_emergency_waypoint";
    case Action::kStop:
      return "stop";
  }
  return "?";
}

}  // namespace faultbench::diagnosis
