# The simulated world: Bullet physics, the robot's body, MCU and sensors, fault injection.
add_library(faultbench_sim
  faults.cc
  floor_footprint.cc
  internal/encoder_model.cc
  drive_model.cc
  internal/imu_model.cc
  internal/lidar_model.cc
  internal/power_model.cc
  world.cc
  internal/bullet_scene.cc
  internal/contact_wheels.cc
  internal/wheel_solver.cc
)
add_library(faultbench::sim ALIAS faultbench_sim)
target_include_directories(faultbench_sim PUBLIC ${FAULTBENCH_ROOT})
target_link_libraries(faultbench_sim
  PUBLIC faultbench::robots Eigen3::Eigen
  PRIVATE PkgConfig::BULLET)
