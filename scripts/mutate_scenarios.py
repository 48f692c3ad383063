#!/usr/bin/env python3
"""Mutation runs of `faultbench run` over mutated scenario files (issue 18's outside fuzzer,
run from the project): each mutant is run as a user would run it, and every outcome that
breaks the command's promise is a finding.

    scripts/mutate_scenarios.py [--faultbench BIN] [--mutants N] [--seed S] [--timeout T]
                                [--work DIR] [--verbose] [SCENARIO...]

The promise, per mutant: exit 0 with the run directory committed (run.json in it), or exit 2
with an error that names the file (`faultbench: error: FILE:LINE:COL: ...` or the file
otherwise) and no directory written; never another exit code (1 is an unexpected failure, 134
an abort, 139 a crash), never longer than the timeout, never a `DIR.partial` left behind, and
no NaN or infinity among the figures a finished run prints.
Mutants are deterministic from the seed. Findings are copied to WORK/findings with the command's
output; the script prints a table of outcomes and exits 1 when it found any.
"""
import argparse
import os
import random
import re
import shutil
import signal
import subprocess
import sys
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))

# Values that broke or slipped past loaders before (docs/fuzzing.md) and their neighbours.
NASTY = ["0", "-1", "-0.0", "1e308", "-1e308", "1e-308", ".inf", "-.inf", ".nan", "nan",
         "18446744073709551616", "abc", "''", "[]", "{}", "[1, 2]", "{a: 1}", "null", "true",
         "/dev/zero", "/dev/urandom", "../x", "../../etc/passwd", "3.0", "0.1", "1e9"]


# Factors and offsets for a number that stays a well-formed value of its key: what reaches the
# checks past the loader (waypoints against the walls, battery levels against each other, an
# obstacle dropped onto the robot, a deflation of nothing).
SCALES = [0.0, 0.01, 0.1, 0.5, 0.9, 1.1, 2.0, 10.0, 1000.0, -1.0]
OFFSETS = [-1.0, -0.1, -0.01, 0.01, 0.1, 1.0]


def nudge(number, rng):
    """`number` (its text) scaled or moved a little, written as YAML would read it back."""
    x = float(number)
    x = x * rng.choice(SCALES) if rng.randrange(2) else x + rng.choice(OFFSETS)
    return ("%d" % x) if x == int(x) and "." not in number and abs(x) < 1e15 else repr(x)


def numbers_in(line):
    """The numbers of a line outside its comment."""
    return list(re.finditer(r"(?<![\w.])-?\d+(\.\d+)?(?![\w.])", line.split(" #")[0]))


def mutate(lines, rng):
    """One text-level mutation of a YAML file's lines (so that duplicate keys and broken
    structure are reachable, not only values a YAML library would write)."""
    out = list(lines)
    candidates = [i for i, l in enumerate(out) if l.strip() and not l.lstrip().startswith("#")]
    if not candidates:
        return out
    kind = rng.randrange(14)
    numbered = [i for i in candidates if numbers_in(out[i])]
    if kind >= 10 and numbered:  # a number scaled or moved: the run goes past the loader
        i = rng.choice(numbered)
        n = rng.choice(numbers_in(out[i]))
        out[i] = out[i][:n.start()] + nudge(n.group(0), rng) + out[i][n.end():]
        return out
    i = rng.choice(candidates)
    line = out[i]
    value = re.match(r"^(\s*-?\s*[\w.]+\s*:\s*)([^#{}\[\]\n]+?)(\s*(#.*)?)$", line)
    numbers = numbers_in(line)
    if kind <= 5 and value:  # a scalar value replaced
        out[i] = value.group(1) + rng.choice(NASTY) + value.group(3)
    elif kind == 8:  # a line repeated (duplicate keys, repeated waypoints)
        out.insert(i, line)
    elif kind == 9:  # a line dropped
        del out[i]
    elif numbers:  # a number inside a flow mapping or list replaced
        n = rng.choice(numbers)
        out[i] = line[:n.start()] + rng.choice(NASTY) + line[n.end():]
    else:
        out.insert(i, line)
    return out


