// The cost of localising against the known map: one point-to-line ICP match of a 512-beam scan
// in the bench arena, from a guess 0.25 m and 0.1 rad off, as MapLocaliser does per scan.

#include <benchmark/benchmark.h>

#include <vector>

#include "sim/nav/scan_matcher.h"
#include "tests/sim/nav/arena_scans.h"

namespace faultbench::sim::nav {
namespace {

void BM_ScanMatch512Beams(benchmark::State& state) {
  const KnownMap map = test_support::bench_arena();
  const ScanMatcher matcher(map, ScanMatcherConfig{});
  const test_support::LidarModel lidar;
  const Pose2 X_BL{0.12, 0.0, 0.0};
  const Pose2 truth{0.4, -0.3, 0.5};
  const std::vector<float> ranges = test_support::cast_scan(map, truth, X_BL, lidar);
  const LaserScanView scan = test_support::view_of(lidar, ranges);
  const Pose2 guess{truth.x + 0.2, truth.y - 0.15, truth.yaw + 0.1};
  for (auto _ : state) {
    ScanMatch m = matcher.match(scan, X_BL, guess);
    benchmark::DoNotOptimize(m);
  }
}
BENCHMARK(BM_ScanMatch512Beams)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace faultbench::sim::nav
