# What a robot is and says: URDF model, parameters, messages, topics, telemetry CSV.
add_library(faultbench_robots
  config_node.cc
  diagnoser_arrays.cc
  robot_model.cc
  robot_params.cc
  telemetry_bus.cc
  telemetry_csv.cc
  telemetry_csv_reader.cc
  telemetry_json.cc
)
add_library(faultbench::robots ALIAS faultbench_robots)
target_include_directories(faultbench_robots PUBLIC ${FAULTBENCH_ROOT})
target_link_libraries(faultbench_robots
  PUBLIC faultbench::base Eigen3::Eigen
  PRIVATE PkgConfig::URDFDOM yaml-cpp nlohmann_json::nlohmann_json)
