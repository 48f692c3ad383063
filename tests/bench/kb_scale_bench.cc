// `faultbench kb scale` as a Google Benchmark: the Jackal ontology populated with telemetry to
// 0.343 MB and 4 MB of Turtle (the reference experiment's two sizes), then materialised in full
// (the timed part), and one more telemetry row reasoned on incrementally (a counter).

#include <benchmark/benchmark.h>

#include <string>

#include "experiments/kb_scale.h"

namespace {

void BM_KbScaleMaterialise(benchmark::State& state) {
  faultbench::experiments::KbScaleOptions options;
  options.sizes_mb = {static_cast<double>(state.range(0)) / 1000.0};
  options.ontology_path = std::string(FAULTBENCH_SOURCE_DIR) + "/kb/ontologies/jackal.ttl";
  options.timed_samples = 25;
  faultbench::experiments::KbScaleRow row;
  for (auto _ : state) {
    row = faultbench::experiments::run_kb_scale(options).front();
    state.SetIterationTime(row.materialise_seconds);
  }
  state.counters["ontology_mb"] = row.ontology_mb;
  state.counters["triples"] = static_cast<double>(row.triples);
  state.counters["inferred"] = static_cast<double>(row.inferred);
  state.counters["incremental_row_us"] = row.incremental_sample_seconds * 1e6;
  state.counters["bytes_per_triple"] = row.index_bytes_per_triple;
}
// Sizes in thousandths of a MB: 0.343 MB and 4 MB.
BENCHMARK(BM_KbScaleMaterialise)
    ->Arg(343)
    ->Arg(4000)
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond)
    ->Iterations(3);

}  // namespace
