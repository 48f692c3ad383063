#pragma once
// A shipped scenario's mission as the fixture scenario.RecordMission.<name> recorded it
// (record_mission_main.cc): the telemetry, summary and truth the regression tests examine, read
// back from its CSVs, run.json and truth.csv.

#include <cstdint>
#include <string>
#include <vector>

#include "robots/messages.h"
#include "scenarios/runner.h"
#include "sim/world.h"
#include "tests/scenarios/truth_csv.h"

namespace faultbench::scenarios {

template <class M>
struct Stamped {
  double t = 0.0;  // s
  M msg;
};

struct RecordedRun {
  RunSummary summary;
  std::vector<Stamped<robots::Feedback>> feedback;
  std::vector<Stamped<robots::Drive>> cmd_drive;
  std::vector<Stamped<robots::Odometry>> wheel_odom, filtered, ground_truth;
  std::vector<Stamped<robots::GoalStatusArray>> status;
  std::vector<Stamped<robots::Imu>> imu;
  std::vector<double> imu_times, scan_times;
  std::vector<Stamped<sim::TruthState>> truth;  // 10 Hz, the fields of truth_csv.h
  // The first fault's onset (s); the test fails if it never came.
  double onset() const;
};

// The recorded mission of scenarios/<name>.yaml: FAULTBENCH_MISSION_SECONDS long, in
// FAULTBENCH_MISSIONS_DIR/<name>. The summary holds what run.json keeps: laps, aborted goals,
// arrivals, localisation errors and the fault schedule.
RecordedRun read_recorded(const std::string& name);

// Mean of f over the entries of v whose time lies in [t0, t1).
template <class T, class F>
double mean_over(const std::vector<Stamped<T>>& v, double t0, double t1, F f) {
  double sum = 0.0;
  int n = 0;
  for (const auto& s : v) {
    if (s.t >= t0 && s.t < t1) {
      sum += f(s.msg);
      ++n;
    }
  }
  return n ? sum / n : 0.0;
}

}  // namespace faultbench::scenarios
