# Read-only consumers of recorded runs: plots (PLplot), later renders and reports.
add_library(faultbench_renders
  plot.cc
  run_plots.cc
)
add_library(faultbench::renders ALIAS faultbench_renders)
target_include_directories(faultbench_renders PUBLIC ${FAULTBENCH_ROOT})
target_link_libraries(faultbench_renders
  PUBLIC faultbench::robots
  PRIVATE PkgConfig::PLPLOT nlohmann_json::nlohmann_json)
