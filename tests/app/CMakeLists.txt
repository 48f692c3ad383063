faultbench_add_test(cli_test SOURCES cli_test.cc LIBS)
target_compile_definitions(cli_test PRIVATE FAULTBENCH_BINARY="$<TARGET_FILE:faultbench>")
add_dependencies(cli_test faultbench)
