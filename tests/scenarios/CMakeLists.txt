faultbench_add_test(scenarios_test
  SOURCES scenario_loader_test.cc output_directory_test.cc determinism_test.cc campaign_test.cc
  LIBS faultbench::scenarios)
faultbench_add_test(scenario_regression_test
  SOURCES scenario_regression_test.cc recorded_run.cc
  LIBS faultbench::scenarios)
# Short runs of two scenarios made into data sets (about 1 s).
faultbench_add_test(scenarios_training_datasets_test SOURCES training_datasets_test.cc
  LIBS faultbench::scenarios)
faultbench_add_test(closed_loop_test
  SOURCES closed_loop_test.cc scripted_supervisor.cc
  LIBS faultbench::scenarios)
# The online diagnoser on held-out seeds: a small model trained once, then the five faults, the
# two fault-free missions and a recorded run diagnosed offline.
faultbench_add_test(scenario_diagnosis_regression_test SOURCES diagnosis_regression_test.cc
  LIBS faultbench::scenarios PREFIX scenario.)
