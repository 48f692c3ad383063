#!/usr/bin/env bash
# Sets up, builds and runs the seven reference scenarios headless into out/,
# then prints one summary table.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
scripts/build.sh
exec build/app/faultbench run scenarios/*.yaml --out out "$@"
