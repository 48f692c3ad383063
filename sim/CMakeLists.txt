# The simulated world: Bullet physics, the robot's body, MCU and sensors, fault injection.
add_library(faultbench_sim
  faults.cc
  encoder_model.cc
  drive_model.cc
  imu_model.cc
  lidar_model.cc
  power_model.cc
  world.cc
  internal/bullet_scene.cc
)
add_library(faultbench::sim ALIAS faultbench_sim)
target_include_directories(faultbench_sim PUBLIC ${FAULTBENCH_ROOT})
target_link_libraries(faultbench_sim
  PUBLIC faultbench::robots faultbench::nav Eigen3::Eigen
  PRIVATE PkgConfig::BULLET)
