// The fixture of the mission tests: runs one shipped scenario for a given simulated time and
// records it as `faultbench run` does (one CSV per topic and run.json), plus truth.csv, the
// simulator's truth at 10 Hz that the physical-signature tests examine. The regression tests
// then read the recording (tests/scenarios/recorded_run.h) instead of simulating it again.
//
//   record_mission SCENARIO.yaml DURATION_S OUT_DIR

#include <cstdint>
#include <cstdio>
#include <exception>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

#include "base/sim_time.h"
#include "scenarios/runner.h"
#include "scenarios/scenario_loader.h"
#include "tests/scenarios/truth_csv.h"

int main(int argc, char** argv) {
  using namespace faultbench;
  if (argc != 4) {
    std::cerr << "usage: record_mission SCENARIO.yaml DURATION_S OUT_DIR\n";
    return 2;
  }
  try {
    scenarios::ScenarioSpec spec = scenarios::load_scenario(argv[1]);
    spec.mission.duration = std::stod(argv[2]);
    spec.outputs.bag = false;  // the tests that read these missions read their CSVs
    const std::string out = argv[3];
    std::vector<sim::TruthState> truth;
    std::int64_t next_truth_ns = 0;
    scenarios::RunOptions options;
    options.output_dir = out;
    options.truth_observer = [&](const sim::TruthState& s) {
      if (s.time_ns < next_truth_ns) return;
      truth.push_back(s);
      next_truth_ns += scenarios::kTruthPeriodNs;
    };
    scenarios::run_scenario(spec, options);
    scenarios::write_truth_csv(out + "/truth.csv", truth);
  } catch (const std::exception& e) {
    std::cerr << "record_mission: " << e.what() << "\n";
    return 2;
  }
  return 0;
}
