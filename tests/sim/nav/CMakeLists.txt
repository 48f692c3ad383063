faultbench_add_test(nav_test
  SOURCES pose2_test.cc known_map_test.cc
  LIBS faultbench::nav)
