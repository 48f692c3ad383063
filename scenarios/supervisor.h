#pragma once
// The hook that closes the loop: a supervisor (the online diagnoser, or a test script) watches
// the run's telemetry as it is published, may publish messages of its own, and recommends
// actions that the runner hands to the robot's mission. docs/diagnosis.md gives the timing.

#include <optional>
#include <vector>

#include "diagnosis/diagnosis_event.h"
#include "robots/messages.h"

namespace faultbench::scenarios {

// Implemented by whoever supervises a run. The runner calls it from its one thread, in
// simulated time; every call is deterministic if the implementation is.
class Supervisor {
 public:
  virtual ~Supervisor();

  // Every message as published on the bus, in order (the recorder's stream, the supervisor's
  // own outputs included), except the simulator's ground truth, which it never sees.
  virtual void on_message(const robots::TopicMessage& msg) = 0;
  // Called after each physics step: messages to publish now, stamped by the supervisor no later
  // than the last message it saw. They are recorded like every topic; never ground_truth. A
  // diagnosis goes on `diagnostics` as a DiagnosticArray beside the robot's own, its statuses
  // named with robots::kDiagnoserStatusPrefix so that it is told from them.
  virtual std::vector<robots::TopicMessage> take_outputs() = 0;
  // Called after take_outputs: the action to carry out, if any (at most one per physics step).
  // The navigation stack carries it out at its next controller tick.
  virtual std::optional<diagnosis::Action> take_action() = 0;
};

}  // namespace faultbench::scenarios
