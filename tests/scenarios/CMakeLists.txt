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
# The online diagnoser on a held-out seed: the model of regression_campaign.yaml, trained once per
# ctest run by `faultbench train` (a fixture), then the five faults, the two fault-free missions
# and a recorded run diagnosed offline.
set(regression_model ${CMAKE_CURRENT_BINARY_DIR}/regression_model)
add_test(NAME scenario.DiagnosisRegressionModel
         COMMAND faultbench train ${CMAKE_CURRENT_SOURCE_DIR}/regression_campaign.yaml
                 --out ${regression_model} --quiet)
set_tests_properties(scenario.DiagnosisRegressionModel PROPERTIES
  FIXTURES_SETUP regression_model TIMEOUT 600)
faultbench_add_test(scenario_diagnosis_regression_test SOURCES diagnosis_regression_test.cc
  LIBS faultbench::scenarios PREFIX scenario.
  PROPERTIES FIXTURES_REQUIRED regression_model)
target_compile_definitions(scenario_diagnosis_regression_test PRIVATE
  FAULTBENCH_REGRESSION_MODEL_DIR="${regression_model}")
