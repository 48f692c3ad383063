// The stock-ROS baseline on the simulator's own telemetry: the shipped scenarios over 150 s
// (the fault comes after lap 2, at about 36 s), each scored against its ground truth.

#include <gtest/gtest.h>

#include <iostream>
#include <string>

#include "diagnosis/ros_baseline.h"
#include "diagnosis/scoring.h"
#include "scenarios/runner.h"
#include "scenarios/scenario_loader.h"

namespace faultbench::diagnosis {
namespace {

constexpr double kDuration = 150.0;  // s: as the scenario regression tests

RunScore run_baseline(const std::string& name) {
  scenarios::ScenarioSpec spec =
      scenarios::load_scenario(std::string(FAULTBENCH_SOURCE_DIR) + "/scenarios/" + name + ".yaml");
  spec.mission.duration = kDuration;
  RosBaseline monitor;
  std::vector<DiagnosisEvent> events;
  scenarios::RunOptions options;
  options.observer = [&](const robots::TopicMessage& m) {
    if (m.topic == "diagnostics" || m.topic == "ground_truth") return;  // not the baseline's input
    for (DiagnosisEvent& e : monitor.on_message(m)) events.push_back(std::move(e));
  };
  const scenarios::RunSummary summary = scenarios::run_scenario(spec, options);
  for (DiagnosisEvent& e : monitor.advance_to(static_cast<std::int64_t>(kDuration * 1e9))) {
    events.push_back(std::move(e));
  }
  const bool faulty = !summary.faults.empty() && summary.faults[0].onset;
  const GroundTruth truth =
      case_ground_truth(name, faulty ? *summary.faults[0].onset : 0.0,
                        faulty ? summary.faults[0].end : std::nullopt, 0.0, kDuration);
  RunScore score = score_run(truth, RosBaseline::kDiagnoserName, events, {});
  std::cout << name << ": ticks " << events.size() << ", detected " << score.detected
            << ", latency " << score.latency_s << " s (confirmed " << score.confirmed_latency_s
            << " s), isolated " << score.isolated << ", diagnosed " << score.diagnosed_class
            << ", false alarms " << score.false_alarms << ", spurious ticks "
            << score.spurious_ticks << "\n";
  for (const DiagnosisEvent& e : events) {
    if (e.fault_class != kNormal && !e.rules.empty()) {
      std::cout << "  first non-Normal tick " << e.time << " s: " << e.rules[0] << "\n";
      break;
    }
  }
  return score;
}

TEST(RosBaselineMission, FaultFreeMissionsGiveNoFalseAlarm) {
  for (const char* name : {"baseline_jackal", "weightedbaseline_jackal"}) {
    const RunScore s = run_baseline(name);
    EXPECT_EQ(s.false_alarms, 0) << name;
    EXPECT_EQ(s.spurious_ticks, 0) << name;
    EXPECT_EQ(s.diagnosed_class, kNormal) << name;
  }
}

TEST(RosBaselineMission, SensorLossIsDetectedAndIsolatedWithinTwoSeconds) {
  for (const char* name : {"lidarIntercept_jackal", "imuIntercept_jackal"}) {
    const RunScore s = run_baseline(name);
    EXPECT_TRUE(s.detected) << name;
    EXPECT_TRUE(s.isolated) << name;
    EXPECT_LE(s.latency_s, 2.0) << name;
    EXPECT_EQ(s.false_alarms, 0) << name;
  }
}

TEST(RosBaselineMission, ThePhysicalFaultsPassUnseen) {
  // A deflated tyre and odometry drift leave every topic's rate and every threshold alone; the
  // robot stalled against the low obstacle draws 10 to 14 A a side (WARN at 18 A) and 8 A in
  // total (WARN at 20 A), and its motors warm by 0.25 deg C/s (WARN at 70 deg C).
  for (const char* name : {"flatyre_jackal", "odomDrift_jackal", "unseenObstacle_jackal"}) {
    const RunScore s = run_baseline(name);
    EXPECT_TRUE(s.faulty) << name;
    EXPECT_FALSE(s.detected) << name;
    EXPECT_EQ(s.diagnosed_class, kNormal) << name;
    EXPECT_EQ(s.false_alarms, 0) << name;
  }
}

}  // namespace
}  // namespace faultbench::diagnosis
