# The command line as a user meets it: each test runs the built faultbench binary
# (tests/app/run_faultbench.h).
# cli_test and model_cli_test run missions and campaigns through the binary; kb_query_cli_test
# queries small ontologies.
# campaign_shards_cli_test splits small campaigns into shards and merges them;
# campaign_kill_test kills one with SIGKILL at random moments and resumes it;
# mpi_campaign_test (with MPI) runs one over 1, 2 and 3 ranks;
# install_test installs the build into a temporary prefix and runs it from elsewhere.
set(cli_tests cli_test kb_query_cli_test model_cli_test campaign_shards_cli_test
  campaign_kill_test install_test)
if(FAULTBENCH_WITH_MPI)
  list(APPEND cli_tests mpi_campaign_test)
endif()
foreach(cli_test ${cli_tests})
  set(label mission)
  if(cli_test STREQUAL kb_query_cli_test)
    set(label unit)
  endif()
  faultbench_add_test(${cli_test} SOURCES ${cli_test}.cc
    LIBS faultbench::base nlohmann_json::nlohmann_json PkgConfig::SQLITE3 LABEL ${label})
  target_include_directories(${cli_test} PRIVATE ${FAULTBENCH_ROOT})
  target_compile_definitions(${cli_test} PRIVATE FAULTBENCH_BINARY="$<TARGET_FILE:faultbench>")
  add_dependencies(${cli_test} faultbench)
endforeach()
target_compile_definitions(install_test PRIVATE CMAKE_COMMAND="${CMAKE_COMMAND}"
  FAULTBENCH_BUILD_DIR="${CMAKE_BINARY_DIR}")
