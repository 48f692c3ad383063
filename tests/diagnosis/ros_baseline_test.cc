#include "diagnosis/internal/ros_baseline.h"
#include "base/sim_time.h"
#include "diagnosis/internal/ros_baseline_diagnoser.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <functional>
#include <limits>
#include <string>
#include <vector>

namespace faultbench::diagnosis {

using internal::RosBaseline;
using internal::RosBaselineConfig;

namespace {

using robots::DiagnosticStatus;
using robots::TopicMessage;

constexpr std::int64_t kS = base::kNsPerSecond;

// One topic published every period_ns from start_ns up to and including end_ns.
struct Source {
  std::string topic;
  std::int64_t period_ns;
  std::int64_t start_ns = 0;
  std::int64_t end_ns = 30 * kS;
  std::function<robots::AnyMessage()> make = [] { return robots::AnyMessage{robots::Imu{}}; };
};

robots::Status healthy_status() {
  robots::Status status;
  status.measured_battery = 27.5f;
  status.total_current = 5.0f;
  return status;
}

robots::Feedback healthy_feedback() {
  robots::Feedback feedback;
  for (auto& d : feedback.drivers) {
    d.current = 2.0f;
    d.motor_temperature = 30.0f;
    d.bridge_temperature = 30.0f;
  }
  return feedback;
}

// The Jackal's nominal telemetry for the default checks, 0..30 s.
std::vector<Source> nominal_sources() {
  return {
      {"scan", kS / 10},
      {"imu/data", kS / 50},
      {"odometry/filtered", kS / 50},
      {"feedback", kS / 50, 0, 30 * kS, [] { return robots::AnyMessage{healthy_feedback()}; }},
      {"status", kS, 0, 30 * kS, [] { return robots::AnyMessage{healthy_status()}; }},
  };
}

Source& source(std::vector<Source>& sources, const std::string& topic) {
  return *std::find_if(sources.begin(), sources.end(),
                       [&](const Source& s) { return s.topic == topic; });
}

// The sources' messages merged in time order (sources in order on equal times).
std::vector<TopicMessage> merge(const std::vector<Source>& sources) {
  std::vector<TopicMessage> messages;
  for (const Source& s : sources) {
    for (std::int64_t t = s.start_ns; t <= s.end_ns; t += s.period_ns) {
      messages.push_back(TopicMessage{s.topic, t, s.make()});
    }
  }
  std::stable_sort(
      messages.begin(), messages.end(),
      [](const TopicMessage& a, const TopicMessage& b) { return a.time_ns < b.time_ns; });
  return messages;
}

struct MonitorRun {
  std::vector<DiagnosisEvent> events;
  std::vector<robots::DiagnosticArray> arrays;
};

MonitorRun run(const std::vector<Source>& sources, std::int64_t end_ns = 30 * kS,
               RosBaselineConfig config = {}) {
  RosBaseline monitor(std::move(config));
  MonitorRun result;
  const auto take = [&] {
    for (const TopicMessage& m : monitor.take_published()) {
      EXPECT_EQ(m.topic, "diagnostics");
      EXPECT_EQ(m.time_ns, std::get<robots::DiagnosticArray>(m.message).header.stamp_ns);
      result.arrays.push_back(std::get<robots::DiagnosticArray>(m.message));
    }
  };
  for (const TopicMessage& m : merge(sources)) {
    for (DiagnosisEvent& e : monitor.on_message(m)) result.events.push_back(std::move(e));
    take();
  }
  for (DiagnosisEvent& e : monitor.advance_to(end_ns)) result.events.push_back(std::move(e));
  take();
  EXPECT_TRUE(monitor.take_published().empty());
  return result;
}

const DiagnosticStatus& status_named(const robots::DiagnosticArray& array,
                                     const std::string& name) {
  auto it = std::find_if(array.status.begin(), array.status.end(),
                         [&](const DiagnosticStatus& s) { return s.name == name; });
  EXPECT_NE(it, array.status.end()) << name;
  return *it;
}

// The array published at tick `second` (ticks at 1, 2, ... s).
const robots::DiagnosticArray& at(const MonitorRun& r, int second) {
  return r.arrays.at(static_cast<std::size_t>(second - 1));
}

TEST(RosBaseline, NominalTelemetryIsAllOkAndNormalAtOneHertz) {
  const MonitorRun r = run(nominal_sources());
  ASSERT_EQ(r.events.size(), 30u);
  ASSERT_EQ(r.arrays.size(), 30u);
  for (std::size_t i = 0; i < r.events.size(); ++i) {
    EXPECT_DOUBLE_EQ(r.events[i].time, static_cast<double>(i + 1));
    EXPECT_EQ(r.events[i].diagnoser, "ros_baseline");
    EXPECT_EQ(r.events[i].fault_class, kNormal) << r.events[i].time;
    EXPECT_EQ(r.arrays[i].header.stamp_ns, static_cast<std::int64_t>(i + 1) * kS);
    for (const DiagnosticStatus& s : r.arrays[i].status) {
      EXPECT_EQ(s.level, DiagnosticStatus::kOk) << s.name << " at " << i + 1 << ": " << s.message;
    }
  }
}

TEST(RosBaseline, AStoppedTopicIsStaleAfterFiveSecondsAndNotBefore) {
  std::vector<Source> sources = nominal_sources();
  source(sources, "scan").end_ns = 10 * kS;  // the last scan at 10.0 s
  const MonitorRun r = run(sources);
  const std::string name = "jackal_node: scan topic status";
  EXPECT_EQ(status_named(at(r, 10), name).level, DiagnosticStatus::kOk);
  // 40 scans in the 5 s window (6, 11]: 8 Hz, below 10 Hz x 0.9.
  EXPECT_EQ(status_named(at(r, 11), name).level, DiagnosticStatus::kWarn);
  EXPECT_EQ(status_named(at(r, 11), name).message, "Frequency too low.");
  for (int second = 11; second <= 15; ++second) {
    EXPECT_NE(status_named(at(r, second), name).level, DiagnosticStatus::kStale) << second;
  }
  EXPECT_EQ(status_named(at(r, 15), name).level, DiagnosticStatus::kError);  // no event in (10, 15]
  for (int second = 16; second <= 30; ++second) {
    EXPECT_EQ(status_named(at(r, second), name).level, DiagnosticStatus::kStale) << second;
  }
  for (int second = 1; second <= 10; ++second) EXPECT_EQ(r.events[second - 1].fault_class, kNormal);
  for (int second = 11; second <= 30; ++second) {
    const DiagnosisEvent& e = r.events[static_cast<std::size_t>(second - 1)];
    EXPECT_EQ(e.fault_class, "AbNormalLidarIntercept") << second;
    EXPECT_EQ(e.component, "lidar");
    EXPECT_DOUBLE_EQ(e.time, second);
  }
  EXPECT_EQ(r.events[10].action, Action::kSlowDown);  // a WARN
  EXPECT_EQ(r.events[15].action, Action::kStop);      // STALE
}

TEST(RosBaseline, AStoppedImuIsDiagnosedAsAnImuIntercept) {
  std::vector<Source> sources = nominal_sources();
  source(sources, "imu/data").end_ns = 20 * kS;
  const MonitorRun r = run(sources);
  EXPECT_EQ(r.events[19].fault_class, kNormal);
  EXPECT_EQ(r.events[20].fault_class, "AbNormalImuIntercept");
  EXPECT_EQ(r.events[20].component, "imu");
  EXPECT_EQ(status_named(at(r, 25), "jackal_node: imu/data topic status").level,
            DiagnosticStatus::kError);
  EXPECT_EQ(status_named(at(r, 26), "jackal_node: imu/data topic status").level,
            DiagnosticStatus::kStale);
}

TEST(RosBaseline, RateChecksHonourTheTolerance) {
  // imu/data: 50 Hz with jackal_base's tolerance 0.15 accepts 42.5 .. 57.5 Hz.
  for (auto [hz, level] :
       {std::pair{40.0, DiagnosticStatus::kWarn}, std::pair{45.0, DiagnosticStatus::kOk},
        std::pair{55.0, DiagnosticStatus::kOk}, std::pair{62.5, DiagnosticStatus::kWarn}}) {
    std::vector<Source> sources = nominal_sources();
    source(sources, "imu/data").period_ns = base::period_ns(hz);
    const MonitorRun r = run(sources);
    const DiagnosticStatus& s = status_named(at(r, 20), "jackal_node: imu/data topic status");
    EXPECT_EQ(s.level, level) << hz << " Hz: " << s.message;
    EXPECT_EQ(r.events[19].fault_class,
              level == DiagnosticStatus::kOk ? std::string(kNormal) : "AbNormalImuIntercept");
  }
}

TEST(RosBaseline, BatteryAndCurrentThresholdsAreJackalBases) {
  for (auto [volts, amps, level] : {std::tuple{27.0f, 5.0f, DiagnosticStatus::kOk},
                                    std::tuple{23.5f, 5.0f, DiagnosticStatus::kWarn},
                                    std::tuple{19.5f, 5.0f, DiagnosticStatus::kError},
                                    std::tuple{30.5f, 5.0f, DiagnosticStatus::kError},
                                    std::tuple{27.0f, 21.0f, DiagnosticStatus::kWarn},
                                    std::tuple{27.0f, 33.0f, DiagnosticStatus::kError}}) {
    std::vector<Source> sources = nominal_sources();
    source(sources, "status").make = [volts = volts, amps = amps] {
      robots::Status status = healthy_status();
      status.measured_battery = volts;
      status.total_current = amps;
      return robots::AnyMessage{status};
    };
    const MonitorRun r = run(sources);
    const robots::DiagnosticArray& a = at(r, 5);
    const std::uint8_t worst = std::max(status_named(a, "jackal_node: Battery").level,
                                        status_named(a, "jackal_node: Current consumption").level);
    EXPECT_EQ(worst, level) << volts << " V " << amps << " A";
    const DiagnosisEvent& e = r.events[4];
    EXPECT_EQ(e.fault_class,
              level == DiagnosticStatus::kOk ? std::string(kNormal) : "AbNormalPower");
    EXPECT_EQ(e.component, level == DiagnosticStatus::kOk ? "" : "battery");
  }
}

TEST(RosBaseline, OneHotMotorIsDragOnItsSideAndBothStalledAreABlockedRobot) {
  std::vector<Source> sources = nominal_sources();
  source(sources, "feedback").make = [] {
    robots::Feedback feedback = healthy_feedback();
    feedback.drivers[1].current = 18.5f;  // above 90 % of the 20 A limit
    return robots::AnyMessage{feedback};
  };
  MonitorRun r = run(sources);
  EXPECT_EQ(status_named(at(r, 3), "jackal_node: right motor driver").level,
            DiagnosticStatus::kWarn);
  EXPECT_EQ(status_named(at(r, 3), "jackal_node: left motor driver").level, DiagnosticStatus::kOk);
  EXPECT_EQ(r.events[2].fault_class, "AbNormalFlatyre");
  EXPECT_EQ(r.events[2].component, "right_motor");

  source(sources, "feedback").make = [] {
    robots::Feedback feedback = healthy_feedback();
    feedback.drivers[0].motor_temperature = 75.0f;
    feedback.drivers[1].driver_fault = true;
    return robots::AnyMessage{feedback};
  };
  r = run(sources);
  EXPECT_EQ(status_named(at(r, 3), "jackal_node: right motor driver").level,
            DiagnosticStatus::kError);
  EXPECT_EQ(r.events[2].fault_class, "AbNormalUnseenObstacle");
  EXPECT_EQ(r.events[2].component, "right_motor");  // the worse side
  EXPECT_EQ(r.events[2].action, Action::kStop);
  EXPECT_FALSE(r.events[2].facts.empty());
}

TEST(RosBaseline, ATopicThatNeverArrivesIsAnErrorThenStale) {
  std::vector<Source> sources = nominal_sources();
  sources.erase(sources.begin());  // no scan at all
  const MonitorRun r = run(sources);
  EXPECT_EQ(status_named(at(r, 1), "jackal_node: scan topic status").level,
            DiagnosticStatus::kError);
  EXPECT_EQ(status_named(at(r, 5), "jackal_node: scan topic status").level,
            DiagnosticStatus::kError);
  EXPECT_EQ(status_named(at(r, 6), "jackal_node: scan topic status").level,
            DiagnosticStatus::kStale);
}

TEST(RosBaseline, NanReadingsAndOutOfOrderStampsAreSymptomsNotCrashes) {
  std::vector<Source> sources = nominal_sources();
  source(sources, "status").make = [] {
    robots::Status status = healthy_status();
    status.measured_battery = std::numeric_limits<float>::quiet_NaN();
    return robots::AnyMessage{status};
  };
  std::vector<TopicMessage> messages = merge(sources);
  // A scan stamped 3 s late arrives at 20.5 s: it counts at the clock, which never goes back.
  messages.insert(std::find_if(messages.begin(), messages.end(),
                               [](const TopicMessage& m) { return m.time_ns > 20'500'000'000; }),
                  TopicMessage{"scan", 17'500'000'000, robots::LaserScan{}});
  RosBaseline monitor;
  std::vector<DiagnosisEvent> events;
  for (const TopicMessage& m : messages) {
    for (DiagnosisEvent& e : monitor.on_message(m)) events.push_back(std::move(e));
  }
  for (DiagnosisEvent& e : monitor.advance_to(30 * kS)) events.push_back(std::move(e));
  ASSERT_EQ(events.size(), 30u);
  for (std::size_t i = 1; i < events.size(); ++i) EXPECT_GT(events[i].time, events[i - 1].time);
  EXPECT_EQ(events[10].fault_class, "AbNormalPower");
  EXPECT_EQ(status_named(monitor.last_diagnostics(), "jackal_node: Battery").level,
            DiagnosticStatus::kError);
  EXPECT_EQ(status_named(monitor.last_diagnostics(), "jackal_node: scan topic status").level,
            DiagnosticStatus::kOk);
}

// The diagnoser times only the calls that evaluate a tick, so tick_due_before and tick_due_by
// must say exactly which calls those are: on time, late (out of order) and across a silence.
TEST(RosBaseline, TickDueSaysWhichCallEvaluatesATick) {
  std::vector<TopicMessage> messages = merge(nominal_sources());
  messages.insert(messages.begin() + 400, TopicMessage{"scan", 2'500'000'000, robots::LaserScan{}});
  std::erase_if(messages, [](const TopicMessage& m) {
    return m.time_ns > 12 * kS && m.time_ns < 17'300'000'000;  // 5.3 s of silence
  });
  RosBaseline monitor;
  EXPECT_FALSE(monitor.tick_due_by(100 * kS));  // no clock before the first message
  std::size_t evaluating = 0;
  for (const TopicMessage& m : messages) {
    const bool due = monitor.tick_due_before(m.time_ns);
    const std::size_t ticks = monitor.on_message(m).size();
    EXPECT_EQ(due, ticks > 0) << m.topic << " at " << m.time_ns;
    evaluating += due ? 1 : 0;
  }
  EXPECT_TRUE(monitor.tick_due_by(30 * kS));
  EXPECT_EQ(monitor.advance_to(30 * kS).size(), 1u);
  EXPECT_FALSE(monitor.tick_due_by(30 * kS));
  // Ticks 1 to 11 one call each, 12 to 17 in the one call at 17.3 s, 18 to 29 one call each.
  EXPECT_EQ(evaluating, 11u + 1u + 12u);

  internal::RosBaselineDiagnoser diagnoser;
  std::size_t events = 0;
  for (const TopicMessage& m : messages) events += diagnoser.on_message(m).size();
  events += diagnoser.advance_to(30 * kS).size();
  EXPECT_EQ(events, 30u);
  ASSERT_EQ(diagnoser.tick_times().size(), 30u);  // one per tick, the silence's shared
  for (const base::CpuWallSeconds& t : diagnoser.tick_times()) EXPECT_GE(t.wall, 0.0);
}

}  // namespace
}  // namespace faultbench::diagnosis
