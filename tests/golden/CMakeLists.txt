# Golden digests (golden_digests.h): the recorded missions' topics and run.json, and the results
# of a small campaign, against the checked-in digests.sha256.
add_library(faultbench_test_golden STATIC golden_digests.cc)
target_link_libraries(faultbench_test_golden
  PUBLIC faultbench::robots PRIVATE faultbench::base nlohmann_json::nlohmann_json)
target_include_directories(faultbench_test_golden PUBLIC ${FAULTBENCH_ROOT})

faultbench_add_test(golden_digests_test SOURCES golden_digests_test.cc
  LIBS faultbench_test_golden faultbench::base PREFIX golden.)

set(golden_campaign ${CMAKE_CURRENT_BINARY_DIR}/campaign)
add_test(NAME golden.SmallCampaign
         COMMAND faultbench campaign ${CMAKE_CURRENT_SOURCE_DIR}/golden_campaign.yaml
                 --out ${golden_campaign} --no-render --quiet)
set_tests_properties(golden.SmallCampaign PROPERTIES
  FIXTURES_SETUP golden_campaign LABELS mission TIMEOUT 900)
faultbench_add_test(golden_campaign_test SOURCES golden_campaign_test.cc
  LIBS faultbench::diagnosis PREFIX golden. LABEL mission
  PROPERTIES FIXTURES_REQUIRED golden_campaign)
target_compile_definitions(golden_campaign_test PRIVATE
  FAULTBENCH_GOLDEN_CAMPAIGN_DIR="${golden_campaign}")

# The digests are the reference build's bytes (GCC, Release: scripts/build.sh): the design
# promises identical bytes per binary, and another compiler, or the sanitizer build, orders and
# rounds some arithmetic otherwise. The check is registered there only; the sanitizer pass still
# runs the missions and the campaign, and the check's own tests above.
if(FAULTBENCH_SANITIZE OR NOT CMAKE_CXX_COMPILER_ID STREQUAL "GNU" OR
   NOT CMAKE_BUILD_TYPE STREQUAL "Release")
  return()
endif()
add_executable(golden_digests golden_digests_main.cc)
target_link_libraries(golden_digests PRIVATE faultbench_test_golden faultbench::base)
add_test(NAME golden.DigestsMatchTheCheckedInFile
         COMMAND golden_digests check ${CMAKE_CURRENT_SOURCE_DIR}/digests.sha256 ${FAULTBENCH_ROOT}
                 ${FAULTBENCH_MISSIONS_DIR} ${golden_campaign} ${FAULTBENCH_MISSIONS})
set_tests_properties(golden.DigestsMatchTheCheckedInFile PROPERTIES
  FIXTURES_REQUIRED "recorded_missions;golden_campaign" LABELS mission)
# The write half, for scripts/update_golden_digests.sh: the same arguments as the check.
string(REPLACE ";" " " golden_missions "${FAULTBENCH_MISSIONS}")
file(GENERATE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/write_digests.sh CONTENT
"#!/bin/sh
exec '$<TARGET_FILE:golden_digests>' write '${CMAKE_CURRENT_SOURCE_DIR}/digests.sha256' \
  '${FAULTBENCH_ROOT}' '${FAULTBENCH_MISSIONS_DIR}' '${golden_campaign}' ${golden_missions}
")
