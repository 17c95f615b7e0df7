#!/usr/bin/env bash
# A real Slurm test of the shards and the merge: installs Debian's slurm-wlm and munge, writes
# a one-node slurm.conf for this host under a temporary directory, starts munged, slurmctld
# and slurmd by hand, submits scripts/slurm/study.sbatch (a job array of 3 shards and a
# dependent merge job), waits for it, and compares the merged CSVs byte for byte with a
# single-machine run of the same study. The daemons it started are stopped by their PIDs.
#
#   bash scripts/slurm/test-slurm.sh [path/to/entrobot]     (as root; default: the release build)
set -euo pipefail
cd "$(dirname "$0")/../.."
repo=$(pwd)
bin=$(realpath "${1:-${CARGO_TARGET_DIR:-target}/release/entrobot}")
test -x "$bin" || { echo "error: $bin is not an executable; build it with cargo build --release"; exit 1; }
[[ $(id -u) == 0 ]] || { echo "error: run as root (it installs packages and starts daemons)"; exit 1; }

TRIALS=40 SHARDS=3 RUNS=5 SEED=11

echo "-- installing slurm-wlm and munge"
export DEBIAN_FRONTEND=noninteractive
apt-get update -qq
apt-get install -y -qq slurm-wlm munge >/dev/null

tmp=$(mktemp -d /tmp/entrobot-slurm.XXXXXX)
pids=()
started_munged=""
cleanup() {
  local rc=$?
  for pid in "${pids[@]}"; do kill "$pid" 2>/dev/null || true; done
  for pid in "${pids[@]}"; do
    for _ in $(seq 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
  done
  if [[ -n "$started_munged" ]]; then kill "$started_munged" 2>/dev/null || true; fi
  if [[ $rc != 0 ]]; then
    echo "-- slurm test failed; logs:"
    tail -n 30 "$tmp"/log/* "$tmp"/work/slurm-*.out 2>/dev/null || true
  fi
  rm -rf "$tmp"
  exit $rc
}
trap cleanup EXIT

echo "-- munge"
mkdir -p /etc/munge /run/munge /var/lib/munge /var/log/munge
if [[ ! -s /etc/munge/munge.key || $(stat -c %s /etc/munge/munge.key) != 1024 ]]; then
  dd if=/dev/urandom of=/etc/munge/munge.key bs=1024 count=1 status=none
fi
chown munge:munge /etc/munge/munge.key /run/munge /var/lib/munge /var/log/munge /etc/munge
chmod 0400 /etc/munge/munge.key
chmod 0700 /etc/munge /var/lib/munge /var/log/munge
chmod 0755 /run/munge
if ! munge -n 2>/dev/null | unmunge >/dev/null 2>&1; then
  runuser -u munge -- /usr/sbin/munged
  for _ in $(seq 50); do [[ -s /run/munge/munged.pid ]] && break; sleep 0.1; done
  started_munged=$(cat /run/munge/munged.pid)
fi
munge -n | unmunge >/dev/null

echo "-- slurm.conf for $(hostname) with $(nproc) CPUs"
host=$(hostname)
mkdir -p "$tmp"/{state,spool,log,work}
export SLURM_CONF=$tmp/slurm.conf
cat > "$SLURM_CONF" <<CONF
ClusterName=entrobot-test
SlurmctldHost=$host
SlurmctldPort=16817
SlurmdPort=16818
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
MpiDefault=none
ReturnToService=2
SchedulerType=sched/backfill
StateSaveLocation=$tmp/state
SlurmdSpoolDir=$tmp/spool
SlurmctldPidFile=$tmp/slurmctld.pid
SlurmdPidFile=$tmp/slurmd.pid
SlurmctldLogFile=$tmp/log/slurmctld.log
SlurmdLogFile=$tmp/log/slurmd.log
NodeName=$host CPUs=$(nproc) State=UNKNOWN
PartitionName=entrobot Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF

echo "-- starting slurmctld and slurmd"
slurmctld -D -i -f "$SLURM_CONF" >"$tmp/log/slurmctld.out" 2>&1 &
pids+=($!)
slurmd -D -f "$SLURM_CONF" >"$tmp/log/slurmd.out" 2>&1 &
pids+=($!)
for i in $(seq 120); do
  state=$(sinfo -h -N -o %t 2>/dev/null | head -n1 || true)
  [[ $state == idle* ]] && break
  [[ $i == 120 ]] && { echo "error: the node did not come up (state '$state')"; exit 1; }
  sleep 0.5
done
echo "node $host is $state"

echo "-- submitting $SHARDS shards of $TRIALS trials and the merge"
cd "$tmp/work"
ENTROBOT=$bin SHARDS=$SHARDS TRIALS=$TRIALS RUNS=$RUNS SEED=$SEED OUT=$tmp/work/study \
  bash "$repo/scripts/slurm/study.sbatch"
for i in $(seq 600); do
  [[ -z $(squeue -h -o %i 2>/dev/null) ]] && break
  [[ $i == 600 ]] && { echo "error: jobs still queued after 300 s"; squeue; exit 1; }
  sleep 0.5
done
test -f study/merged/trials.csv || { echo "error: the merge job wrote no study/merged/trials.csv"; exit 1; }

echo "-- the same study on one machine"
"$bin" study --trials "$TRIALS" --runs "$RUNS" --seed "$SEED" --out "$tmp/work/single" >/dev/null 2>&1
for f in trials.csv by_time.csv by_stage.csv findings.csv findings_paper_like.csv \
         distributions.csv final_policies.csv records.jsonl summary.txt; do
  cmp "study/merged/$f" "single/$f"
done
echo "merged shards of $TRIALS trials are byte-identical to the single-machine run"
echo "slurm: 1 passed, 0 failed"
