#pragma once
// What a diagnoser says, tick by tick: the fault it sees, the component at fault, what the
// robot should do, how sure it is, and the rules and facts that led it there. Every diagnoser
// the bench compares (two-tier, ML only, KB only, the ROS diagnostics baseline) speaks this form,
// so one scorer judges them all against the ground truth.

#include <string>
#include <string_view>
#include <vector>

namespace faultbench::diagnosis {

// The class of a row or a diagnosis: the reference experiment's labels.
inline constexpr const char* kNormal = "Normal";
// "AbNormal" + the fault's label (sim::fault_label): AbNormalFlatyre, AbNormalImuIntercept, ...
inline constexpr const char* kAbNormalPrefix = "AbNormal";

// What the diagnosis asks the mission to do, mildest first.
enum class Action : unsigned char {
  kContinue,                   // nothing to do, or a fault the mission can ride through
  kSlowDown,                   // drive on at reduced speed
  kChangePlan,                 // replan (for example around an obstacle, or without a sensor)
  kReturnToEmergencyWaypoint,  // abandon the route, drive to the emergency waypoint
  kStop,                       // stop where it stands
};

// "continue", "slow_down", "change_plan", "return_to_emergency_waypoint", "stop".
std::string_view action_name(Action action);

// One diagnosis at one tick.
struct DiagnosisEvent {
  double time = 0.0;                  // s of simulated time
  std::string diagnoser;              // two_tier, ml_only, kb_only, ros_baseline
  std::string fault_class = kNormal;  // Normal or AbNormal<Label>
  std::string component;              // the Jackal ontology's local name: front_right_wheel, ...
  Action action = Action::kContinue;
  double confidence = 0.0;               // 0..1
  bool intermittent = false;             // the fault comes and goes (the mission may continue)
  std::vector<std::string> cause_chain;  // e.g. deflated_front_right_tyre, odometry_drift, ...
  std::vector<std::string> rules;        // the rules that concluded it
  std::vector<std::string> facts;        // the facts they matched, as text
};

// The events where a diagnoser's class, component or action changes, its first one included:
// what a person reads of a run, and what the results database keeps.
std::vector<const DiagnosisEvent*> diagnosis_changes(const std::vector<DiagnosisEvent>& events);

}  // namespace faultbench::diagnosis
