// A fault's parameters are recorded (run.json, the results database) under the names and with
// the values a scenario file gives them: every parameter of every fault type, set away from its
// default, reads back from fault_params() as written, and its JSON loads back to the same fault.

#include "scenarios/fault_params.h"

#include <gtest/gtest.h>

#include <string>
#include <variant>
#include <vector>

#include "scenarios/scenario_loader.h"
#include "tests/scenarios/shipped_scenarios.h"

namespace faultbench::scenarios {
namespace {

using test_files::kScenarioDir;

sim::FaultSpec load_fault(const std::string& type, const std::string& params) {
  const std::string yaml = "name: x\nfaults:\n  - type: " + type + "\n    params: " + params + "\n";
  return load_scenario_text(yaml, "params.yaml", kScenarioDir).world.faults.at(0);
}

// "key: value" for each parameter, as a flow mapping would hold it.
std::vector<std::string> listed(const sim::FaultSpec& fault) {
  std::vector<std::string> out;
  for (const FaultParam& p : fault_params(fault)) {
    if (const auto* text = std::get_if<std::string>(&p.value)) {
      out.push_back(p.name + ": " + *text);
    } else {
      std::string number = std::to_string(std::get<double>(p.value));
      number.erase(number.find_last_not_of('0') + 1);
      if (number.back() == '.') number.pop_back();
      out.push_back(p.name + ": " + number);
    }
  }
  return out;
}

std::string flow(const std::vector<std::string>& entries) {
  std::string out = "{";
  for (const std::string& e : entries) out.append(out.size() > 1 ? ", " : "").append(e);
  return out + "}";
}

TEST(FaultParams, EveryParameterIsRecordedUnderItsScenarioName) {
  const std::vector<std::pair<std::string, std::vector<std::string>>> cases = {
      {"lidar_loss",
       {"mode: blocked_sector", "invalid_fraction: 0.25", "sector_start: -0.75", "sector_end: 1.5",
        "blocker_range: 0.05"}},
      {"imu_loss", {"mode: bias_drift", "gyro_bias_rate: 0.125", "accel_bias_rate: -0.5"}},
      {"odometry_drift", {"side: both", "scale_rate: 0.004", "bias: 0.25"}},
      {"deflated_tyre",
       {"joint: rear_left_wheel", "radius_loss: 0.125", "deflation_time: 2.5",
        "rolling_resistance: 0.0625"}},
      {"unseen_obstacle",
       {"x: 0.5", "y: -0.25", "yaw: 0.75", "size_x: 0.5", "size_y: 0.25", "size_z: 0.125",
        "mass: 40", "friction: 0.5"}}};
  for (const auto& [type, entries] : cases) {
    const sim::FaultSpec fault = load_fault(type, flow(entries));
    EXPECT_EQ(listed(fault), entries) << type;
    // The recorded JSON is itself a valid `params` mapping for the same fault.
    EXPECT_EQ(listed(load_fault(type, fault_params_json(fault))), entries) << type;
  }
}

TEST(FaultParams, EveryNameOfAChoiceReadsAndRecordsAsItself) {
  for (const char* mode : {"no_messages", "invalid_ranges", "blocked_sector", "frozen"}) {
    EXPECT_EQ(listed(load_fault("lidar_loss", std::string("{mode: ") + mode + "}")).front(),
              std::string("mode: ") + mode);
  }
  for (const char* mode : {"no_messages", "frozen", "bias_drift"}) {
    EXPECT_EQ(listed(load_fault("imu_loss", std::string("{mode: ") + mode + "}")).front(),
              std::string("mode: ") + mode);
  }
  for (const char* side : {"left", "right", "both"}) {
    EXPECT_EQ(listed(load_fault("odometry_drift", std::string("{side: ") + side + "}")).front(),
              std::string("side: ") + side);
  }
}

TEST(FaultParams, AnObstacleWithoutAPlaceRecordsNone) {
  const std::vector<std::string> entries = listed(load_fault("unseen_obstacle", "{mass: 40}"));
  EXPECT_EQ(entries.front(), "yaw: 0");
  EXPECT_EQ(entries.size(), 6u);
}

}  // namespace
}  // namespace faultbench::scenarios
