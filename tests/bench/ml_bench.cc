// The learning tier's speed, for docs/ml.md: build time on glass per algorithm (the reference
// experiment's Table 6, Weka on the JVM: J48 0.04 s, NB 0.001 s, SMO 0.2 s, logistic 0.19 s,
// MLP 0.4 s) and MLP training throughput on a synthetic 50,000 x 40 set (500 epochs).

#include <benchmark/benchmark.h>

#include <string>
#include <vector>

#include "base/random.h"
#include "ml/arff.h"
#include "ml/classifier.h"
#include "ml/mlp.h"

namespace faultbench::ml {
namespace {

const Dataset& glass() {
  static const Dataset data = read_arff(FAULTBENCH_SOURCE_DIR "/ml/data/glass.arff");
  return data;
}

void BM_BuildOnGlass(benchmark::State& state, const char* algorithm) {
  for (auto _ : state) {
    auto model = make_classifier(algorithm);
    model->train(glass());
    benchmark::DoNotOptimize(model);
  }
}
BENCHMARK_CAPTURE(BM_BuildOnGlass, j48, "j48")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_BuildOnGlass, nb, "nb")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_BuildOnGlass, svm, "svm")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_BuildOnGlass, logistic, "logistic")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_BuildOnGlass, mlp, "mlp")->Unit(benchmark::kMillisecond);

// 50,000 rows of 40 standard normal features; five classes by bands of a fixed projection.
const Dataset& synthetic() {
  static const Dataset data = [] {
    Dataset d;
    d.relation = "synthetic";
    for (int a = 0; a < 40; ++a) {
      std::string name = std::to_string(a);
      name.insert(name.begin(), 'f');
      d.attributes.push_back(Attribute{name, AttributeType::kNumeric, {}, {}});
    }
    d.attributes.push_back(Attribute{"c", AttributeType::kNominal, {"a", "b", "c", "d", "e"}, {}});
    d.class_index = 40;
    base::Rng rng(7);
    for (int i = 0; i < 50000; ++i) {
      std::vector<double> row(41);
      double s = 0.0;
      for (int a = 0; a < 40; ++a) {
        row[static_cast<std::size_t>(a)] = rng.normal(0.0, 1.0);
        s += row[static_cast<std::size_t>(a)] * ((a % 3) - 1);
      }
      row[40] = s < -2 ? 0 : s < -0.5 ? 1 : s < 0.5 ? 2 : s < 2 ? 3 : 4;
      d.add_row(std::move(row));
    }
    return d;
  }();
  return data;
}

// Arguments: epochs, batch size (1 is Weka's per-instance update).
void BM_MlpSynthetic50kx40(benchmark::State& state) {
  MlpOptions o;
  o.epochs = static_cast<int>(state.range(0));
  o.batch_size = static_cast<int>(state.range(1));
  const Dataset& data = synthetic();
  for (auto _ : state) {
    Mlp mlp(o);
    mlp.train(data);
    benchmark::DoNotOptimize(mlp);
  }
  state.counters["rows_x_epochs_per_s"] =
      benchmark::Counter(static_cast<double>(data.num_rows()) * o.epochs,
                         benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_MlpSynthetic50kx40)
    ->Args({500, 1})
    ->Args({500, 32})
    ->Args({500, 256})
    ->Iterations(1)
    ->Unit(benchmark::kSecond);

}  // namespace
}  // namespace faultbench::ml
