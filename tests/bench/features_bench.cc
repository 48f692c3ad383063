// The diagnosis tier's input costs, for docs/diagnosis.md: features per tick (each set, fed the
// messages of a simulated run) and reading a recorded run back from its CSV files.

#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <string>
#include <vector>

#include "diagnosis/features.h"
#include "robots/telemetry_csv_reader.h"
#include "scenarios/runner.h"
#include "scenarios/scenario_loader.h"

namespace faultbench {
namespace {

constexpr double kRunSeconds = 30.0;

// A 30 s flatyre run (fault at 10 s), its messages kept in memory and recorded to disk once.
struct RecordedRun {
  std::vector<robots::TopicMessage> messages;
  std::string directory;
  std::uintmax_t bytes = 0;
};

const RecordedRun& recorded_run() {
  static const RecordedRun run = [] {
    RecordedRun r;
    r.directory = (std::filesystem::temp_directory_path() / "faultbench_features_bench").string();
    std::filesystem::remove_all(r.directory);
    scenarios::ScenarioSpec spec = scenarios::load_scenario(std::string(FAULTBENCH_SOURCE_DIR) +
                                                            "/scenarios/flatyre_jackal.yaml");
    spec.mission.duration = kRunSeconds;
    for (auto& f : spec.world.faults) f.onset = sim::FaultOnset{10.0, {}, {}};
    scenarios::RunOptions options;
    options.output_dir = r.directory;
    options.observer = [&](const robots::TopicMessage& m) { r.messages.push_back(m); };
    scenarios::run_scenario(spec, options);
    for (const auto& e : std::filesystem::directory_iterator(r.directory)) {
      r.bytes += e.file_size();
    }
    return r;
  }();
  return run;
}

// Every message of the run through an extractor; time per tick and the slowest tick (the
// messages of one tick period plus its row), p99 over the run.
void features_per_tick(benchmark::State& state, diagnosis::FeatureSetKind kind) {
  const auto& messages = recorded_run().messages;
  std::vector<double> tick_seconds;
  std::size_t rows = 0;
  for (auto _ : state) {
    rows = 0;
    tick_seconds.clear();
    auto start = std::chrono::steady_clock::now();
    diagnosis::FeatureExtractor fx(kind, {}, [&](const diagnosis::FeatureRow& row) {
      benchmark::DoNotOptimize(row.values.data());
      const auto now = std::chrono::steady_clock::now();
      tick_seconds.push_back(std::chrono::duration<double>(now - start).count());
      start = now;
      ++rows;
    });
    for (const auto& m : messages) fx.on_message(m);
    fx.advance_to(static_cast<std::int64_t>(kRunSeconds * 1e9));
  }
  std::sort(tick_seconds.begin(), tick_seconds.end());
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * rows));
  state.counters["rows"] = static_cast<double>(rows);
  state.counters["tick_p99_us"] =
      tick_seconds.empty() ? 0.0 : 1e6 * tick_seconds[tick_seconds.size() * 99 / 100];
  state.counters["messages"] = static_cast<double>(messages.size());
}

void BM_PaperFeaturesPerTick(benchmark::State& state) {
  features_per_tick(state, diagnosis::FeatureSetKind::kPaper);
}
BENCHMARK(BM_PaperFeaturesPerTick)->Unit(benchmark::kMillisecond);

void BM_ExtendedFeaturesPerTick(benchmark::State& state) {
  features_per_tick(state, diagnosis::FeatureSetKind::kExtended);
}
BENCHMARK(BM_ExtendedFeaturesPerTick)->Unit(benchmark::kMillisecond);

// Reading the whole recorded run back (every topic), merged in time order.
void BM_ReadRecordedRun(benchmark::State& state) {
  const RecordedRun& run = recorded_run();
  std::size_t messages = 0;
  for (auto _ : state) {
    robots::TelemetryCsvReader reader(run.directory);
    messages = 0;
    while (auto m = reader.next()) {
      benchmark::DoNotOptimize(m->time_ns);
      ++messages;
    }
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * messages));
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * run.bytes));
  state.counters["messages"] = static_cast<double>(messages);
}
BENCHMARK(BM_ReadRecordedRun)->Unit(benchmark::kMillisecond);

// Only the files the extended feature set reads.
void BM_ReadRecordedRunExtendedTopics(benchmark::State& state) {
  const RecordedRun& run = recorded_run();
  const auto topics = diagnosis::feature_topics(diagnosis::FeatureSetKind::kExtended);
  std::size_t messages = 0;
  for (auto _ : state) {
    robots::TelemetryCsvReader reader(run.directory, topics);
    messages = 0;
    while (auto m = reader.next()) {
      benchmark::DoNotOptimize(m->time_ns);
      ++messages;
    }
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * messages));
  state.counters["messages"] = static_cast<double>(messages);
}
BENCHMARK(BM_ReadRecordedRunExtendedTopics)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace faultbench
