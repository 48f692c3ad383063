# The robot's onboard navigation software: EKF, localisation, planner, controller, goals.
add_library(faultbench_nav
  pose2.cc
  known_map.cc
  global_planner.cc
  path_follower.cc
  goal_manager.cc
  mission_command.cc
  diff_drive.cc
  ekf.cc
  scan_matcher.cc
  internal/ekf_motion_model.cc
  navigation_stack.cc
)
add_library(faultbench::nav ALIAS faultbench_nav)
target_include_directories(faultbench_nav PUBLIC ${FAULTBENCH_ROOT})
target_link_libraries(faultbench_nav
  PUBLIC faultbench::base faultbench::robots Eigen3::Eigen
  PRIVATE faultbench_ompl)
