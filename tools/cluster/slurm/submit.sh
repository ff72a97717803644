#!/usr/bin/env bash
# Submits a wmrsim sweep to Slurm: a job array of TASKS shards (tools/cluster/slurm/sweep.sbatch)
# and a merge job that starts once every shard succeeded (afterok) and writes
# OUT_DIR/results.csv. Prints the two job ids ("ARRAY_ID MERGE_ID").
#   tools/cluster/slurm/submit.sh SWEEP.yaml OUT_DIR TASKS [extra sbatch options...]
# OUT_DIR must be on a file system every node sees. WMRSIM names the wmrsim binary
# (default: wmrsim on PATH), and must be a path valid on the compute nodes.
set -euo pipefail
if [ "$#" -lt 3 ]; then
  echo "usage: $0 SWEEP.yaml OUT_DIR TASKS [sbatch options...]" >&2
  exit 2
fi
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
sweep="$(realpath "$1")"
out="$(realpath -m "$2")"
tasks="$3"
shift 3
export WMRSIM="${WMRSIM:-wmrsim}"
mkdir -p "$out"
array=$(sbatch --parsable --array="0-$((tasks - 1))" --chdir="$out" "$@" \
  "$here/sweep.sbatch" "$sweep" "$out")
array="${array%%;*}"
merge=$(sbatch --parsable --job-name=wmrsim-merge --dependency="afterok:$array" \
  --chdir="$out" --output="wmrsim-merge-%j.out" "$@" \
  --wrap="exec \"$WMRSIM\" merge \"$out\"")
merge="${merge%%;*}"
echo "$array $merge"
