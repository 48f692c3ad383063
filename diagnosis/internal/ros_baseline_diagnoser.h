#pragma once
// The stock-ROS baseline monitor as a Diagnoser (name ros_baseline), so the campaign scores it
// exactly as the two-tier diagnoser: the same messages in, one event per closed tick out, and
// the thread CPU and wall time of each tick.

#include <vector>

#include "base/stopwatch.h"

#include "diagnosis/diagnoser.h"
#include "diagnosis/internal/ros_baseline.h"

namespace faultbench::diagnosis::internal {

class RosBaselineDiagnoser : public Diagnoser {
 public:
  explicit RosBaselineDiagnoser(RosBaselineConfig config = {});

  std::string_view name() const override;
  std::vector<DiagnosisEvent> on_message(const robots::TopicMessage& msg) override;
  std::vector<DiagnosisEvent> advance_to(std::int64_t time_ns) override;
  std::vector<robots::TopicMessage> take_published() override;
  const std::vector<base::CpuWallSeconds>& tick_times() const override;

 private:
  // A tick's time is the time of the call that evaluates it (with the one message that call
  // takes in), shared evenly among the ticks one call evaluates. The calls in between, which
  // only take a message in, are not timed: the thread's CPU clock is a system call, and reading
  // it twice per message cost more than the messages did (docs/performance.md).
  std::vector<DiagnosisEvent> account(std::vector<DiagnosisEvent> events,
                                      const base::Stopwatch& stopwatch);

  RosBaseline monitor_;
  std::vector<base::CpuWallSeconds> tick_times_;
};

}  // namespace faultbench::diagnosis::internal
