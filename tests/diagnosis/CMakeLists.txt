faultbench_add_test(diagnosis_tree_to_rules_test SOURCES tree_to_rules_test.cc
  LIBS faultbench::diagnosis PREFIX diagnosis.)
faultbench_add_test(diagnosis_ros_baseline_test SOURCES ros_baseline_test.cc
  LIBS faultbench::diagnosis PREFIX diagnosis.)
faultbench_add_test(diagnosis_scoring_test SOURCES scoring_test.cc
  LIBS faultbench::diagnosis PREFIX diagnosis.)
faultbench_add_test(diagnosis_intervals_test SOURCES intervals_test.cc
  LIBS faultbench::diagnosis PREFIX diagnosis.)
faultbench_add_test(diagnosis_tick_segments_test SOURCES tick_segments_test.cc
  LIBS faultbench::diagnosis PREFIX diagnosis.)
faultbench_add_test(diagnosis_results_test SOURCES results_test.cc
  LIBS faultbench::diagnosis nlohmann_json::nlohmann_json PkgConfig::SQLITE3 PREFIX diagnosis.)

faultbench_add_test(diagnosis_external_diagnoser_test SOURCES external_diagnoser_test.cc
  LIBS faultbench::diagnosis PREFIX diagnosis.)
faultbench_add_test(diagnosis_nominal_envelope_test SOURCES nominal_envelope_test.cc
  LIBS faultbench::diagnosis PREFIX diagnosis.)
faultbench_add_test(diagnosis_features_test SOURCES features_test.cc
  LIBS faultbench::diagnosis PREFIX diagnosis.)
faultbench_add_test(diagnosis_dataset_test SOURCES dataset_test.cc
  LIBS faultbench::diagnosis PREFIX diagnosis.)

# The baseline on the shipped scenarios' telemetry: the seven 150 s missions the fixture
# scenario.RecordMission.<name> recorded (tests/scenarios/CMakeLists.txt).
faultbench_add_test(diagnosis_ros_baseline_mission_test SOURCES ros_baseline_mission_test.cc
  LIBS faultbench::diagnosis PREFIX diagnosis. LABEL mission
  PROPERTIES FIXTURES_REQUIRED recorded_missions)
target_compile_definitions(diagnosis_ros_baseline_mission_test PRIVATE
  FAULTBENCH_MISSIONS_DIR="${FAULTBENCH_MISSIONS_DIR}")
faultbench_add_test(diagnosis_model_directory_test SOURCES model_directory_test.cc
  LIBS faultbench::diagnosis nlohmann_json::nlohmann_json PREFIX diagnosis.)
faultbench_add_test(diagnosis_fault_rules_test SOURCES fault_rules_test.cc
  LIBS faultbench::diagnosis PREFIX diagnosis.)
# The two-tier diagnoser's model: the regression campaign's (tests/CMakeLists.txt), whose runs
# last long enough for the route residuals to learn two laps.
faultbench_add_test(diagnosis_two_tier_diagnoser_test SOURCES two_tier_diagnoser_test.cc
  LIBS faultbench::scenarios PREFIX diagnosis. LABEL mission
  PROPERTIES FIXTURES_REQUIRED regression_model)
target_compile_definitions(diagnosis_two_tier_diagnoser_test PRIVATE
  FAULTBENCH_REGRESSION_MODEL_DIR="${FAULTBENCH_REGRESSION_MODEL_DIR}")
faultbench_add_test(diagnosis_route_reference_test SOURCES route_reference_test.cc
  LIBS faultbench::diagnosis PREFIX diagnosis.)
faultbench_add_test(diagnosis_parsed_ontology_test SOURCES parsed_ontology_test.cc
  LIBS faultbench::diagnosis PREFIX diagnosis.)
