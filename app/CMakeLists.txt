# The faultbench command line: thin, it parses arguments and calls the libraries.
add_executable(faultbench
  main.cc number_options.cc kb_command.cc kb_loading.cc kb_query_command.cc kb_scale_command.cc ml_command.cc run_command.cc
  train_command.cc campaign_command.cc diagnose_command.cc progress_line.cc
  command_line.cc data_files.cc external_diagnoser_options.cc)
target_include_directories(faultbench PRIVATE ${FAULTBENCH_ROOT})
target_link_libraries(faultbench
  PRIVATE faultbench::scenarios faultbench::ml faultbench::kb faultbench::diagnosis
          faultbench::experiments faultbench::renders
          CLI11::CLI11 nlohmann_json::nlohmann_json)
# Where the shipped data is (app/data_files.h): the source tree for a build tree's binary,
# PREFIX/share/faultbench beside an installed one.
target_compile_definitions(faultbench PRIVATE
  FAULTBENCH_SOURCE_DATA_DIR="${FAULTBENCH_ROOT}"
  FAULTBENCH_INSTALL_DATADIR="${CMAKE_INSTALL_DATADIR}")
install(TARGETS faultbench RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# Campaigns over MPI ranks, when CMake found MPI.
if(FAULTBENCH_WITH_MPI)
  target_link_libraries(faultbench PRIVATE faultbench::cluster)
  target_compile_definitions(faultbench PRIVATE FAULTBENCH_WITH_MPI)
endif()
