#!/bin/bash
# Starts a one-node Slurm cluster on this machine (slurmctld + slurmd, auth/none, state in a
# temporary folder), submits scenarios/slurm/ldtrack_array.sbatch for a tiny tune grid in 3 shards
# plus the merge, waits, and checks that the merged result equals an unsharded run. Stops the two
# daemons it started (by pid) on exit. Needs root (slurmd) and slurm-wlm; run from the repo root:
#   scenarios/slurm/local_slurm_test.sh [build/ldtrack]
set -euo pipefail
BIN="$(readlink -f "${1:-build/ldtrack}")"
WORK="$(mktemp -d /tmp/ldtrack-slurm.XXXXXX)"
HOST="$(hostname -s)"
CPUS="$(nproc)"
MEM_MB=$(( $(awk '/MemTotal/ {print $2}' /proc/meminfo) / 1024 - 512 ))
mkdir -p "$WORK/state" "$WORK/spool" "$WORK/log"
cat > "$WORK/slurm.conf" <<CONF
ClusterName=ldtrack-local
SlurmctldHost=$HOST
SlurmctldPort=16817
SlurmdPort=16818
AuthType=auth/none
CredType=cred/none
SlurmUser=root
SlurmdUser=root
StateSaveLocation=$WORK/state
SlurmdSpoolDir=$WORK/spool
SlurmctldPidFile=$WORK/slurmctld.pid
SlurmdPidFile=$WORK/slurmd.pid
SlurmctldLogFile=$WORK/log/slurmctld.log
SlurmdLogFile=$WORK/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
MpiDefault=none
ReturnToService=2
SchedulerType=sched/backfill
JobCompType=jobcomp/none
AccountingStorageType=accounting_storage/none
NodeName=$HOST CPUs=$CPUS RealMemory=$MEM_MB State=UNKNOWN
PartitionName=local Nodes=$HOST Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF="$WORK/slurm.conf"
/usr/sbin/slurmctld -D -f "$SLURM_CONF" > "$WORK/log/slurmctld.out" 2>&1 &
CTLD=$!
/usr/sbin/slurmd -D -f "$SLURM_CONF" > "$WORK/log/slurmd.out" 2>&1 &
SLURMD=$!
cleanup() { kill "$SLURMD" "$CTLD" 2>/dev/null || true; wait "$SLURMD" "$CTLD" 2>/dev/null || true; }
trap cleanup EXIT
for _ in $(seq 1 30); do sinfo -h -o %T 2>/dev/null | grep -qE 'idle|mix|alloc' && break; sleep 1; done
sinfo

# a tiny scenario and grid
cat > "$WORK/tiny.yaml" <<YAML
name: tiny_slurm
scene: corridor
frames: 12
seed: 5
cameras: [front]
robot: {motion: {type: still, pose: [0, 0, 0]}}
people:
  - {count: 1, spawn: [3.0, 0.3], behaviour: stand}
  - {count: 1, spawn: [2.0, -1.0], waypoints: [[2.0, 1.0]], speed: 1.0}
render: {width: 160, height: 120, offsamples: 0, shadows: false}
YAML
ARGS="$WORK/tiny.yaml --tracker sort --grid max_age=1,5 --grid min_hits=1:3:1 --metric IDF1"
LDTRACK_JOB=tune LDTRACK_SHARDS=3 LDTRACK_OUT="$WORK/out" LDTRACK_BIN="$BIN" LDTRACK_ARGS="$ARGS" \
  LDTRACK_SBATCH_ARGS="--cpus-per-task=1" scenarios/slurm/ldtrack_array.sbatch
for _ in $(seq 1 300); do
  [[ -z "$(squeue -h -o %i)" ]] && break
  sleep 1
done
squeue
cat "$WORK/out/slurm-merge.out"
# shellcheck disable=SC2086
"$BIN" tune $ARGS -q -o "$WORK/whole" > /dev/null
for f in tune.csv tune.md best.yaml heatmap.png; do
  cmp "$WORK/whole/$f" "$WORK/out/merged/$f"
done
echo "local Slurm: 3 shards + merge == unsharded run ($WORK)"
