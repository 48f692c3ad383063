# Small pieces every library shares: invariant checks, the seeded random generator, whole-file
# reads and writes, the output directory lock.
add_library(faultbench_base directory_lock.cc file_bytes.cc random.cc replaceable_directory.cc
  sha256.cc utf8.cc)
add_library(faultbench::base ALIAS faultbench_base)
target_include_directories(faultbench_base PUBLIC ${FAULTBENCH_ROOT})
# SHA-256 from OpenSSL's libcrypto (EVP), behind base/sha256.h.
target_link_libraries(faultbench_base PRIVATE PkgConfig::LIBCRYPTO)
