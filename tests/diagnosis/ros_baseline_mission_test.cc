// The stock-ROS baseline on the simulator's own telemetry: the shipped scenarios' missions as the
// fixture scenario.RecordMission.<name> recorded them (150 s; the fault comes after lap 2, at
// about 36 s), replayed and each scored against its ground truth.

#include <gtest/gtest.h>

#include <iostream>
#include <string>

#include "diagnosis/internal/ros_baseline.h"
#include "diagnosis/scoring.h"
#include "diagnosis/telemetry_run.h"
#include "robots/telemetry_csv_reader.h"
#include "robots/topics.h"

namespace faultbench::diagnosis {

using internal::RosBaseline;

namespace {

RunScore run_baseline(const std::string& name) {
  const std::string dir = std::string(FAULTBENCH_MISSIONS_DIR) + "/" + name;
  // Every topic but the diagnostics and the simulator's truth: not the baseline's input.
  std::set<std::string> inputs;
  for (const robots::KnownTopic& k : robots::known_topics()) {
    if (k.topic != robots::topics::kDiagnostics && k.topic != robots::topics::kGroundTruth) {
      inputs.insert(k.topic);
    }
  }
  RosBaseline monitor;
  std::vector<DiagnosisEvent> events;
  replay_recorded_run(dir, inputs, [&](const robots::TopicMessage& m) {
    for (DiagnosisEvent& e : monitor.on_message(m)) events.push_back(std::move(e));
  });
  const RunGroundTruth recorded = read_ground_truth(dir);
  for (DiagnosisEvent& e : monitor.advance_to(recorded.duration_ns)) {
    events.push_back(std::move(e));
  }
  const GroundTruth truth = case_ground_truth(recorded);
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