def classify(rc, output, out_dir, seconds, timeout, mutant):
    """The outcome's name; a finding's names start with 'finding:'."""
    if seconds >= timeout:
        return "finding: hang"
    if os.path.exists(out_dir + ".partial"):
        return "finding: partial directory left"
    if rc == 0:
        if not os.path.exists(os.path.join(out_dir, "run.json")):
            return "finding: exit 0 without run.json"
        # The figures, not the scenario's name that the summary's first line echoes.
        figures = "\n".join(l for l in output.splitlines() if not l.startswith("scenario "))
        if re.search(r"\b-?(nan|inf)\b", figures, re.IGNORECASE):
            return "finding: a non-finite figure printed"
        return "ok: ran"
    if rc == 2:
        if os.path.exists(out_dir):
            return "finding: exit 2 with a directory written"
        first = next((l for l in output.splitlines() if "error" in l), "")
        if os.path.basename(mutant) in first or re.search(r":\d+:\d+: ", first):
            return "ok: refused, naming the file"
        return "finding: exit 2 without naming the file"
    return "finding: exit %d" % rc


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("scenarios", nargs="*")
    parser.add_argument("--faultbench", default=os.path.join(ROOT, "build", "app", "faultbench"))
    parser.add_argument("--mutants", type=int, default=100)
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--timeout", type=float, default=120.0)
    parser.add_argument("--duration", default="5")
    parser.add_argument("--work", default=os.path.join(ROOT, "build", "mutants"))
    parser.add_argument("--verbose", action="store_true", help="print each outcome")
    args = parser.parse_args()
    # Stopped with SIGTERM (kill, a CI timeout), the run unwinds as on Ctrl-C: the mutant
    # written beside the shipped scenarios is removed by the `finally` below.
    signal.signal(signal.SIGTERM, lambda *_: sys.exit(1))
    scenarios = args.scenarios or sorted(
        os.path.join(ROOT, "scenarios", f) for f in os.listdir(os.path.join(ROOT, "scenarios"))
        if f.endswith("_jackal.yaml"))
    rng = random.Random(args.seed)
    os.makedirs(os.path.join(args.work, "findings"), exist_ok=True)
    tally = {}
    findings = 0
    for k in range(args.mutants):
        source = rng.choice(scenarios)
        with open(source) as f:
            lines = f.read().split("\n")
        for _ in range(1 + rng.randrange(3)):
            lines = mutate(lines, rng)
        # Beside the original, so that its relative paths (robot: ../robots/...) resolve.
        mutant = os.path.join(os.path.dirname(source), ".mutant_%d_%s" % (k, os.path.basename(source)))
        out_dir = os.path.join(args.work, "out_%d" % k)
        shutil.rmtree(out_dir, ignore_errors=True)
        with open(mutant, "w") as f:
            f.write("\n".join(lines))
        start = time.monotonic()
        try:
            run = subprocess.run([args.faultbench, "run", mutant, "--out", out_dir, "--no-render",
                                  "--quiet", "--duration", args.duration],
                                 capture_output=True, text=True, timeout=args.timeout)
            rc, output = run.returncode, run.stdout + run.stderr
        except subprocess.TimeoutExpired as e:
            rc, output = -1, str(e.stdout or "") + str(e.stderr or "")
        finally:
            seconds = time.monotonic() - start
            with open(mutant) as f:
                text = f.read()
            os.remove(mutant)  # never left among the shipped scenarios
        outcome = classify(rc, output, out_dir, seconds, args.timeout, mutant)
        tally[outcome] = tally.get(outcome, 0) + 1
        if args.verbose:
            first = next((l for l in output.splitlines() if "error" in l), "")
            print("\n%d %s: %s" % (k, outcome, first[:160]), file=sys.stderr)
        if outcome.startswith("finding"):
            findings += 1
            keep = os.path.join(args.work, "findings", "mutant_%d.yaml" % k)
            with open(keep, "w") as f:
                f.write(text)
            with open(keep + ".out", "w") as f:
                f.write("%s\nexit %d after %.1f s\n%s" % (outcome, rc, seconds, output))
        shutil.rmtree(out_dir, ignore_errors=True)
        shutil.rmtree(out_dir + ".partial", ignore_errors=True)
        print("\rmutant %d/%d, %d findings" % (k + 1, args.mutants, findings), end="",
              file=sys.stderr, flush=True)
    print(file=sys.stderr)
    for outcome in sorted(tally):
        print("%6d  %s" % (tally[outcome], outcome))
    return 1 if findings else 0


if __name__ == "__main__":
    sys.exit(main())
