#!/usr/bin/env bash
# Submits a campaign as a chain of Slurm jobs: the model trained once (DIR/model), then N shards
# as a job array (DIR/shard_1 ... DIR/shard_N), then their merge into DIR (results.sqlite,
# results.{json,md}, the report), each job starting when the one before it succeeded.
#
#   scripts/slurm/submit_shards.sh CAMPAIGN DIR N [faultbench campaign options for the shards]
#
# --no-render and -q also go to the merge. Every job's log is written into DIR.
set -euo pipefail
if [ $# -lt 3 ]; then
  echo "usage: $0 CAMPAIGN DIR N [faultbench campaign options]" >&2
  exit 2
fi
campaign=$1
out=$2
n=$3
shift 3
here=$(cd "$(dirname "$0")" && pwd)
faultbench=${FAULTBENCH:-$PWD/build/app/faultbench}
export FAULTBENCH=$faultbench
export FAULTBENCH_SHARDS=$n
merge_options=()
for option in "$@"; do
  case "$option" in --no-render | -q | --quiet) merge_options+=("$option") ;; esac
done
mkdir -p "$out"
train=$(sbatch --parsable --job-name=faultbench-train --cpus-per-task=2 --mem=4G \
  --output="$out/train-%j.log" \
  --wrap="'$faultbench' train '$campaign' --out '$out/model' --jobs \${SLURM_CPUS_PER_TASK:-2}")
shards=$(sbatch --parsable --dependency=afterok:"$train" --array=1-"$n" \
  --output="$out/shard-%A_%a.log" \
  "$here/campaign_shard.sbatch" "$campaign" "$out" "$out/model" "$@")
dirs=()
for k in $(seq 1 "$n"); do dirs+=("'$out/shard_$k'"); done
merge=$(sbatch --parsable --dependency=afterok:"$shards" --job-name=faultbench-merge \
  --mem=4G --output="$out/merge-%j.log" \
  --wrap="'$faultbench' campaign merge ${dirs[*]} --out '$out' ${merge_options[*]}")
echo "submitted: training $train, shards $shards (1-$n), merge $merge; results in $out"
