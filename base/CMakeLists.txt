# Small pieces every library shares: invariant checks and the seeded random generator.
add_library(faultbench_base random.cc sha256.cc)
add_library(faultbench::base ALIAS faultbench_base)
target_include_directories(faultbench_base PUBLIC ${FAULTBENCH_ROOT})
