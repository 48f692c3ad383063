faultbench_add_test(robots_test
  SOURCES config_node_test.cc robot_model_test.cc robot_params_test.cc telemetry_csv_test.cc
  LIBS faultbench::robots)
