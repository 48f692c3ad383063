#!/usr/bin/env bash
# Regenerates tests/golden/digests.sha256 from this build's recorded missions and small campaign.
# Run it only when a change of behaviour is intended, and say in the commit message what changed.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/build.sh
ctest --test-dir build -R '^(scenario\.RecordMission\.|golden\.SmallCampaign$)' \
  --output-on-failure -j "$(nproc)"
sh build/tests/golden/write_digests.sh
