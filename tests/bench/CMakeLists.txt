# Navigation benchmarks (sim/nav): speed of the scan matcher, for docs/performance.md.
add_executable(faultbench_bench_nav scan_matcher_bench.cc)
target_link_libraries(faultbench_bench_nav
  PRIVATE faultbench::nav benchmark::benchmark benchmark::benchmark_main)
