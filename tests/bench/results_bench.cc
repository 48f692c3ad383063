// What rank 0 of an MPI campaign pays per run besides evaluating its own: a worker's run, stored
// into a results database in memory and serialised (the worker's side), and imported into the
// campaign's database file (rank 0's, in one transaction). A run as a 60 s evaluation run with
// four diagnosers gives it: 600 ticks each, their timings and tick segments, 20 detections.
// docs/performance.md#campaigns-at-scale-throughput-ranks-memory.

#include <benchmark/benchmark.h>
#include <unistd.h>

#include <filesystem>
#include <string>
#include <vector>

#include "diagnosis/results_database.h"

namespace faultbench::diagnosis {
namespace {

constexpr const char* kDiagnosers[] = {"two_tier", "ml_only", "kb_only", "ros_baseline"};

void write_run(ResultsDatabase& db, std::int64_t seed) {
  const RunKey key{"flatyre_jackal", seed, "lap2", "", "radius_loss=0.02"};
  GroundTruth truth = case_ground_truth("flatyre_jackal", 36.0, std::nullopt, 0.0, 60.0);
  RunParameters parameters;
  parameters.params_json = R"({"joint":"front_right_wheel","radius_loss":0.02})";
  parameters.severity_param = "radius_loss";
  parameters.severity = 0.02;
  parameters.coverage = "outside";
  db.begin_run(key, truth, parameters);
  for (const char* diagnoser : kDiagnosers) {
    std::vector<DiagnosisEvent> events;
    for (int tick = 0; tick < 600; ++tick) {
      DiagnosisEvent e;
      e.time = 0.1 * tick;
      e.diagnoser = diagnoser;
      e.fault_class = tick >= 390 ? "AbNormalFlatyre" : kNormal;
      e.component = tick >= 390 ? "front_right_wheel" : "";
      events.push_back(e);
    }
    db.record_ticks(diagnoser, tick_segments(events));
    for (int k = 0; k < 20; ++k) {
      DiagnosisEvent e = events[static_cast<std::size_t>(k * 30)];
      e.rules = {"rule_7"};
      e.facts = {"feedback current 3.1 A"};
      db.record_detection(e);
    }
    RunScore s;
    s.case_name = "flatyre_jackal";
    s.diagnoser = diagnoser;
    s.faulty = s.detected = true;
    s.latency_s = 3.0;
    std::vector<TickTime> times(600, TickTime{0.0005, 0.0006});
    set_tick_times(s, std::move(times));
    db.record_score(s);
  }
  db.end_run();
}

void BM_WorkerStoresAndSerialisesARun(benchmark::State& state) {
  std::size_t bytes = 0;
  for (auto _ : state) {
    ResultsDatabase db(":memory:");
    write_run(db, 1);
    bytes = db.serialize().size();
    benchmark::DoNotOptimize(bytes);
  }
  state.counters["bytes"] = static_cast<double>(bytes);
}
BENCHMARK(BM_WorkerStoresAndSerialisesARun)->Unit(benchmark::kMillisecond);

void BM_RankZeroImportsARun(benchmark::State& state) {
  ResultsDatabase worker(":memory:");
  write_run(worker, 1);
  const std::vector<unsigned char> bytes = worker.serialize();
  const std::filesystem::path file = std::filesystem::temp_directory_path() /
                                     ("faultbench_bench_import_" + std::to_string(::getpid()));
  std::filesystem::remove(file);
  {
    ResultsDatabase db(file);
    for (auto _ : state) db.import_runs(bytes, "a worker");
  }
  for (const char* suffix : {"", "-wal", "-shm"}) std::filesystem::remove(file.string() + suffix);
}
BENCHMARK(BM_RankZeroImportsARun)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace faultbench::diagnosis
