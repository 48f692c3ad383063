// The online diagnoser's time per tick, for docs/performance.md and docs/diagnosis.md (issue
// target: p99 under 1 ms). A J48 is trained on the seven scenarios, seeds 1 and 2: the small
// model on 16 s runs (fault at 6 s, a tree of about 50 leaves), the campaign's model as
// scenarios/paper.yaml trains it, on 60 s runs with the fault at two onsets (15 s and 30 s, a
// tree of about 140 leaves, the size that made the reference campaign's ticks slow when each
// leaf was a rule over its whole path). A 60 s flatyre run of another seed (fault at 20 s) is
// kept in memory and fed to a fresh diagnoser per iteration. Counters: the mean, median and p99 of
// the wall time the diagnoser itself records per tick (from its feature row: ML, KB update,
// conclusions, publishing), and the median and p99 of the thread CPU time of the calls that close a
// tick.

#include <benchmark/benchmark.h>

#include <time.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <memory>
#include <numeric>
#include <string>
#include <vector>

#include "diagnosis/dataset.h"
#include "diagnosis/fault_rules.h"
#include "diagnosis/internal/two_tier_diagnoser.h"
#include "diagnosis/nominal_envelope.h"
#include "ml/j48.h"
#include "scenarios/internal/training_datasets.h"
#include "scenarios/scenario_loader.h"

namespace faultbench {
namespace {

constexpr auto kKind = diagnosis::FeatureSetKind::kExtended;

std::string source(const std::string& relative) {
  return std::string(FAULTBENCH_SOURCE_DIR).append("/").append(relative);
}

enum class ModelSize { kSmall, kCampaign };

struct Fixture {
  diagnosis::ModelBundle bundle;
  std::size_t tree_leaves = 0;
  std::vector<robots::TopicMessage> messages;
  std::int64_t end_ns = 0;
};

Fixture make_fixture(ModelSize size) {
  Fixture out;
  const bool campaign = size == ModelSize::kCampaign;
  const std::string dir =
      (std::filesystem::temp_directory_path() /
       (campaign ? "faultbench_diagnoser_bench_campaign" : "faultbench_diagnoser_bench"))
          .string();
  std::filesystem::create_directories(dir);
  std::vector<diagnosis::LabelledRun> runs;
  const std::vector<double> onsets = campaign ? std::vector<double>{15.0, 30.0} : std::vector{6.0};
  for (std::uint64_t seed : {1u, 2u}) {
    for (double onset : onsets) {
      scenarios::internal::DatasetRunOptions options;
      options.seed = seed;
      options.duration = campaign ? 60.0 : 16.0;
      options.onset_time = onset;
      options.kinds = {kKind};
      auto sets = scenarios::internal::build_reference_datasets(source("scenarios"), options);
      for (auto& r : sets.at(kKind)) runs.push_back(std::move(r));
    }
  }
  {
    auto tree = std::make_unique<ml::J48>();
    const ml::Dataset train = diagnosis::group_runs(runs).train;
    tree->train(train);
    out.tree_leaves = tree->num_leaves();
    out.bundle.ontology_files =
        diagnosis::write_learned_ontology(*tree, train, kKind, source("kb/ontologies"), dir);
    out.bundle.feature_set = kKind;
    out.bundle.fingerprint = diagnosis::feature_fingerprint(kKind, out.bundle.feature_params);
    out.bundle.class_names = diagnosis::dataset_class_labels();
    out.bundle.classifiers["j48"] = std::move(tree);
    scenarios::internal::DatasetRunOptions options;
    options.seed = 7;
    options.duration = 60.0;
    options.onset_time = 20.0;
    const auto spec = scenarios::internal::with_options(
        scenarios::load_scenario(source("scenarios/flatyre_jackal.yaml")), options);
    scenarios::RunOptions run;
    run.observer = [&](const robots::TopicMessage& m) { out.messages.push_back(m); };
    scenarios::run_scenario(spec, run);
    out.end_ns = 60'000'000'000;
  }
  return out;
}

const Fixture& fixture(ModelSize size) {
  static const Fixture small = make_fixture(ModelSize::kSmall);
  if (size == ModelSize::kSmall) return small;
  static const Fixture campaign = make_fixture(ModelSize::kCampaign);
  return campaign;
}

// CPU seconds of this thread: unlike the wall time, not inflated when the scheduler runs
// another process in the middle of a tick (the 2-core machine is shared).
double thread_cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return double(ts.tv_sec) + double(ts.tv_nsec) * 1e-9;
}

void diagnoser_tick(benchmark::State& state, diagnosis::internal::DiagnoserMode mode,
                    ModelSize size) {
  const Fixture& f = fixture(size);
  std::vector<double> all, cpu;
  double inferred = 0.0, live = 0.0;
  for (auto _ : state) {
    state.PauseTiming();
    diagnosis::internal::TwoTierDiagnoser d(f.bundle, mode);
    state.ResumeTiming();
    for (const robots::TopicMessage& m : f.messages) {
      const double before = thread_cpu_seconds();
      const auto events = d.on_message(m);
      // The call that closes a tick does that tick's work (and takes its one message in).
      if (!events.empty()) cpu.push_back((thread_cpu_seconds() - before) / double(events.size()));
    }
    benchmark::DoNotOptimize(d.advance_to(f.end_ns));
    d.take_published();
    for (const base::CpuWallSeconds& t : d.tick_times()) all.push_back(t.wall);
    inferred = double(d.inferred_triples());
    live = double(d.live_triples());
  }
  std::sort(all.begin(), all.end());
  const auto at = [&](double q) {
    return all[std::min(all.size() - 1, std::size_t(q * all.size()))];
  };
  std::sort(cpu.begin(), cpu.end());
  state.counters["tick_cpu_p50_ms"] = cpu[cpu.size() / 2] * 1e3;
  state.counters["tick_cpu_p99_ms"] = cpu[std::min(cpu.size() - 1, cpu.size() * 99 / 100)] * 1e3;
  state.counters["ticks"] = double(all.size());
  state.counters["tree_leaves"] = double(f.tree_leaves);
  state.counters["live_triples"] = live;
  state.counters["inferred_triples"] = inferred;
  state.counters["tick_mean_ms"] = std::accumulate(all.begin(), all.end(), 0.0) / all.size() * 1e3;
  state.counters["tick_p50_ms"] = at(0.5) * 1e3;
  state.counters["tick_p99_ms"] = at(0.99) * 1e3;
  state.counters["tick_max_ms"] = all.back() * 1e3;
}

BENCHMARK_CAPTURE(diagnoser_tick, two_tier, diagnosis::internal::DiagnoserMode::kTwoTier,
                  ModelSize::kSmall)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(5);
BENCHMARK_CAPTURE(diagnoser_tick, kb_only, diagnosis::internal::DiagnoserMode::kKbOnly,
                  ModelSize::kSmall)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(5);
BENCHMARK_CAPTURE(diagnoser_tick, ml_only, diagnosis::internal::DiagnoserMode::kMlOnly,
                  ModelSize::kSmall)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(5);
BENCHMARK_CAPTURE(diagnoser_tick, two_tier_campaign_model,
                  diagnosis::internal::DiagnoserMode::kTwoTier, ModelSize::kCampaign)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(5);
BENCHMARK_CAPTURE(diagnoser_tick, kb_only_campaign_model,
                  diagnosis::internal::DiagnoserMode::kKbOnly, ModelSize::kCampaign)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(5);

}  // namespace
}  // namespace faultbench
