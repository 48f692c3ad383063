faultbench_add_test(robots_test
  SOURCES config_node_test.cc robot_model_test.cc robot_params_test.cc telemetry_csv_test.cc
    telemetry_csv_reader_test.cc telemetry_json_test.cc
  LIBS faultbench::robots nlohmann_json::nlohmann_json)
# A simulated run recorded and read back: needs the runner.
faultbench_add_test(robots_telemetry_roundtrip_test SOURCES telemetry_roundtrip_test.cc
  LIBS faultbench::scenarios LABEL mission)
