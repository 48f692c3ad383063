# The faultbench command line: thin, it parses arguments and calls the libraries.
add_executable(faultbench main.cc run_command.cc)
target_include_directories(faultbench PRIVATE ${FAULTBENCH_ROOT})
target_link_libraries(faultbench PRIVATE faultbench::scenarios CLI11::CLI11)
