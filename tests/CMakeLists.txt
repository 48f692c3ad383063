include(GoogleTest)

# faultbench_add_test(NAME SOURCES... LIBS ... [PREFIX p]): one GoogleTest executable registered
# with ctest; PREFIX is put before each test's name (`ctest -R ml` selects the ML tier's).
function(faultbench_add_test name)
  cmake_parse_arguments(ARG "" "PREFIX" "SOURCES;LIBS;PROPERTIES" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gmock GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE FAULTBENCH_SOURCE_DIR="${FAULTBENCH_ROOT}")
  if(ARG_PROPERTIES)
    gtest_discover_tests(${name} TEST_PREFIX "${ARG_PREFIX}" DISCOVERY_TIMEOUT 60
                         PROPERTIES ${ARG_PROPERTIES})
  else()
    gtest_discover_tests(${name} TEST_PREFIX "${ARG_PREFIX}" DISCOVERY_TIMEOUT 60)
  endif()
endfunction()

add_subdirectory(base)
add_subdirectory(robots)
add_subdirectory(renders)
add_subdirectory(sim)
add_subdirectory(scenarios)
add_subdirectory(ml)
add_subdirectory(kb)
add_subdirectory(diagnosis)
add_subdirectory(app)
add_subdirectory(bench)
