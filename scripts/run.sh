#!/usr/bin/env bash
# Sets up, builds and runs the reference campaign end to end: trains on the seven scenarios
# (scenarios/paper.yaml), evaluates the four diagnosers on held-out seeds into out/paper, and
# prints the scoring tables.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
scripts/build.sh
exec build/app/faultbench campaign scenarios/paper.yaml --out out/paper "$@"
