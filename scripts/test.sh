#!/usr/bin/env bash
# Sets up, builds and runs the whole test suite (every label), lints the sources, then builds the
# tests of the project's own code again with AddressSanitizer and UndefinedBehaviorSanitizer and
# runs them (labels unit and mission; tests/README.md). --no-sanitize skips that pass, --no-lint
# the lint. Each phase prints how long it took.
set -euo pipefail
cd "$(dirname "$0")/.."
sanitize=1
lint=1
for arg in "$@"; do
  case "$arg" in
    --no-sanitize) sanitize=0 ;;
    --no-lint) lint=0 ;;
    *) echo "usage: scripts/test.sh [--no-sanitize] [--no-lint]" >&2; exit 2 ;;
  esac
done

phase_start=$SECONDS
phase() {
  echo "test.sh: $1 took $((SECONDS - phase_start)) s"
  phase_start=$SECONDS
}

scripts/setup.sh
phase "set-up"
scripts/build.sh
phase "Release build"
ctest --test-dir build --output-on-failure -j "$(nproc)"
phase "Release tests"
if [ "$lint" -eq 1 ]; then
  scripts/lint.sh
  phase "lint"
fi
if [ "$sanitize" -eq 1 ]; then
  # Clang: it builds the instrumented code in half GCC's time (docs/performance.md), and a second
  # compiler's warnings, as errors, come with it.
  scripts/sanitizer_build.sh
  phase "sanitizer build"
  UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1 \
    LSAN_OPTIONS=suppressions="$PWD/tests/sanitizer/lsan.supp" \
    ctest --test-dir build-asan --output-on-failure -j "$(nproc)" -L 'unit|mission'
  phase "sanitizer tests"
fi
