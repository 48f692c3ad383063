# Scenario files, their strict loader, and the runner that wires sim -> navigation -> outputs,
# with a supervisor (the diagnoser) in the loop.
add_library(faultbench_scenarios
  scenario_loader.cc
  navigation_loader.cc
  known_map.cc
  output_directory.cc
  runner.cc
  supervisor.cc
  mission_actions.cc
)
add_library(faultbench::scenarios ALIAS faultbench_scenarios)
target_include_directories(faultbench_scenarios PUBLIC ${FAULTBENCH_ROOT})
target_link_libraries(faultbench_scenarios
  PUBLIC faultbench::sim faultbench::nav faultbench::robots faultbench::diagnosis
  PRIVATE nlohmann_json::nlohmann_json)
