# Scenario files, their strict loader, the runner that wires sim -> navigation -> outputs with a
# supervisor (the diagnoser) in the loop, and the reference campaign's labelled data sets.
add_library(faultbench_scenarios
  scenario_loader.cc
  navigation_loader.cc
  known_map.cc
  output_directory.cc
  runner.cc
  mission_actions.cc
  supervisor.cc
  training_datasets.cc
  campaign.cc
  campaign_training.cc
  campaign_evaluation.cc
  campaign_renders.cc
  run_renders.cc
)
add_library(faultbench::scenarios ALIAS faultbench_scenarios)
target_include_directories(faultbench_scenarios PUBLIC ${FAULTBENCH_ROOT})
target_link_libraries(faultbench_scenarios
  PUBLIC faultbench::sim faultbench::nav faultbench::robots faultbench::diagnosis
  faultbench::renders
  PRIVATE nlohmann_json::nlohmann_json)
