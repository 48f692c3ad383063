#!/usr/bin/env bash
# Sets up, builds and runs the whole test suite, then runs it again built with
# AddressSanitizer and UndefinedBehaviorSanitizer (skip that second pass with --no-sanitize).
set -euo pipefail
cd "$(dirname "$0")/.."
sanitize=1
for arg in "$@"; do
  case "$arg" in
    --no-sanitize) sanitize=0 ;;
    *) echo "usage: scripts/test.sh [--no-sanitize]" >&2; exit 2 ;;
  esac
done
scripts/setup.sh
scripts/build.sh
ctest --test-dir build --output-on-failure -j "$(nproc)"
if [ "$sanitize" -eq 1 ]; then
  cmake -S . -B build-asan -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DFAULTBENCH_SANITIZE=ON \
    -DFAULTBENCH_WERROR=ON >/dev/null
  cmake --build build-asan -j "$(nproc)"
  UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1 \
    LSAN_OPTIONS=suppressions="$PWD/tests/sanitizer/lsan.supp" \
    ctest --test-dir build-asan --output-on-failure -j "$(nproc)"
fi
