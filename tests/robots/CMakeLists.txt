faultbench_add_test(robots_test
  SOURCES config_node_test.cc robot_model_test.cc robot_params_test.cc telemetry_csv_test.cc
    telemetry_csv_reader_test.cc telemetry_json_test.cc ros1_types_test.cc
    telemetry_bag_test.cc
  LIBS faultbench::robots nlohmann_json::nlohmann_json)
# A simulated run recorded and read back: needs the runner.
faultbench_add_test(robots_telemetry_roundtrip_test SOURCES telemetry_roundtrip_test.cc
  LIBS faultbench::scenarios LABEL mission)
# A run's bag read by python3-rosbag, a reader that is not faultbench's, against the run's CSVs:
# every topic and field, the derived /tf, /joint_states and /clock, and the diagnosers' arrays on
# /diagnostics beside the robot's (the diagnosers of the regression model in the loop).
set(bag_run ${CMAKE_CURRENT_BINARY_DIR}/bag_run)
add_test(NAME robots.ARunsBagReadsBackInPython3Rosbag
  COMMAND bash -c "rm -rf \"$0\" && \"$1\" run \"$2\" --duration 40 --no-render -q --model \"$3\" \
                   --out \"$0\" && /usr/bin/python3 \"$4\" \"$0\" --diagnosers"
          ${bag_run} $<TARGET_FILE:faultbench> ${FAULTBENCH_ROOT}/scenarios/flatyre_jackal.yaml
          ${FAULTBENCH_REGRESSION_MODEL_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/check_bag_with_rosbag.py)
set_tests_properties(robots.ARunsBagReadsBackInPython3Rosbag PROPERTIES
  FIXTURES_REQUIRED regression_model LABELS mission TIMEOUT 600)
