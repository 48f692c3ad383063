include(GoogleTest)

# Every test carries one label (tests/README.md): `unit` (one piece, inline inputs), `mission`
# (simulates missions or reads recorded ones) or `external` (its subject is an outside tool:
# the OWL API, Konclude). The Release pass runs all three, the sanitizer pass `unit` and
# `mission`.
#
# faultbench_add_test(NAME SOURCES... LIBS ... [PREFIX p] [LABEL unit|mission]
#                     [PROPERTIES ...]): one GoogleTest executable registered with ctest; PREFIX
# is put before each test's name (`ctest -R ml` selects the ML tier's); LABEL is `unit` unless
# given.
function(faultbench_add_test name)
  cmake_parse_arguments(ARG "" "PREFIX;LABEL" "SOURCES;LIBS;PROPERTIES" ${ARGN})
  if(NOT ARG_LABEL)
    set(ARG_LABEL unit)
  endif()
  add_executable(${name} ${ARG_SOURCES})
  # One translation unit per executable: GoogleTest's and the project's headers parsed once, not
  # once per source (docs/performance.md, the test run).
  set_target_properties(${name} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 0)
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    # GCC takes every source of a unity build for a header and warns that a fixture in an
    # anonymous namespace is a base of a test class: true of headers, not of these sources.
    target_compile_options(${name} PRIVATE -Wno-subobject-linkage)
  endif()
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gmock GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE FAULTBENCH_SOURCE_DIR="${FAULTBENCH_ROOT}")
  gtest_discover_tests(${name} TEST_PREFIX "${ARG_PREFIX}" DISCOVERY_TIMEOUT 60
                       PROPERTIES LABELS ${ARG_LABEL} ${ARG_PROPERTIES})
endfunction()

# The recorded missions that the mission tests share (tests/scenarios/CMakeLists.txt).
set(FAULTBENCH_MISSIONS baseline_jackal weightedbaseline_jackal flatyre_jackal imuIntercept_jackal
    lidarIntercept_jackal odomDrift_jackal unseenObstacle_jackal drift_during_deflation_jackal)
set(FAULTBENCH_MISSION_SECONDS 150)
set(FAULTBENCH_MISSIONS_DIR ${CMAKE_BINARY_DIR}/tests/missions)
# The online model of the reference campaign's training (tests/scenarios/regression_campaign.yaml),
# trained once per ctest run by the fixture scenario.DiagnosisRegressionModel (FIXTURES_SETUP
# regression_model) and shared by the diagnoser tests that need route residuals learnt over laps.
set(FAULTBENCH_REGRESSION_MODEL_DIR ${CMAKE_BINARY_DIR}/tests/scenarios/regression_model)

add_subdirectory(base)
add_subdirectory(robots)
add_subdirectory(renders)
add_subdirectory(sim)
add_subdirectory(scenarios)
add_subdirectory(ml)
add_subdirectory(kb)
add_subdirectory(diagnosis)
add_subdirectory(experiments)
add_subdirectory(owlapi)
add_subdirectory(app)
add_subdirectory(golden)
if(FAULTBENCH_BENCHMARKS)
  add_subdirectory(bench)
endif()
if(FAULTBENCH_FUZZ)
  add_subdirectory(fuzz)
endif()
