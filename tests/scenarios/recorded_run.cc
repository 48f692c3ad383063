#include "recorded_run.h"

#include <gtest/gtest.h>

#include "robots/topics.h"
#include "scenarios/scenario_loader.h"

namespace faultbench::scenarios {

double RecordedRun::onset() const {
  if (summary.faults.empty() || !summary.faults[0].onset) {
    ADD_FAILURE() << "the fault never started";
    return 1e9;
  }
  return *summary.faults[0].onset;
}

RecordedRun run_recorded(const std::string& name, double duration) {
  ScenarioSpec spec =
      load_scenario(std::string(FAULTBENCH_SOURCE_DIR) + "/scenarios/" + name + ".yaml");
  spec.mission.duration = duration;
  RecordedRun run;
  RunOptions options;
  namespace topics = robots::topics;
  options.observer = [&run](const robots::TopicMessage& m) {
    const double t = static_cast<double>(m.time_ns) * 1e-9;
    if (m.topic == topics::kFeedback) {
      run.feedback.push_back({t, std::get<robots::Feedback>(m.message)});
    } else if (m.topic == topics::kCmdDrive) {
      run.cmd_drive.push_back({t, std::get<robots::Drive>(m.message)});
    } else if (m.topic == topics::kWheelOdom) {
      run.wheel_odom.push_back({t, std::get<robots::Odometry>(m.message)});
    } else if (m.topic == topics::kOdometryFiltered) {
      run.filtered.push_back({t, std::get<robots::Odometry>(m.message)});
    } else if (m.topic == topics::kGroundTruth) {
      run.ground_truth.push_back({t, std::get<robots::Odometry>(m.message)});
    } else if (m.topic == topics::kMoveBaseStatus) {
      run.status.push_back({t, std::get<robots::GoalStatusArray>(m.message)});
    } else if (m.topic == topics::kImu) {
      run.imu_times.push_back(t);
      run.imu.push_back({t, std::get<robots::Imu>(m.message)});
    } else if (m.topic == topics::kScan) {
      run.scan_times.push_back(t);
    }
  };
  std::int64_t next_truth_ns = 0;
  options.truth_observer = [&run, &next_truth_ns](const sim::TruthState& s) {
    if (s.time_ns < next_truth_ns) return;
    run.truth.push_back({static_cast<double>(s.time_ns) * 1e-9, s});
    next_truth_ns += 100'000'000;
  };
  run.summary = run_scenario(spec, options);
  return run;
}

}  // namespace faultbench::scenarios
