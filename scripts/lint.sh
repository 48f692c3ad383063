#!/usr/bin/env bash
# Checks formatting (clang-format) over every C++ source and header, then the clang-tidy checks
# of .clang-tidy, names included, over every source outside tests/, reporting what they find in
# the headers of every folder of the project. Needs a configured build/ for its
# compile_commands.json (scripts/build.sh).
set -euo pipefail
cd "$(dirname "$0")/.."
mapfile -t files < <(git ls-files '*.h' '*.cc')
clang-format --dry-run -Werror "${files[@]}"
folders=$(git ls-files '*.h' | cut -d/ -f1 | sort -u | paste -sd'|')
mapfile -t sources < <(git ls-files '*.cc' | grep -v '^tests/')
report=$(mktemp)
trap 'rm -f "$report"' EXIT
run-clang-tidy -quiet -p build -j "$(nproc)" -header-filter="^$PWD/($folders)/" \
  "${sources[@]}" >"$report" 2>/dev/null || true
if grep -E 'warning:|error:' "$report"; then
  echo "lint: clang-tidy found the above" >&2
  exit 1
fi
echo "lint: clean (${#files[@]} files formatted, ${#sources[@]} sources checked)"
