#!/usr/bin/env bash
# Kills a campaign with SIGKILL at seeded random moments, in training and in evaluation, resumes
# it after each kill, and checks that it ends with the database and results.json of the same
# campaign run without a kill (tests/app/campaign_kill_test.cc does the work; ctest runs it with
# 4 kills on a small campaign).
#
#   scripts/kill_resume.sh [CAMPAIGN.yaml] [KILLS] [SEED] [-- CAMPAIGN OPTIONS...]
#
# Defaults: scenarios/paper.yaml, 20 kills, seed 1, options --no-render. Needs a build
# (scripts/build.sh).
set -euo pipefail
cd "$(dirname "$0")/.."
campaign=${1:-scenarios/paper.yaml}
kills=${2:-20}
seed=${3:-1}
shift $(( $# < 3 ? $# : 3 ))
[ "${1:-}" = "--" ] && shift
options=${*:---no-render}
test=build/tests/app/campaign_kill_test
[ -x "$test" ] || { echo "kill_resume.sh: $test is not built; run scripts/build.sh" >&2; exit 2; }
[ -f "$campaign" ] || { echo "kill_resume.sh: $campaign: no such campaign file" >&2; exit 2; }
FAULTBENCH_KILL_CAMPAIGN=$(realpath "$campaign") FAULTBENCH_KILLS=$kills \
  FAULTBENCH_KILL_SEED=$seed FAULTBENCH_KILL_ARGS=$options exec "$test"
