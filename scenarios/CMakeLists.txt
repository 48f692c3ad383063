# Scenario files, their strict loader, the runner that wires sim -> navigation -> outputs with a
# supervisor (the diagnoser) in the loop, and the reference campaign's labelled data sets.
add_library(faultbench_scenarios
  scenario_loader.cc
  internal/navigation_loader.cc
  internal/known_map.cc
  internal/output_directory.cc
  runner.cc
  internal/mission_actions.cc
  supervisor.cc
  internal/training_datasets.cc
  campaign.cc
  fault_truth.cc
  fault_params.cc
  internal/sweep_variants.cc
  campaign_training.cc
  campaign_evaluation.cc
  internal/campaign_renders.cc
  model_training.cc
  campaign_runner.cc
  internal/campaign_results.cc
  campaign_merge.cc
  run_renders.cc
)
add_library(faultbench::scenarios ALIAS faultbench_scenarios)
target_include_directories(faultbench_scenarios PUBLIC ${FAULTBENCH_ROOT})
target_link_libraries(faultbench_scenarios
  PUBLIC faultbench::sim faultbench::nav faultbench::robots faultbench::diagnosis
  faultbench::experiments faultbench::renders
  PRIVATE nlohmann_json::nlohmann_json yaml-cpp)
