#!/usr/bin/env bash
# One campaign over the tasks of one Slurm job, as MPI ranks: rank 0 trains the model and hands
# out the runs, every task evaluates them (cluster/mpi_campaign.h). DIR must be on a file system
# that every node sees (the ranks read the model from DIR/model).
#
#   sbatch --ntasks=64 scripts/slurm/campaign.sbatch scenarios/sweep.yaml out/sweep
#   sbatch --ntasks=64 scripts/slurm/campaign.sbatch scenarios/sweep.yaml out/sweep --resume
#
# Arguments after DIR go to `faultbench campaign` (--resume, --no-train --model M, --no-render).
# FAULTBENCH names the binary (default: build/app/faultbench of the submit directory);
# FAULTBENCH_SRUN_MPI the srun MPI plugin: pmix (the default) is the one Debian's OpenMPI speaks;
# with pmi2 its MPI_Init fails, and with none the tasks would be independent copies (faultbench
# refuses to start so).
#SBATCH --job-name=faultbench-campaign
#SBATCH --ntasks=16
#SBATCH --cpus-per-task=1
#SBATCH --mem-per-cpu=1G
#SBATCH --time=04:00:00
#SBATCH --output=faultbench-campaign-%j.log
set -euo pipefail
if [ $# -lt 2 ]; then
  echo "usage: sbatch [--ntasks N] $0 CAMPAIGN DIR [faultbench campaign options]" >&2
  exit 2
fi
campaign=$1
out=$2
shift 2
faultbench=${FAULTBENCH:-${SLURM_SUBMIT_DIR:-$PWD}/build/app/faultbench}
# One run at a time per task: a task is a core.
exec srun --mpi="${FAULTBENCH_SRUN_MPI:-pmix}" --cpus-per-task=1 \
  "$faultbench" campaign "$campaign" --out "$out" "$@"
