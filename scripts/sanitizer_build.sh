#!/usr/bin/env bash
# Configures and builds build-asan: the project's own code with clang, AddressSanitizer and
# UndefinedBehaviorSanitizer, warnings as errors, and the libFuzzer targets of tests/fuzz (the
# sources that read user input instrumented for them). No benchmarks and no outside tools: their
# code is not under test here. No MPI either: OpenMPI's own allocations, which it keeps to the end
# of the process, are not ours to report. Linked by lld: GNU ld took four times as long over the
# instrumented objects and their debug lines. Used by scripts/test.sh and scripts/fuzz.sh.
#   scripts/sanitizer_build.sh [TARGET...]
set -euo pipefail
cd "$(dirname "$0")/.."
cmake -S . -B build-asan -G Ninja -DCMAKE_CXX_COMPILER=clang++ \
  -DCMAKE_BUILD_TYPE=RelWithDebInfo -DFAULTBENCH_SANITIZE=ON -DFAULTBENCH_WERROR=ON \
  -DFAULTBENCH_BENCHMARKS=OFF -DFAULTBENCH_EXTERNAL_TESTS=OFF -DFAULTBENCH_MPI=OFF \
  -DFAULTBENCH_FUZZ=ON -DCMAKE_EXE_LINKER_FLAGS=-fuse-ld=lld -DCMAKE_SHARED_LINKER_FLAGS=-fuse-ld=lld \
  >/dev/null
# Arguments name targets to build instead of all.
if [ $# -gt 0 ]; then
  cmake --build build-asan -j "$(nproc)" --target "$@"
else
  cmake --build build-asan -j "$(nproc)"
fi
