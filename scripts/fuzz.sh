#!/usr/bin/env bash
# Runs the libFuzzer targets of tests/fuzz, built with ASan and UBSan, each for SECONDS (default
# 60) on a corpus seeded from the shipped files, and prints per target its executions, their
# rate, the corpus it grew and what it found. A finding (crash, hang, leak, UB) is written to
# BUILD/fuzz/findings/TARGET/ and makes the script exit 1; turn it into a regression test.
#
#   scripts/fuzz.sh [--build DIR] [--fresh] [--runs N] [SECONDS] [TARGET...]
#
# Without --build it builds build-asan first (scripts/sanitizer_build.sh). --runs stops each
# target after N executions (SECONDS, then default 86400, still caps it). The corpora in
# BUILD/fuzz/corpus/ are kept from one run to the next; --fresh starts them from the seeds.
# FAULTBENCH_FUZZ_WORK moves BUILD/fuzz elsewhere; FAULTBENCH_FUZZ_TIMEOUT (default 10 s) is
# how long one input may run before it counts as a hang (raise it where the fuzzer shares its
# cores with other work, whose wall time it counts too); FAULTBENCH_FUZZ_SEED fixes libFuzzer's
# seed (ctest's fuzz.<target> runs from fresh corpora with seed 1, so they mutate the same way
# each time).
set -euo pipefail
cd "$(dirname "$0")/.."
root=$PWD
build=
if [ "${1:-}" = "--build" ]; then
  build=$2
  shift 2
fi
fresh=0
if [ "${1:-}" = "--fresh" ]; then
  fresh=1
  shift
fi
runs=-1
if [ "${1:-}" = "--runs" ]; then
  runs=$2
  shift 2
fi
default_seconds=60
[ "$runs" -ge 0 ] && default_seconds=86400
seconds=$default_seconds
if [[ "${1:-}" =~ ^[0-9]+$ ]]; then
  seconds=$1
  shift
fi
all=(scenario scenario_run campaign robot urdf dataset telemetry_csv rdf swrl sparql sparql_parser)
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=("${all[@]}")
if [ -z "$build" ]; then
  build="build-asan"
  scripts/sanitizer_build.sh "${targets[@]/%/_fuzz}" faultbench
fi
work=${FAULTBENCH_FUZZ_WORK:-$build/fuzz}
mkdir -p "$work"

# The seeds: the shipped files each target reads, a first byte or line naming the format where
# the target takes several.
seed() {  # seed TARGET NAME PREFIX FILE
  mkdir -p "$work/seeds/$1"
  { printf '%b' "$3"; head -c 16000 "$4"; } >"$work/seeds/$1/$2"
}
make_seeds() {
  local t=$1 f
  rm -rf "$work/seeds/$t"
  mkdir -p "$work/seeds/$t"
  case $t in
    scenario | scenario_run)
      for f in scenarios/*_jackal.yaml; do seed "$t" "$(basename "$f")" '' "$f"; done ;;
    campaign)
      for f in scenarios/paper.yaml scenarios/sweep.yaml scenarios/sweep_small.yaml \
        tests/scenarios/regression_campaign.yaml; do seed "$t" "$(basename "$f")" '' "$f"; done ;;
    robot) seed "$t" jackal.yaml '' robots/jackal.yaml ;;
    urdf) seed "$t" jackal.urdf '' robots/jackal.urdf ;;
    dataset)
      for f in ml/data/*.arff; do seed "$t" "$(basename "$f")" '\x00' "$f"; done
      for f in tests/fuzz/seeds/dataset/*.csv; do seed "$t" "$(basename "$f")" '\x01' "$f"; done ;;
    telemetry_csv)
      # A short run's files, each after a line naming it.
      if [ ! -f "$work/run/run.json" ]; then
        "$build/app/faultbench" run scenarios/lidarIntercept_jackal.yaml --duration 2 --no-render \
          -q --out "$work/run" >/dev/null
      fi
      for f in "$work"/run/*.csv; do
        seed "$t" "$(basename "$f")" "$(basename "$f")\n" "$f"
      done ;;
    rdf)
      for f in kb/ontologies/*.ttl; do seed "$t" "$(basename "$f")" '\x00' "$f"; done
      for f in tests/fuzz/seeds/rdf/*.nt; do seed "$t" "$(basename "$f")" '\x01' "$f"; done
      for f in tests/fuzz/seeds/rdf/*.owl; do seed "$t" "$(basename "$f")" '\x02' "$f"; done ;;
    swrl) for f in kb/ontologies/expert_rules.ttl tests/fuzz/seeds/swrl/*.ttl; do
        seed "$t" "$(basename "$f")" '' "$f"; done ;;
    sparql) for f in tests/fuzz/seeds/sparql/*.rq; do seed "$t" "$(basename "$f")" '' "$f"; done ;;
    sparql_parser)
      for f in tests/fuzz/seeds/sparql/*.rq tests/kb/w3c-sparql/*/*/*.rq; do
        seed "$t" "$(echo "$f" | tr / _)" '' "$f"
      done ;;
    *) echo "fuzz.sh: unknown target '$t' (targets: ${all[*]})" >&2; exit 2 ;;
  esac
}

export ASAN_OPTIONS=detect_leaks=1:allocator_may_return_null=1
export UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1
export LSAN_OPTIONS=suppressions=$root/tests/sanitizer/lsan.supp
status=0
printf '%-14s %8s %12s %10s %8s %8s  %s\n' target seconds executions per_s corpus rss_mb found
for t in "${targets[@]}"; do
  make_seeds "$t"
  corpus=$work/corpus/$t findings=$work/findings/$t
  [ "$fresh" -eq 0 ] || rm -rf "$corpus"
  mkdir -p "$corpus" "$findings"
  log=$work/$t.log
  if "$build/tests/fuzz/${t}_fuzz" "$corpus" "$work/seeds/$t" \
    -max_total_time="$seconds" -runs="$runs" -seed="${FAULTBENCH_FUZZ_SEED:-0}" \
    -max_len=16384 -timeout="${FAULTBENCH_FUZZ_TIMEOUT:-10}" -rss_limit_mb=2048 -print_final_stats=1 -close_fd_mask=1 \
    -artifact_prefix="$findings/" >"$log" 2>&1; then
    found=none
  else
    found="see $log and $findings/"
    status=1
  fi
  execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
  rss=$(sed -n 's/^stat::peak_rss_mb: *//p' "$log" | tail -1)
  took=$(sed -n 's/^Done [0-9]* runs in \([0-9]*\) second.*/\1/p' "$log" | tail -1)
  took=${took:-$seconds}
  rate=$(( ${execs:-0} / (took > 0 ? took : 1) ))
  printf '%-14s %8s %12s %10s %8s %8s  %s\n' "$t" "$took" "${execs:-?}" "$rate" \
    "$(find "$corpus" -type f | wc -l)" "${rss:-?}" "$found"
done
exit $status
