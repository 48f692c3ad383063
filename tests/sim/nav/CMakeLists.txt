faultbench_add_test(nav_test
  SOURCES pose2_test.cc known_map_test.cc
  global_planner_test.cc
  path_follower_test.cc
  goal_manager_test.cc
  goal_manager_commands_test.cc
  diff_drive_test.cc
  ekf_test.cc
  scan_matcher_test.cc
  internal/ekf_motion_model_test.cc
  LIBS faultbench::nav)
