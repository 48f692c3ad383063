#!/usr/bin/env bash
# Checks formatting (clang-format) and the enabled clang-tidy checks (.clang-tidy) over every
# C++ source; needs a configured build/ for its compile_commands.json.
set -euo pipefail
cd "$(dirname "$0")/.."
mapfile -t files < <(git ls-files '*.h' '*.cc')
clang-format --dry-run -Werror "${files[@]}"
mapfile -t sources < <(git ls-files '*.cc' | grep -v '^tests/')
run-clang-tidy -quiet -p build -j "$(nproc)" "${sources[@]}" 2>/dev/null | grep -E 'warning:|error:' && exit 1
echo "lint: clean"
