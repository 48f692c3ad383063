#!/usr/bin/env python3
"""Writes the translation units that scripts/lint.sh gives clang-tidy: one per library (every
source of a CMake target compiled with the same flags), each including its sources in turn.

clang-tidy's matchers walk every header of a translation unit, the standard library's and
CLI11's included, so one unit per library walks them once instead of once per source (the lint
takes a quarter of the time; docs/performance.md, the test run). Every source is still checked:
clang-tidy reports what it finds in each included source as it does in a header that passes the
header filter. A library's sources must therefore compile as one unit: no two of them may define
the same name in an anonymous namespace.

  scripts/lint_units.py BUILD_DIR OUT_DIR SOURCE...

reads BUILD_DIR/compile_commands.json (whose entries are sources, or the unity files of a
unity build, each including its target's sources) and writes OUT_DIR/<target>[_<n>].cc and
OUT_DIR/compile_commands.json, whose entries are the units and then each source on its own, with
its target's flags. It prints the units.
"""

import json
import os
import re
import shlex
import sys


def main():
    if len(sys.argv) < 4:
        sys.exit("usage: scripts/lint_units.py BUILD_DIR OUT_DIR SOURCE...")
    build_dir, out_dir, sources = sys.argv[1], sys.argv[2], sys.argv[3:]
    with open(os.path.join(build_dir, "compile_commands.json")) as f:
        entries = {}
        for e in json.load(f):
            for path in unity_sources(e) or [e["file"]]:
                entries[os.path.realpath(path)] = e

    # (target, flags) -> the unit's sources, in the order given.
    units = {}
    for source in sources:
        path = os.path.realpath(source)
        entry = entries.get(path)
        if entry is None:
            sys.exit(f"lint: {source} is not in {build_dir}/compile_commands.json")
        words = shlex.split(entry["command"])
        target = re.search(r"CMakeFiles/([^/]+)\.dir/", entry["command"]).group(1)
        flags, skip = [], False
        for word in words:
            if skip:
                skip = False
            elif word in ("-o", "-c"):
                skip = True
            elif word == "-Wno-subobject-linkage":
                pass  # GCC's, for unity builds (CMakeLists.txt); clang has no such warning
            else:
                flags.append(word)
        key = (target, tuple(flags), entry["directory"])
        units.setdefault(key, []).append(path)

    os.makedirs(out_dir, exist_ok=True)
    database, seen = [], {}
    for (target, flags, directory), paths in units.items():
        n = seen.get(target, 0)
        seen[target] = n + 1
        unit = os.path.join(os.path.realpath(out_dir), target + (f"_{n}" if n else "") + ".cc")
        text = "".join(f'#include "{p}"\n' for p in paths)
        with open(unit, "w") as f:
            f.write(text)
        command = " ".join(shlex.quote(w) for w in flags) + " -c " + shlex.quote(unit)
        database.append({"directory": directory, "command": command, "file": unit})
    printed = " ".join(e["file"] for e in database)
    # The sources alone, for the checks that look at a unit's main file only.
    for (target, flags, directory), paths in units.items():
        for path in paths:
            command = " ".join(shlex.quote(w) for w in flags) + " -c " + shlex.quote(path)
            database.append({"directory": directory, "command": command, "file": path})
    with open(os.path.join(out_dir, "compile_commands.json"), "w") as f:
        json.dump(database, f, indent=1)
    print(printed)


def unity_sources(entry):
    """The sources a unity build's file includes, or None for any other entry."""
    if "/Unity/unity_" not in entry["file"]:
        return None
    with open(entry["file"]) as f:
        return re.findall(r'^#include "([^"]+)"', f.read(), re.MULTILINE)


if __name__ == "__main__":
    main()
