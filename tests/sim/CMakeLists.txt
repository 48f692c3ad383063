faultbench_add_test(sim_test
  SOURCES world_test.cc faults_test.cc sensor_models_test.cc sensor_faults_test.cc
          floor_footprint_test.cc
          internal/bullet_scene_test.cc
  LIBS faultbench::sim)
add_subdirectory(nav)
