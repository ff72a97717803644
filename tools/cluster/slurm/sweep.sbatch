#!/usr/bin/env bash
# One shard of a wmrsim sweep, as one task of a Slurm job array. wmrsim takes its
# shard from SLURM_ARRAY_TASK_ID - SLURM_ARRAY_TASK_MIN of SLURM_ARRAY_TASK_COUNT, so
# the array's index range must be contiguous (e.g. --array=0-7, not 0-14:2). Every
# task writes into the same OUT_DIR (a shared file system); `wmrsim merge OUT_DIR`
# then writes OUT_DIR/results.csv. Submit both with tools/cluster/slurm/submit.sh, or by hand:
#   sbatch --array=0-7 tools/cluster/slurm/sweep.sbatch SWEEP.yaml OUT_DIR
# WMRSIM names the wmrsim binary (default: wmrsim on PATH); sbatch passes it on.
# A task that is preempted or times out loses no finished run: resubmit the same
# array and each task resumes where it stopped. A shard whose runs diverged succeeds:
# the table records them.
#SBATCH --job-name=wmrsim-sweep
#SBATCH --cpus-per-task=1
#SBATCH --output=wmrsim-sweep-%A_%a.out
set -euo pipefail
if [ "$#" -ne 2 ]; then
  echo "usage: sbatch --array=0-(N-1) sweep.sbatch SWEEP.yaml OUT_DIR" >&2
  exit 2
fi
status=0
"${WMRSIM:-wmrsim}" sweep "$1" --out "$2" --jobs "${SLURM_CPUS_PER_TASK:-1}" || status=$?
# 3: some runs diverged (a robot that skidded off its path, say). Their rows are results
# like any other, so the shard did its job and the merge (afterok) may run.
[ "$status" -eq 3 ] && exit 0
exit "$status"
