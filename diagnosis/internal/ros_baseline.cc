#include "diagnosis/internal/ros_baseline.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string_view>
#include <type_traits>
#include <utility>

#include "base/check.h"
#include "base/sim_time.h"

namespace faultbench::diagnosis::internal {
namespace {

using robots::DiagnosticStatus;

std::string number(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.6g", value);
  return text;
}

// How serious a level is: STALE and ERROR both mean the item cannot be trusted.
int severity(std::uint8_t level) {
  switch (level) {
    case DiagnosticStatus::kOk:
      return 0;
    case DiagnosticStatus::kWarn:
      return 1;
    default:
      return 2;
  }
}

std::string_view level_name(std::uint8_t level) {
  switch (level) {
    case DiagnosticStatus::kOk:
      return "OK";
    case DiagnosticStatus::kWarn:
      return "WARN";
    case DiagnosticStatus::kError:
      return "ERROR";
    default:
      return "STALE";
  }
}

// The level of value against a threshold, and why.
std::pair<std::uint8_t, std::string> judge(double value, const Threshold& t,
                                           std::string_view what) {
  if (!std::isfinite(value))
    return {DiagnosticStatus::kError, std::string(what).append(" not a number.")};
  if (value < t.error_below)
    return {DiagnosticStatus::kError, std::string(what).append(" critically low.")};
  if (value > t.error_above)
    return {DiagnosticStatus::kError, std::string(what).append(" critically high.")};
  if (value < t.warn_below) return {DiagnosticStatus::kWarn, std::string(what).append(" low.")};
  if (value > t.warn_above) return {DiagnosticStatus::kWarn, std::string(what).append(" high.")};
  return {DiagnosticStatus::kOk, std::string(what).append(" OK.")};
}

// Keeps the worse of two verdicts (the first on a tie).
void worsen(std::pair<std::uint8_t, std::string>& verdict,
            std::pair<std::uint8_t, std::string> other) {
  if (severity(other.first) > severity(verdict.first)) verdict = std::move(other);
}

// A status with the diagnosis it stands for, if it is not OK.
}  // namespace

struct RosBaseline::Finding {
  DiagnosticStatus status;
  std::string fault_class;
  std::string component;
};

RosBaseline::RosBaseline(RosBaselineConfig config)
    : config_(std::move(config)),
      period_ns_(base::nanoseconds(config_.tick_period_s)),
      topic_states_(config_.topics.size()) {
  FB_CHECK(period_ns_ > 0);
  for (const TopicRateCheck& check : config_.topics) FB_CHECK(check.window_ticks >= 1);
}

std::vector<DiagnosisEvent> RosBaseline::on_message(const robots::TopicMessage& message) {
  std::vector<DiagnosisEvent> events;
  if (!start_ns_) {
    start_ns_ = message.time_ns;
    next_tick_ns_ = message.time_ns + period_ns_;
    for (TopicState& state : topic_states_) state.history.emplace_back(message.time_ns, 0);
  }
  while (next_tick_ns_ < message.time_ns) {
    events.push_back(evaluate(next_tick_ns_));
    next_tick_ns_ += period_ns_;
  }
  // Out-of-order messages count at the clock: the monitor never goes back in time.
  const std::int64_t time_ns = std::max(message.time_ns, next_tick_ns_ - period_ns_);
  for (std::size_t i = 0; i < config_.topics.size(); ++i) {
    if (config_.topics[i].topic != message.topic) continue;
    TopicState& state = topic_states_[i];
    ++state.count;
    state.last_ns = time_ns;
    // Messages at the start instant belong to the window's base, as a rate counts intervals.
    if (time_ns <= *start_ns_) state.history.front().second = state.count;
  }
  if (const auto* status = std::get_if<robots::Status>(&message.message)) last_status_ = *status;
  if (const auto* feedback = std::get_if<robots::Feedback>(&message.message)) {
    last_feedback_ = *feedback;
  }
  return events;
}

std::vector<DiagnosisEvent> RosBaseline::advance_to(std::int64_t time_ns) {
  std::vector<DiagnosisEvent> events;
  if (!start_ns_) return events;
  while (next_tick_ns_ <= time_ns) {
    events.push_back(evaluate(next_tick_ns_));
    next_tick_ns_ += period_ns_;
  }
  return events;
}

std::vector<robots::TopicMessage> RosBaseline::take_published() {
  std::vector<robots::TopicMessage> messages;
  messages.swap(published_);
  return messages;
}

DiagnosisEvent RosBaseline::evaluate(std::int64_t tick_ns) {
  std::vector<Finding> findings;
  add_topic_findings(tick_ns, findings);
  add_power_findings(findings);
  add_driver_findings(findings);
  return conclude(tick_ns, findings);
}

// Topic rates (diagnostic_updater FrequencyStatus) and staleness (aggregator timeout).
void RosBaseline::add_topic_findings(std::int64_t tick_ns, std::vector<Finding>& findings) {
  const double stale_ns = config_.stale_timeout_s * base::kNsPerS;
  for (std::size_t i = 0; i < config_.topics.size(); ++i) {
    const TopicRateCheck& check = config_.topics[i];
    TopicState& state = topic_states_[i];
    const auto [base_ns, base_count] = state.history.front();
    const std::int64_t events = state.count - base_count;
    const double window_s = base::seconds(tick_ns - base_ns);
    const double hz = static_cast<double>(events) / window_s;
    const std::int64_t since_ns = tick_ns - (state.last_ns >= 0 ? state.last_ns : *start_ns_);
    state.history.emplace_back(tick_ns, state.count);
    while (static_cast<int>(state.history.size()) > check.window_ticks) state.history.pop_front();

    Finding finding;
    DiagnosticStatus& status = finding.status;
    status.name = std::string("jackal_node: ").append(check.topic).append(" topic status");
    status.hardware_id = check.component;
    if (static_cast<double>(since_ns) > stale_ns) {
      status.level = DiagnosticStatus::kStale;
      status.message = "No message within the stale timeout.";
    } else if (events == 0) {
      status.level = DiagnosticStatus::kError;
      status.message = "No events recorded.";
    } else if (hz < check.min_hz * (1.0 - check.tolerance)) {
      status.level = DiagnosticStatus::kWarn;
      status.message = "Frequency too low.";
    } else if (hz > check.max_hz * (1.0 + check.tolerance)) {
      status.level = DiagnosticStatus::kWarn;
      status.message = "Frequency too high.";
    } else {
      status.level = DiagnosticStatus::kOk;
      status.message = "Desired frequency met";
    }
    status.values = {{"Events in window", std::to_string(events)},
                     {"Events since startup", std::to_string(state.count)},
                     {"Duration of window (s)", number(window_s)},
                     {"Actual frequency (Hz)", number(hz)},
                     {"Minimum acceptable frequency (Hz)", number(check.min_hz)},
                     {"Maximum acceptable frequency (Hz)", number(check.max_hz)},
                     {"Seconds since last message", number(base::seconds(since_ns))}};
    finding.fault_class = check.fault_class;
    finding.component = check.component;
    findings.push_back(std::move(finding));
  }
}

// Battery and total current from `status` (jackal_base batteryDiagnostics, currentDiagnostics).
void RosBaseline::add_power_findings(std::vector<Finding>& findings) const {
  Finding battery{{DiagnosticStatus::kOk, "jackal_node: Battery", "No status yet.", "battery", {}},
                  "AbNormalPower",
                  "battery"};
  Finding current{
      {DiagnosticStatus::kOk, "jackal_node: Current consumption", "No status yet.", "battery", {}},
      "AbNormalPower",
      "battery"};
  if (last_status_) {
    auto verdict = judge(last_status_->measured_battery, config_.battery_v, "Battery voltage");
    battery.status.level = verdict.first;
    battery.status.message = std::move(verdict.second);
    battery.status.values = {{"Battery Voltage (V)", number(last_status_->measured_battery)}};
    verdict = judge(last_status_->total_current, config_.total_current_a, "Current draw");
    current.status.level = verdict.first;
    current.status.message = std::move(verdict.second);
    current.status.values = {{"Drive current (A)", number(last_status_->drive_current)},
                             {"Total current (A)", number(last_status_->total_current)}};
  }
  findings.push_back(std::move(battery));
  findings.push_back(std::move(current));
}

// The motor drivers from `feedback`: current, temperatures, the driver's fault flag.
void RosBaseline::add_driver_findings(std::vector<Finding>& findings) const {
  const char* sides[2] = {"left", "right"};
  int troubled_sides = 0;
  std::size_t first_driver = findings.size();
  for (int side = 0; side < 2; ++side) {
    Finding driver;
    driver.status.name = std::string("jackal_node: ").append(sides[side]).append(" motor driver");
    driver.component = std::string(sides[side]).append("_motor");
    driver.status.hardware_id = driver.component;
    driver.status.message = "No feedback yet.";
    if (last_feedback_) {
      const robots::DriveFeedback& d = last_feedback_->drivers[static_cast<std::size_t>(side)];
      auto verdict = judge(d.current, config_.motor_current_a, "Motor current");
      worsen(verdict, judge(d.motor_temperature, config_.motor_temperature_c, "Motor temperature"));
      worsen(verdict,
             judge(d.bridge_temperature, config_.bridge_temperature_c, "Bridge temperature"));
      if (d.driver_fault) verdict = {DiagnosticStatus::kError, "Motor driver fault."};
      driver.status.level = verdict.first;
      driver.status.message = std::move(verdict.second);
      driver.status.values = {{"Current (A)", number(d.current)},
                              {"Motor temperature (C)", number(d.motor_temperature)},
                              {"Bridge temperature (C)", number(d.bridge_temperature)},
                              {"Driver fault", d.driver_fault ? "true" : "false"}};
      if (verdict.first != DiagnosticStatus::kOk) ++troubled_sides;
    }
    findings.push_back(std::move(driver));
  }
  // One side working too hard is drag on that side (a tyre); both at once, a blocked robot.
  for (std::size_t i = first_driver; i < findings.size(); ++i) {
    findings[i].fault_class = troubled_sides == 2 ? "AbNormalUnseenObstacle" : "AbNormalFlatyre";
  }
}

// Publish, and conclude from the worst finding (the first of equals, topics first).
DiagnosisEvent RosBaseline::conclude(std::int64_t tick_ns, const std::vector<Finding>& findings) {
  last_diagnostics_ = robots::DiagnosticArray{};
  last_diagnostics_.header.seq = seq_++;
  last_diagnostics_.header.stamp_ns = tick_ns;
  const Finding* worst = nullptr;
  for (const Finding& finding : findings) {
    last_diagnostics_.status.push_back(finding.status);
    if (severity(finding.status.level) > 0 &&
        (!worst || severity(finding.status.level) > severity(worst->status.level))) {
      worst = &finding;
    }
  }
  published_.push_back(robots::TopicMessage{"diagnostics", tick_ns, last_diagnostics_});

  DiagnosisEvent event;
  event.time = base::seconds(tick_ns);
  event.diagnoser = kDiagnoserName;
  if (!worst) {
    event.confidence = 1.0;
    return event;
  }
  const bool severe = severity(worst->status.level) == 2;
  event.fault_class = worst->fault_class;
  event.component = worst->component;
  event.action = severe ? Action::kStop : Action::kSlowDown;
  event.confidence = severe ? 1.0 : 0.5;
  event.rules.push_back(
      std::string(worst->status.name).append(" ").append(level_name(worst->status.level)));
  for (const Finding& finding : findings) {
    if (severity(finding.status.level) == 0) continue;
    event.facts.push_back(std::string(finding.status.name)
                              .append(": ")
                              .append(level_name(finding.status.level))
                              .append(" ")
                              .append(finding.status.message));
  }
  return event;
}

}  // namespace faultbench::diagnosis::internal
