# Navigation benchmarks (sim/nav): speed of the scan matcher, for docs/performance.md.
add_executable(faultbench_bench_nav scan_matcher_bench.cc)
target_link_libraries(faultbench_bench_nav
  PRIVATE faultbench::nav benchmark::benchmark benchmark::benchmark_main)

# Simulator benchmarks: the 300 s baseline mission (real-time factor, peak memory), one lidar
# scan and one physics step, for docs/performance.md.
add_executable(faultbench_bench_sim mission_bench.cc)
target_link_libraries(faultbench_bench_sim
  PRIVATE faultbench::scenarios benchmark::benchmark benchmark::benchmark_main)
target_compile_definitions(faultbench_bench_sim PRIVATE FAULTBENCH_SOURCE_DIR="${FAULTBENCH_ROOT}")

# Learning-tier benchmarks (ml): build time on glass per algorithm, MLP throughput.
add_executable(faultbench_bench_ml ml_bench.cc)
target_link_libraries(faultbench_bench_ml
  PRIVATE faultbench::ml benchmark::benchmark benchmark::benchmark_main)
target_compile_definitions(faultbench_bench_ml PRIVATE FAULTBENCH_SOURCE_DIR="${FAULTBENCH_ROOT}")

# Knowledge-tier benchmarks (kb): Turtle and RDF/XML reading, store insertion and removal,
# materialisation, SPARQL; kb_rasqal_engine_bench.cc measures the alternative of binding the
# store to Rasqal's own query engine, so it uses Rasqal directly.
add_executable(faultbench_bench_kb kb_bench.cc kb_rasqal_engine_bench.cc)
target_link_libraries(faultbench_bench_kb
  PRIVATE faultbench::kb PkgConfig::RASQAL benchmark::benchmark benchmark::benchmark_main)
target_compile_definitions(faultbench_bench_kb PRIVATE FAULTBENCH_SOURCE_DIR="${FAULTBENCH_ROOT}")

# `faultbench kb scale` as a benchmark: the Jackal ontology populated to 0.343 MB and 4 MB of
# Turtle, materialised; one more telemetry row reasoned on incrementally.
add_executable(faultbench_bench_kb_scale kb_scale_bench.cc)
target_link_libraries(faultbench_bench_kb_scale
  PRIVATE faultbench::experiments benchmark::benchmark benchmark::benchmark_main)
target_compile_definitions(faultbench_bench_kb_scale PRIVATE FAULTBENCH_SOURCE_DIR="${FAULTBENCH_ROOT}")

# Diagnosis-tier input: features per tick for each feature set, and reading a recorded run back.
add_executable(faultbench_bench_features features_bench.cc)
target_link_libraries(faultbench_bench_features
  PRIVATE faultbench::scenarios benchmark::benchmark benchmark::benchmark_main)
target_compile_definitions(faultbench_bench_features PRIVATE FAULTBENCH_SOURCE_DIR="${FAULTBENCH_ROOT}")

# The online diagnoser's time per tick in each mode (two_tier, kb_only, ml_only): mean, median
# and p99 of its own per-tick wall times over a 60 s flatyre run.
add_executable(faultbench_bench_diagnoser diagnoser_bench.cc)
target_link_libraries(faultbench_bench_diagnoser
  PRIVATE faultbench::scenarios benchmark::benchmark benchmark::benchmark_main)
target_compile_definitions(faultbench_bench_diagnoser PRIVATE FAULTBENCH_SOURCE_DIR="${FAULTBENCH_ROOT}")

# Off-screen renders (renders): one frame of a recorded run at 1280x720 on OSMesa, top-down
# and chase, and the PNG it is written as.
add_executable(faultbench_bench_renders render_bench.cc)
target_link_libraries(faultbench_bench_renders
  PRIVATE faultbench::renders faultbench::scenarios benchmark::benchmark benchmark::benchmark_main)
target_compile_definitions(faultbench_bench_renders PRIVATE FAULTBENCH_SOURCE_DIR="${FAULTBENCH_ROOT}")

# A campaign's results database at scale: a worker's run stored and serialised, and imported by
# rank 0 (docs/performance.md, campaigns at scale).
add_executable(faultbench_bench_results results_bench.cc)
target_link_libraries(faultbench_bench_results
  PRIVATE faultbench::diagnosis benchmark::benchmark benchmark::benchmark_main)

# Recording benchmarks: a run's messages written as CSVs and as a ROS 1 bag.
add_executable(faultbench_bench_telemetry telemetry_bench.cc)
target_link_libraries(faultbench_bench_telemetry
  PRIVATE faultbench::scenarios benchmark::benchmark benchmark::benchmark_main)
target_compile_definitions(faultbench_bench_telemetry
  PRIVATE FAULTBENCH_SOURCE_DIR="${FAULTBENCH_ROOT}")
