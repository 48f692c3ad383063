# Small pieces every library shares: invariant checks, the seeded random generator, whole-file
# reads and writes, the output directory lock, what built this faultbench.
# base::source_commit() is generated at every build (cmake/source_commit.cmake), once here so
# that the file exists when CMake generates the build.
set(source_commit_file ${CMAKE_CURRENT_BINARY_DIR}/source_commit.cc)
set(source_commit_command ${CMAKE_COMMAND} -DSOURCE_DIR=${FAULTBENCH_ROOT}
    -DOUTPUT=${source_commit_file} -P ${FAULTBENCH_ROOT}/cmake/source_commit.cmake)
execute_process(COMMAND ${source_commit_command})
add_custom_target(faultbench_source_commit COMMAND ${source_commit_command}
                  BYPRODUCTS ${source_commit_file} VERBATIM)
add_library(faultbench_base build_info.cc directory_lock.cc file_bytes.cc random.cc
  replaceable_directory.cc digest.cc utf8.cc ${source_commit_file})
add_dependencies(faultbench_base faultbench_source_commit)
add_library(faultbench::base ALIAS faultbench_base)
target_include_directories(faultbench_base PUBLIC ${FAULTBENCH_ROOT})
# SHA-256 and MD5 from OpenSSL's libcrypto (EVP), behind base/digest.h.
target_link_libraries(faultbench_base PRIVATE PkgConfig::LIBCRYPTO)
