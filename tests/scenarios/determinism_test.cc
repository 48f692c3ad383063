#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "directory_files.h"
#include "scenarios/runner.h"
#include "scenarios/scenario_loader.h"
#include "tests/scratch.h"

namespace faultbench::scenarios {

namespace {

namespace fs = std::filesystem;

std::map<std::string, std::string> run_into(const std::string& dir, std::uint64_t seed) {
  ScenarioSpec spec =
      load_scenario(std::string(FAULTBENCH_SOURCE_DIR) + "/scenarios/flatyre_jackal.yaml");
  spec.mission.duration = 45.0;  // past the fault's onset at the end of lap 2
  spec.world.seed = seed;
  RunOptions options;
  options.output_dir = dir;
  run_scenario(spec, options);
  return files_of(dir);
}

// A scratch directory of this process: builds testing side by side never share one.
std::string scratch(const std::string& name) { return test_scratch::scratch_path(name); }

}  // namespace

TEST(Determinism, SameScenarioAndSeedGiveByteIdenticalTelemetry) {
  const std::string root = scratch("determinism");
  fs::remove_all(root);
  const auto a = run_into(root + "/a", 7);
  const auto b = run_into(root + "/b", 7);
  ASSERT_GE(a.size(), 16u);  // every topic and run.json
  ASSERT_EQ(a.size(), b.size());
  for (const auto& [name, bytes] : a) {
    ASSERT_TRUE(b.count(name)) << name;
    EXPECT_TRUE(bytes == b.at(name)) << name << " differs between two runs";
  }
  fs::remove_all(root);
}

TEST(Determinism, AnotherSeedGivesOtherSensorNoise) {
  const std::string root = scratch("determinism_seed");
  fs::remove_all(root);
  const auto a = run_into(root + "/a", 7);
  const auto b = run_into(root + "/b", 8);
  EXPECT_NE(a.at("imu-data.csv"), b.at("imu-data.csv"));
  EXPECT_NE(a.at("scan.csv"), b.at("scan.csv"));
  fs::remove_all(root);
}

}  // namespace faultbench::scenarios
