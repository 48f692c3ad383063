# The diagnoser: telemetry -> features -> the learning tier -> the knowledge tier -> diagnosis
# events, scored against the ground truth, and the results of campaigns. It reads telemetry as
# robots/ messages and knows nothing of the simulator.
add_library(faultbench_diagnosis
  dataset.cc
  intervals.cc
  diagnoser.cc
  diagnosers.cc
  diagnosis_event.cc
  external_diagnoser.cc
  internal/chained_tree_rules.cc
  internal/child_process.cc
  fault_rules.cc
  features.cc
  model_directory.cc
  parsed_ontology.cc
  nominal_envelope.cc
  results.cc
  results_database.cc
  route_reference.cc
  internal/ros_baseline.cc
  internal/ros_baseline_diagnoser.cc
  scoring.cc
  sweep_curves.cc
  tick_segments.cc
  telemetry_run.cc
  tree_to_rules.cc
  internal/tick_conclusions.cc
  internal/tick_graph.cc
  internal/two_tier_diagnoser.cc
)
add_library(faultbench::diagnosis ALIAS faultbench_diagnosis)
target_include_directories(faultbench_diagnosis PUBLIC ${FAULTBENCH_ROOT})
target_link_libraries(faultbench_diagnosis
  PUBLIC faultbench::robots faultbench::ml faultbench::kb
  PRIVATE PkgConfig::SQLITE3 nlohmann_json::nlohmann_json)
