// What recording a run costs: the messages of 10 s of a flatyre_jackal mission (about 6,500,
// recorded once from a simulation) written as the run's CSVs and as its ROS 1 bag.
// docs/performance.md#the-runs-bag.

#include <benchmark/benchmark.h>
#include <unistd.h>

#include <filesystem>
#include <string>
#include <vector>

#include "robots/telemetry_bag.h"
#include "robots/telemetry_csv.h"
#include "scenarios/runner.h"
#include "scenarios/scenario_loader.h"

namespace faultbench::robots {
namespace {

const std::string kScenario = std::string(FAULTBENCH_SOURCE_DIR) + "/scenarios/flatyre_jackal.yaml";

const std::vector<TopicMessage>& mission_messages() {
  static const std::vector<TopicMessage> messages = [] {
    scenarios::ScenarioSpec spec = scenarios::load_scenario(kScenario);
    spec.mission.duration = 10.0;
    std::vector<TopicMessage> out;
    scenarios::RunOptions options;
    options.observer = [&](const TopicMessage& m) { out.push_back(m); };
    scenarios::run_scenario(spec, options);
    return out;
  }();
  return messages;
}

std::string scratch(const char* name) {
  return (std::filesystem::temp_directory_path() /
          ("faultbench_bench_" + std::to_string(::getpid()) + "_" + name))
      .string();
}

void BM_BagWriterRecordsTenSeconds(benchmark::State& state) {
  const std::vector<TopicMessage>& messages = mission_messages();
  const RobotModel robot = scenarios::load_scenario(kScenario).world.robot;
  const std::string path = scratch("run.bag");
  for (auto _ : state) {
    TelemetryBagWriter writer(path, robot);
    for (const TopicMessage& m : messages) writer.record(m);
    writer.close();
  }
  std::filesystem::remove(path);
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(messages.size()));
}
BENCHMARK(BM_BagWriterRecordsTenSeconds)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_CsvRecorderRecordsTenSeconds(benchmark::State& state) {
  const std::vector<TopicMessage>& messages = mission_messages();
  const std::string dir = scratch("csv");
  std::filesystem::create_directories(dir);
  for (auto _ : state) {
    TelemetryRecorder recorder(dir);
    for (const TopicMessage& m : messages) recorder.record(m);
    recorder.close();
  }
  std::filesystem::remove_all(dir);
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(messages.size()));
}
BENCHMARK(BM_CsvRecorderRecordsTenSeconds)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace faultbench::robots
