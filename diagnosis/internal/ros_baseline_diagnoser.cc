#include "diagnosis/internal/ros_baseline_diagnoser.h"

#include <utility>

namespace faultbench::diagnosis::internal {

RosBaselineDiagnoser::RosBaselineDiagnoser(RosBaselineConfig config)
    : monitor_(std::move(config)) {}

std::string_view RosBaselineDiagnoser::name() const { return RosBaseline::kDiagnoserName; }

std::vector<DiagnosisEvent> RosBaselineDiagnoser::on_message(const robots::TopicMessage& msg) {
  // The robot's own jackal_node array is the monitor's output in ROS, not its input.
  if (msg.topic == "diagnostics") return {};
  const auto start = std::chrono::steady_clock::now();
  return account(monitor_.on_message(msg), start);
}

std::vector<DiagnosisEvent> RosBaselineDiagnoser::advance_to(std::int64_t time_ns) {
  const auto start = std::chrono::steady_clock::now();
  return account(monitor_.advance_to(time_ns), start);
}

std::vector<robots::TopicMessage> RosBaselineDiagnoser::take_published() {
  return monitor_.take_published();
}

const std::vector<double>& RosBaselineDiagnoser::tick_seconds() const { return tick_seconds_; }

std::vector<DiagnosisEvent> RosBaselineDiagnoser::account(
    std::vector<DiagnosisEvent> events, std::chrono::steady_clock::time_point start) {
  pending_seconds_ +=
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (!events.empty()) {
    const double each = pending_seconds_ / static_cast<double>(events.size());
    for (std::size_t i = 0; i < events.size(); ++i) tick_seconds_.push_back(each);
    pending_seconds_ = 0.0;
  }
  return events;
}

}  // namespace faultbench::diagnosis::internal
