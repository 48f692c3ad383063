#pragma once
// Runs a shipped scenario in memory and keeps the telemetry and truth the regression tests
// examine.

#include <cstdint>
#include <string>
#include <vector>

#include "robots/messages.h"
#include "scenarios/runner.h"
#include "sim/world.h"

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
  std::vector<Stamped<sim::TruthState>> truth;  // 10 Hz
  // The first fault's onset (s); the test fails if it never came.
  double onset() const;
};

// Runs scenarios/<name>.yaml for `duration` simulated seconds, writing nothing to disk.
RecordedRun run_recorded(const std::string& name, double duration);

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
