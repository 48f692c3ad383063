faultbench_add_test(scenarios_test
  SOURCES scenario_loader_test.cc output_directory_test.cc fault_params_test.cc
  LIBS faultbench::scenarios)
faultbench_add_test(scenarios_mission_test
  SOURCES determinism_test.cc campaign_test.cc campaign_runner_test.cc campaign_sweep_test.cc
    obstacle_drop_test.cc
  LIBS faultbench::scenarios nlohmann_json::nlohmann_json LABEL mission)

# The eight shipped scenarios over 150 s, simulated once per ctest run by the fixture tests
# scenario.RecordMission.<name> into ${FAULTBENCH_MISSIONS_DIR}/<name> (CSVs, run.json and
# truth.csv); the scenario regression and ROS-baseline mission tests read them back.
add_executable(record_mission record_mission_main.cc truth_csv.cc)
target_link_libraries(record_mission PRIVATE faultbench::scenarios)
target_include_directories(record_mission PRIVATE ${FAULTBENCH_ROOT})
foreach(mission IN LISTS FAULTBENCH_MISSIONS)
  add_test(NAME scenario.RecordMission.${mission}
           COMMAND record_mission ${FAULTBENCH_ROOT}/scenarios/${mission}.yaml
                   ${FAULTBENCH_MISSION_SECONDS} ${FAULTBENCH_MISSIONS_DIR}/${mission})
  set_tests_properties(scenario.RecordMission.${mission} PROPERTIES
    FIXTURES_SETUP recorded_missions LABELS mission TIMEOUT 900)
endforeach()
faultbench_add_test(scenario_regression_test
  SOURCES scenario_regression_test.cc recorded_run.cc truth_csv.cc
  LIBS faultbench::scenarios nlohmann_json::nlohmann_json LABEL mission
  PROPERTIES FIXTURES_REQUIRED recorded_missions)
target_compile_definitions(scenario_regression_test PRIVATE
  FAULTBENCH_MISSIONS_DIR="${FAULTBENCH_MISSIONS_DIR}"
  FAULTBENCH_MISSION_SECONDS=${FAULTBENCH_MISSION_SECONDS})

# Short runs of two scenarios made into data sets (about 1 s).
faultbench_add_test(scenarios_training_datasets_test SOURCES training_datasets_test.cc
  LIBS faultbench::scenarios LABEL mission)
faultbench_add_test(closed_loop_test
  SOURCES closed_loop_test.cc scripted_supervisor.cc
  LIBS faultbench::scenarios LABEL mission)
# The online diagnoser on a held-out seed: the model of regression_campaign.yaml, trained once per
# ctest run by `faultbench train` (a fixture), then the five faults, the two fault-free missions
# and a recorded run diagnosed offline.
set(regression_model ${FAULTBENCH_REGRESSION_MODEL_DIR})
add_test(NAME scenario.DiagnosisRegressionModel
         COMMAND faultbench train ${CMAKE_CURRENT_SOURCE_DIR}/regression_campaign.yaml
                 --out ${regression_model} --quiet)
set_tests_properties(scenario.DiagnosisRegressionModel PROPERTIES
  FIXTURES_SETUP regression_model LABELS mission TIMEOUT 900)
faultbench_add_test(scenario_diagnosis_regression_test SOURCES diagnosis_regression_test.cc
  LIBS faultbench::scenarios PREFIX scenario. LABEL mission
  PROPERTIES FIXTURES_REQUIRED regression_model)
target_compile_definitions(scenario_diagnosis_regression_test PRIVATE
  FAULTBENCH_REGRESSION_MODEL_DIR="${regression_model}")
# The measured targets (latency, stability, false alarms) are the reference build's (GCC,
# Release: scripts/build.sh), as the golden digests are: another compiler rounds some arithmetic
# otherwise, so the sanitizer pass simulates other missions and trains another model. There the
# tests still run every mission and assert detection and isolation.
if(NOT FAULTBENCH_SANITIZE AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND
   CMAKE_BUILD_TYPE STREQUAL "Release")
  target_compile_definitions(scenario_diagnosis_regression_test PRIVATE
    FAULTBENCH_REFERENCE_BUILD=1)
endif()
