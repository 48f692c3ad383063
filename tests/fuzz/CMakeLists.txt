# libFuzzer targets for every reader of what a user or a real robot writes (FAULTBENCH_FUZZ,
# clang, with FAULTBENCH_SANITIZE: ASan and UBSan). scripts/fuzz.sh [SECONDS] runs them on
# corpora seeded from the shipped files; ctest runs each for 5,000 executions or 3 s, from its
# seeds with a fixed seed (test fuzz.<target>, label unit), so that they keep building and
# their seeds keep passing.
set(fuzz_targets scenario scenario_run campaign robot urdf dataset telemetry_csv rdf swrl sparql
    sparql_parser)
set(fuzz_libs_scenario faultbench::scenarios)
set(fuzz_libs_scenario_run faultbench::scenarios)
set(fuzz_libs_campaign faultbench::scenarios)
set(fuzz_libs_robot faultbench::robots)
set(fuzz_libs_urdf faultbench::robots faultbench::sim)
set(fuzz_libs_dataset faultbench::ml)
set(fuzz_libs_telemetry_csv faultbench::robots)
set(fuzz_libs_rdf faultbench::kb)
set(fuzz_libs_swrl faultbench::kb)
set(fuzz_libs_sparql faultbench::kb)
set(fuzz_libs_sparql_parser faultbench::kb)
foreach(target ${fuzz_targets})
  add_executable(${target}_fuzz ${target}_fuzz.cc)
  target_link_libraries(${target}_fuzz PRIVATE ${fuzz_libs_${target}})
  target_include_directories(${target}_fuzz PRIVATE ${FAULTBENCH_ROOT})
  target_compile_definitions(${target}_fuzz PRIVATE FAULTBENCH_SOURCE_DIR="${FAULTBENCH_ROOT}")
  target_compile_options(${target}_fuzz PRIVATE -fsanitize=fuzzer)
  target_link_options(${target}_fuzz PRIVATE -fsanitize=fuzzer)
  add_test(NAME fuzz.${target} COMMAND ${FAULTBENCH_ROOT}/scripts/fuzz.sh --build ${CMAKE_BINARY_DIR}
                                        --fresh --runs 5000 3 ${target})
  set_tests_properties(fuzz.${target} PROPERTIES LABELS unit ENVIRONMENT
    "FAULTBENCH_FUZZ_WORK=${CMAKE_BINARY_DIR}/fuzz-smoke;FAULTBENCH_FUZZ_SEED=1")
endforeach()
