# Small pieces every library shares: invariant checks, the seeded random generator, whole-file
# reads and writes.
add_library(faultbench_base file_bytes.cc random.cc sha256.cc)
add_library(faultbench::base ALIAS faultbench_base)
target_include_directories(faultbench_base PUBLIC ${FAULTBENCH_ROOT})
