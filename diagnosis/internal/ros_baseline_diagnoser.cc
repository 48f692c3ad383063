#include "diagnosis/internal/ros_baseline_diagnoser.h"

#include <utility>

namespace faultbench::diagnosis::internal {

RosBaselineDiagnoser::RosBaselineDiagnoser(RosBaselineConfig config)
    : monitor_(std::move(config)) {}

std::string_view RosBaselineDiagnoser::name() const { return RosBaseline::kDiagnoserName; }

std::vector<DiagnosisEvent> RosBaselineDiagnoser::on_message(const robots::TopicMessage& msg) {
  // The robot's own jackal_node array is the monitor's output in ROS, not its input.
  if (msg.topic == "diagnostics") return {};
  if (!monitor_.tick_due_before(msg.time_ns)) return monitor_.on_message(msg);
  const base::Stopwatch stopwatch;
  return account(monitor_.on_message(msg), stopwatch);
}

std::vector<DiagnosisEvent> RosBaselineDiagnoser::advance_to(std::int64_t time_ns) {
  if (!monitor_.tick_due_by(time_ns)) return {};
  const base::Stopwatch stopwatch;
  return account(monitor_.advance_to(time_ns), stopwatch);
}

std::vector<robots::TopicMessage> RosBaselineDiagnoser::take_published() {
  return monitor_.take_published();
}

const std::vector<base::CpuWallSeconds>& RosBaselineDiagnoser::tick_times() const {
  return tick_times_;
}

std::vector<DiagnosisEvent> RosBaselineDiagnoser::account(std::vector<DiagnosisEvent> events,
                                                          const base::Stopwatch& stopwatch) {
  const base::CpuWallSeconds spent = stopwatch.elapsed();
  const auto n = static_cast<double>(events.size());
  for (std::size_t i = 0; i < events.size(); ++i) {
    tick_times_.push_back({spent.cpu / n, spent.wall / n});
  }
  return events;
}

}  // namespace faultbench::diagnosis::internal
