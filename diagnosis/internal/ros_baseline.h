#pragma once
// The stock-ROS baseline: the diagnostics a Jackal runs today (jackal_base's diagnostic updater
// under a diagnostic_aggregator with 5 s timeouts), fed the telemetry one message at a time and
// evaluated at 1 Hz on the message clock. It checks topic rates (diagnostic_updater's
// FrequencyStatus), staleness (the aggregator's timeout) and thresholds on battery, currents and
// temperatures, publishes a diagnostic_msgs/DiagnosticArray per tick and says, as a
// DiagnosisEvent of diagnoser "ros_baseline", what a user reading those statuses would conclude.

#include <cstdint>
#include <deque>
#include <optional>
#include <string>
#include <vector>

#include "diagnosis/diagnosis_event.h"
#include "robots/messages.h"

namespace faultbench::diagnosis::internal {

// One topic's frequency and staleness check (diagnostic_updater::FrequencyStatusParam).
struct TopicRateCheck {
  std::string topic;
  double min_hz = 0.0;      // Hz, lowest acceptable rate before the tolerance
  double max_hz = 0.0;      // Hz, highest acceptable rate before the tolerance
  double tolerance = 0.1;   // accepted: min_hz * (1 - tolerance) .. max_hz * (1 + tolerance)
  int window_ticks = 5;     // the rate is counted over the last window_ticks ticks
  std::string fault_class;  // what a finding on this topic is diagnosed as
  std::string component;    // the Jackal ontology's local name of its source
};

// A two-sided threshold: WARN above warn_above or below warn_below, ERROR likewise.
struct Threshold {
  double error_below = -1e300, warn_below = -1e300;
  double warn_above = 1e300, error_above = 1e300;
};

struct RosBaselineConfig {
  double tick_period_s = 1.0;    // s: diagnostic_aggregator's pub_rate 1 Hz
  double stale_timeout_s = 5.0;  // s: jackal_base's analyzers' timeout
  // The topics checked, with the Jackal's nominal rates (docs/telemetry.md); the tolerances are
  // jackal_base's 0.15 for the IMU and diagnostic_updater's default 0.1 elsewhere.
  std::vector<TopicRateCheck> topics = {
      {"scan", 10.0, 10.0, 0.1, 5, "AbNormalLidarIntercept", "lidar"},
      {"imu/data", 50.0, 50.0, 0.15, 5, "AbNormalImuIntercept", "imu"},
      {"odometry/filtered", 50.0, 50.0, 0.1, 5, "AbNormalLocalization", "node_ekf_localization"},
      {"feedback", 50.0, 50.0, 0.1, 5, "AbNormalMcu", "mcu"},
      {"status", 1.0, 1.0, 0.1, 5, "AbNormalMcu", "mcu"},
  };
  // V, jackal_base batteryDiagnostics: ERROR < 20 or > 30, WARN < 24.
  Threshold battery_v = {20.0, 24.0, 1e300, 30.0};
  // A, jackal_base currentDiagnostics on status.total_current: WARN > 20, ERROR > 32.
  Threshold total_current_a = {-1e300, -1e300, 20.0, 32.0};
  // A, per driver on feedback: the driver's 20 A limit (robots/jackal.yaml drive.max_current)
  // is ERROR, 90 % of it WARN.
  Threshold motor_current_a = {-1e300, -1e300, 18.0, 20.0};
  // deg C, per driver's motor winding and H-bridge: the bench's choice (jackal_base checks none).
  Threshold motor_temperature_c = {-1e300, -1e300, 70.0, 90.0};
  Threshold bridge_temperature_c = {-1e300, -1e300, 70.0, 90.0};
};

// The monitor. Not thread-safe; one per run.
class RosBaseline {
 public:
  explicit RosBaseline(RosBaselineConfig config = {});

  // Takes one message; first evaluates every tick due strictly before its time (messages
  // arrive in time order; a message stamped earlier than the clock is counted at the clock).
  // Returns the events of the ticks it evaluated, one per tick.
  std::vector<DiagnosisEvent> on_message(const robots::TopicMessage& message);

  // Evaluates every tick due at or before time_ns (the end of a run, or a silent stretch).
  std::vector<DiagnosisEvent> advance_to(std::int64_t time_ns);
  // Whether on_message at time_ns, or advance_to(time_ns), would evaluate a tick.
  bool tick_due_before(std::int64_t time_ns) const { return start_ns_ && next_tick_ns_ < time_ns; }
  bool tick_due_by(std::int64_t time_ns) const { return start_ns_ && next_tick_ns_ <= time_ns; }

  // The DiagnosticArray of the last tick (empty before the first).
  const robots::DiagnosticArray& last_diagnostics() const { return last_diagnostics_; }
  // The DiagnosticArrays published since the last call, as messages on `diagnostics`, for the
  // caller to put on the bus; the monitor keeps none, so its memory stays flat however long
  // the run.
  std::vector<robots::TopicMessage> take_published();

  static constexpr const char* kDiagnoserName = "ros_baseline";

 private:
  struct TopicState {
    std::int64_t count = 0;
    std::int64_t last_ns = -1;                                  // -1: never
    std::deque<std::pair<std::int64_t, std::int64_t>> history;  // (tick ns, count) of past ticks
  };
  struct Finding;  // one status of the array, with the class and component it points to

  DiagnosisEvent evaluate(std::int64_t tick_ns);
  // The parts of one tick's evaluation, in the array's order.
  void add_topic_findings(std::int64_t tick_ns, std::vector<Finding>& findings);
  void add_power_findings(std::vector<Finding>& findings) const;
  void add_driver_findings(std::vector<Finding>& findings) const;
  // Publishes the tick's array and concludes from its worst finding.
  DiagnosisEvent conclude(std::int64_t tick_ns, const std::vector<Finding>& findings);

  RosBaselineConfig config_;
  std::int64_t period_ns_;
  std::optional<std::int64_t> start_ns_;
  std::int64_t next_tick_ns_ = 0;
  std::vector<TopicState> topic_states_;
  std::optional<robots::Status> last_status_;
  std::optional<robots::Feedback> last_feedback_;
  robots::DiagnosticArray last_diagnostics_;
  std::vector<robots::TopicMessage> published_;
  std::uint32_t seq_ = 0;
};

}  // namespace faultbench::diagnosis::internal
