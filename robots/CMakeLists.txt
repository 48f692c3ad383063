# What a robot is and says: URDF model, parameters, messages, topics, telemetry CSV and bags.
add_library(faultbench_robots
  config_node.cc
  diagnoser_arrays.cc
  internal/debian_ros1_definitions.cc
  recorded_telemetry.cc
  robot_model.cc
  robot_params.cc
  ros1_types.cc
  telemetry_bag.cc
  telemetry_bus.cc
  telemetry_csv.cc
  telemetry_csv_reader.cc
  telemetry_json.cc
)
# ROS 1's generated message headers compile as C++17, not as C++20 (std::allocator<void>::rebind).
set_source_files_properties(internal/debian_ros1_definitions.cc PROPERTIES COMPILE_OPTIONS -std=c++17)
add_library(faultbench::robots ALIAS faultbench_robots)
target_include_directories(faultbench_robots PUBLIC ${FAULTBENCH_ROOT})
target_link_libraries(faultbench_robots
  PUBLIC faultbench::base Eigen3::Eigen
  PRIVATE PkgConfig::URDFDOM yaml-cpp nlohmann_json::nlohmann_json faultbench_rosbag)
