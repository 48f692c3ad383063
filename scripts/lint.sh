#!/usr/bin/env bash
# Checks formatting (clang-format) over every C++ source and header, then the clang-tidy checks
# of .clang-tidy, names included, over every source outside tests/, reporting what they find in
# the headers of every folder of the project. Needs a configured build/ for its
# compile_commands.json (scripts/build.sh).
#
# clang-tidy reads each library as one translation unit (scripts/lint_units.py says why), and
# misc-unused-using-decls, which looks at a unit's main file only, once more per source on the
# sources that declare a `using` at namespace scope (clang-format puts those at column 0; the
# check leaves the ones in functions and classes alone).
set -euo pipefail
cd "$(dirname "$0")/.."
mapfile -t files < <(git ls-files '*.h' '*.cc')
clang-format --dry-run -Werror "${files[@]}"
folders=$(git ls-files '*.h' | cut -d/ -f1 | sort -u | paste -sd'|')
mapfile -t sources < <(git ls-files '*.cc' | grep -v '^tests/')
units_dir=build/lint
rm -rf "$units_dir"
# An assignment, so that set -e stops the lint when the units cannot be written.
unit_list=$(scripts/lint_units.py build "$units_dir" "${sources[@]}")
read -r -a units <<<"$unit_list"
mapfile -t using_sources < <(grep -l -E '^using (::)?[A-Za-z_][A-Za-z_0-9]*::' "${sources[@]}")
report=$(mktemp)
trap 'rm -f "$report"' EXIT
run-clang-tidy -quiet -p "$units_dir" -j "$(nproc)" -header-filter="^$PWD/($folders)/" \
  "${units[@]}" >"$report" 2>/dev/null || true
run-clang-tidy -quiet -p "$units_dir" -j "$(nproc)" -checks='-*,misc-unused-using-decls' \
  "${using_sources[@]}" >>"$report" 2>/dev/null || true
# The units' own lines are the includes of their sources, which bugprone-suspicious-include
# would name.
if sed 's/\x1b\[[0-9;]*m//g' "$report" | grep -E 'warning:|error:' | grep -v "^$PWD/$units_dir/"; then
  echo "lint: clang-tidy found the above (a redefinition between two sources of one library:" \
    "names in anonymous namespaces must differ within a library, scripts/lint_units.py)" >&2
  exit 1
fi
echo "lint: clean (${#files[@]} files formatted, ${#sources[@]} sources checked in ${#units[@]}" \
  "units, ${#using_sources[@]} again for their using-declarations)"
