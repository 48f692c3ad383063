#pragma once
// The interface every online diagnoser the bench compares implements (two_tier, ml_only,
// kb_only, ros_baseline): fed telemetry one message at a time, it closes ticks on the message
// clock and returns one DiagnosisEvent per closed tick, so the live simulator and a recorded run
// drive it through the same calls and the scorer judges every diagnoser alike.

#include <cstdint>
#include <string_view>
#include <vector>

#include "base/stopwatch.h"
#include "diagnosis/diagnosis_event.h"
#include "robots/messages.h"

namespace faultbench::diagnosis {

class Diagnoser {
 public:
  virtual ~Diagnoser();

  // two_tier, ml_only, kb_only or ros_baseline: DiagnosisEvent::diagnoser of its events.
  virtual std::string_view name() const = 0;
  // Takes one message; returns the events of the ticks it closed, one per tick, in time order.
  // Telemetry faults (gaps, NaN, late stamps) are symptoms, never errors.
  virtual std::vector<DiagnosisEvent> on_message(const robots::TopicMessage& msg) = 0;
  // Closes every tick at or before time_ns (the end of a run, or a silent stretch).
  virtual std::vector<DiagnosisEvent> advance_to(std::int64_t time_ns) = 0;
  // Messages to publish since the last call (its DiagnosticArray per tick), for the bus.
  virtual std::vector<robots::TopicMessage> take_published() = 0;
  // The thread CPU and wall time spent on each closed tick so far, for the scorer.
  virtual const std::vector<base::CpuWallSeconds>& tick_times() const = 0;
};

}  // namespace faultbench::diagnosis
