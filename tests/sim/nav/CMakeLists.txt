faultbench_add_test(nav_test
  SOURCES pose2_test.cc known_map_test.cc ekf_test.cc scan_matcher_test.cc
          internal/ekf_motion_model_test.cc
  LIBS faultbench::nav)
