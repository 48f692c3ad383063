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

std::vector<const DiagnosisEvent*> diagnosis_changes(const std::vector<DiagnosisEvent>& events) {
  std::vector<const DiagnosisEvent*> out;
  const DiagnosisEvent* before = nullptr;
  for (const DiagnosisEvent& e : events) {
    if (before == nullptr || before->fault_class != e.fault_class ||
        before->component != e.component || before->action != e.action) {
      out.push_back(&e);
    }
    before = &e;
  }
  return out;
}

}  // namespace faultbench::diagnosis
