#!/usr/bin/env bash
# One task of a job array: shard K of N of a campaign (K = the array index, N = the array's
# size), evaluated with a model trained beforehand into MODEL (scripts/slurm/submit_shards.sh
# submits the training, the array and the merge as one chain). Each task writes DIR/shard_K.
#
#   sbatch --array=1-16 scripts/slurm/campaign_shard.sbatch CAMPAIGN DIR MODEL [options]
#
# A task that was killed is resubmitted alone, with the array's size given, and resumes:
#   FAULTBENCH_SHARDS=16 sbatch --array=K scripts/slurm/campaign_shard.sbatch CAMPAIGN DIR MODEL
#SBATCH --job-name=faultbench-shard
#SBATCH --ntasks=1
#SBATCH --cpus-per-task=2
#SBATCH --mem=2G
#SBATCH --time=04:00:00
#SBATCH --output=faultbench-shard-%A_%a.log
set -euo pipefail
if [ $# -lt 3 ] || [ -z "${SLURM_ARRAY_TASK_ID:-}" ]; then
  echo "usage: sbatch --array=1-N $0 CAMPAIGN DIR MODEL [faultbench campaign options]" >&2
  exit 2
fi
campaign=$1
out=$2
model=$3
shift 3
faultbench=${FAULTBENCH:-${SLURM_SUBMIT_DIR:-$PWD}/build/app/faultbench}
k=$SLURM_ARRAY_TASK_ID
# The array's size, unless given: a task resubmitted alone is an array of one.
n=${FAULTBENCH_SHARDS:-${SLURM_ARRAY_TASK_COUNT:?the array needs Slurm 18.08 or later}}
dir="$out/shard_$k"
resume=()
[ -f "$dir/results.sqlite" ] && resume=(--resume)
exec "$faultbench" campaign "$campaign" --shard "$k/$n" --out "$dir" \
  --no-train --model "$model" --jobs "${SLURM_CPUS_PER_TASK:-1}" "${resume[@]}" "$@"
