#!/usr/bin/env bash
# Proves the Slurm path on the real engine: starts a single-node Slurm on localhost
# (Debian's slurm-wlm and munge, installed when missing; needs root), submits a sweep
# as a job array of TASKS shards plus the dependent merge job (tools/cluster/slurm/submit.sh),
# waits for both, and compares the merged results.csv byte for byte (cmp) with a
# local unsharded `wmrsim sweep` of the same file. Stops the daemons it started.
#   tools/cluster/slurm/local_slurm_test.sh [SWEEP.yaml] [TASKS]
# Defaults: scenarios/sweeps/slip_onset.yaml (36 physics runs of 10 s) and 2 tasks.
# WMRSIM names the wmrsim binary (default: build/<WMRSIM_PRESET or release>/tools/wmrsim,
# built by tools/setup). Exit 0 when the tables are identical.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../../.." && pwd)"
sweep="$(realpath "${1:-$root/scenarios/sweeps/slip_onset.yaml}")"
tasks="${2:-2}"
if [ -z "${WMRSIM:-}" ]; then
  WMRSIM_BUILD_TARGET=wmrsim "$root/tools/setup"
  WMRSIM="$root/build/${WMRSIM_PRESET:-release}/tools/wmrsim"
fi
WMRSIM="$(realpath "$WMRSIM")"
export WMRSIM
[ "$(id -u)" -eq 0 ] || { echo "local_slurm_test: run as root (it starts slurmd)" >&2; exit 2; }

need=()
for p in slurm-wlm munge; do
  [ "$(dpkg-query -W -f='${Status}' "$p" 2>/dev/null)" = "install ok installed" ] || need+=("$p")
done
if [ "${#need[@]}" -gt 0 ]; then
  echo "local_slurm_test: installing ${need[*]}" >&2
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq >&2
  apt-get install -y -qq --no-install-recommends "${need[@]}" >&2
fi

work="$(mktemp -d /tmp/wmrsim-slurm.XXXXXX)"
chmod 755 "$work"  # munged runs as the munge user
pids=()
cleanup() {
  for pid in "${pids[@]}"; do kill "$pid" 2>/dev/null || true; done
  for pid in "${pids[@]}"; do
    for _ in $(seq 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
  done
}
trap cleanup EXIT

# munge: a fresh key and socket of our own, so that a system munged is left alone.
mkdir -p "$work/munge"
chown munge: "$work/munge" 2>/dev/null || true
dd if=/dev/urandom of="$work/munge/munge.key" bs=1024 count=1 status=none
chown munge: "$work/munge/munge.key" 2>/dev/null || true
chmod 400 "$work/munge/munge.key"
socket="$work/munge/munge.socket"
runuser -u munge -- /usr/sbin/munged --key-file="$work/munge/munge.key" \
  --socket="$socket" --pid-file="$work/munge/munged.pid" --log-file="$work/munge/munged.log" \
  --seed-file="$work/munge/munged.seed" --force
for _ in $(seq 50); do [ -s "$work/munge/munged.pid" ] && break; sleep 0.1; done
pids+=("$(cat "$work/munge/munged.pid")")

host="$(hostname -s)"
node_line="$(slurmd -C | head -n1 | sed 's/ RealMemory=[0-9]*//')"
mkdir -p "$work/state" "$work/spool"
cat > "$work/slurm.conf" <<CONF
ClusterName=wmrsim-local
SlurmctldHost=$host(127.0.0.1)
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket=$socket
CredType=cred/munge
StateSaveLocation=$work/state
SlurmdSpoolDir=$work/spool
SlurmctldPidFile=$work/slurmctld.pid
SlurmdPidFile=$work/slurmd.pid
SlurmctldLogFile=$work/slurmctld.log
SlurmdLogFile=$work/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
MpiDefault=none
ReturnToService=2
SchedulerType=sched/backfill
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
MinJobAge=600
$node_line NodeAddr=127.0.0.1 State=UNKNOWN
PartitionName=local Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF="$work/slurm.conf"
slurmctld -c
for _ in $(seq 100); do [ -s "$work/slurmctld.pid" ] && break; sleep 0.1; done
pids+=("$(cat "$work/slurmctld.pid")")
slurmd
for _ in $(seq 100); do [ -s "$work/slurmd.pid" ] && break; sleep 0.1; done
pids+=("$(cat "$work/slurmd.pid")")
for _ in $(seq 300); do
  state="$(sinfo -h -N -o '%T' 2>/dev/null | head -n1)"
  [ "$state" = "idle" ] && break
  sleep 0.2
done
[ "$state" = "idle" ] || { echo "local_slurm_test: node not idle (got ${state:-nothing})" >&2; cat "$work/slurmd.log" >&2; exit 4; }
echo "local_slurm_test: single-node Slurm up ($(sinfo -V)), node $host idle" >&2

started=$(date +%s)
read -r array merge < <("$root/tools/cluster/slurm/submit.sh" "$sweep" "$work/out" "$tasks")
echo "local_slurm_test: submitted array $array ($tasks tasks) and merge $merge" >&2
for _ in $(seq 1800); do
  [ -z "$(squeue -h -j "$array,$merge" 2>/dev/null)" ] && break
  sleep 0.5
done
state="$(scontrol show job "$merge" | sed -n 's/.*JobState=\([A-Z_]*\).*/\1/p')"
elapsed=$(( $(date +%s) - started ))
if [ "$state" != "COMPLETED" ]; then
  echo "local_slurm_test: merge job $merge ended $state" >&2
  cat "$work/out"/wmrsim-*.out >&2 || true
  exit 1
fi
echo "local_slurm_test: Slurm array + merge finished in ${elapsed}s" >&2

# Exit 3 (some runs diverged, as slip_onset's slippery ones do) still writes the table.
"$WMRSIM" sweep "$sweep" --out "$work/local" --shard 0/1 >/dev/null 2>&1 || [ "$?" -eq 3 ]
if cmp "$work/out/results.csv" "$work/local/results.csv"; then
  echo "local_slurm_test: PASS: merged table of $tasks Slurm shards == local run" \
    "($(($(wc -l < "$work/local/results.csv") - 1)) runs, cmp identical)"
  rm -rf "$work"
else
  echo "local_slurm_test: FAIL: tables differ; see $work" >&2
  exit 1
fi
