#!/bin/bash
# A real one-node Slurm cluster on localhost runs a sharded experiment through
# scripts/slurm/submit.sh: a 4-task job array of a small active-sensing experiment
# and the dependent merge job, whose outputs must equal the unsharded run's byte
# for byte. Installs Debian's slurm-wlm and munge when missing (root), starts
# munged, slurmctld and slurmd with their files in a temporary folder, and stops
# them on exit.
#
#   tests/slurm/slurm_cluster_test.sh AMLOC MAPS_DIR [WORK_DIR]
set -euo pipefail
amloc=$(realpath "$1") maps=$(realpath "$2")
repo=$(cd "$(dirname "$0")/../.." && pwd)
work=${3:-$(mktemp -d /tmp/amloc_slurm.XXXXXX)}
rm -rf "$work"
mkdir -p "$work"
work=$(realpath "$work")

if ! command -v slurmctld > /dev/null || ! command -v slurmd > /dev/null ||
   ! command -v munged > /dev/null; then
  if ((EUID != 0)); then
    echo "SKIP: slurm-wlm and munge are not installed, and installing them needs root"
    exit 0
  fi
  bash "$repo/.ci/install-deps.sh" slurm-wlm munge
fi
if ((EUID != 0)); then
  echo "SKIP: the one-node cluster runs its daemons as root"
  exit 0
fi

pids=()
cleanup() {
  local pid
  for pid in "${pids[@]}"; do kill "$pid" 2> /dev/null || true; done
  for pid in "${pids[@]}"; do wait "$pid" 2> /dev/null || true; done
  [[ -n ${munged_pid:-} ]] && kill "$munged_pid" 2> /dev/null || true
}
trap cleanup EXIT
# Prints the daemons' logs, then fails with $1.
fail() {
  echo "FAIL: $1"
  for log in "$work"/*.log; do echo "--- $log"; tail -n 30 "$log"; done
  exit 1
}

# munged: a fresh key and its own socket, so that it never meets a system one.
mkdir -m 0700 "$work/munge"
dd if=/dev/urandom of="$work/munge/munge.key" bs=1024 count=1 status=none
chmod 0400 "$work/munge/munge.key"
socket=$work/munge/munge.sock
munged --force --key-file="$work/munge/munge.key" --socket="$socket" \
  --pid-file="$work/munge/munged.pid" --seed-file="$work/munge/munged.seed" \
  --log-file="$work/munged.log"
munged_pid=$(cat "$work/munge/munged.pid")

# slurm.conf: this host as controller and its only compute node, on free ports.
node=$(hostname -s)
port=$((20000 + $$ % 20000))
mkdir -p "$work/state" "$work/spool"
cat > "$work/slurm.conf" << CONF
ClusterName=amloctest
SlurmctldHost=$node(127.0.0.1)
SlurmctldPort=$port
SlurmdPort=$((port + 1))
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$socket
StateSaveLocation=$work/state
SlurmdSpoolDir=$work/spool
SlurmctldPidFile=$work/slurmctld.pid
SlurmdPidFile=$work/slurmd.pid
SlurmctldLogFile=$work/slurmctld.log
SlurmdLogFile=$work/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
SchedulerType=sched/builtin
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
MpiDefault=none
ReturnToService=2
SlurmdTimeout=30
NodeName=$node NodeAddr=127.0.0.1 CPUs=$(nproc) State=UNKNOWN
PartitionName=test Nodes=$node Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF=$work/slurm.conf
slurmctld -D -i -f "$SLURM_CONF" > "$work/slurmctld.out.log" 2>&1 &
pids+=($!)
slurmd -D -N "$node" -f "$SLURM_CONF" > "$work/slurmd.out.log" 2>&1 &
pids+=($!)
for _ in $(seq 60); do
  sinfo -h -N -o '%T' 2> /dev/null | grep -q -E '^(idle|mixed|allocated)' && break
  sleep 0.5
done
sinfo -h -N -o '%T' 2> /dev/null | grep -q -E '^(idle|mixed|allocated)' || fail "node not idle"
echo "one-node cluster up: $(sinfo -h -N -o '%N %T %c CPUs')"

# The experiment, unsharded here and sharded on the cluster.
experiment=(experiment active-sensing --map "$maps/corridor.yaml" --runs 8 --steps 8
            --xy-res 0.4 --angles 36 --seed 5)
"$amloc" "${experiment[@]}" --threads 1 --out "$work/unsharded" > /dev/null 2>&1
cd "$work"
ids=$(bash "$repo/scripts/slurm/submit.sh" 4 "$work/sharded" "$amloc" "${experiment[@]}")
echo "$ids"
array=$(sed -E 's/.*job array ([0-9]+).*/\1/' <<< "$ids")
merge=$(sed -E 's/.*merge: job ([0-9]+).*/\1/' <<< "$ids")
for _ in $(seq 240); do
  [[ -z $(squeue -h -j "$array,$merge" 2> /dev/null) ]] && break
  sleep 0.5
done
[[ -z $(squeue -h -j "$array,$merge" 2> /dev/null) ]] || fail "jobs still queued: $(squeue)"
[[ -f $work/sharded/summary.json ]] || fail "the merge job wrote no summary.json"
for k in 0 1 2 3; do
  grep -q '"done": true' "$work/sharded/shards/shard_$k/shard.json" || fail "shard $k not done"
done
for f in "$work"/unsharded/*; do
  cmp "$f" "$work/sharded/${f#"$work"/unsharded/}" || fail "merged ${f##*/} differs"
done
echo "4 shards on Slurm merged byte for byte into the unsharded run"

# A task rerun alone (as after a requeue) finds its shard complete and does nothing.
rerun=$(sbatch --parsable --array=2 --export=ALL,AMLOC_SHARDS=4 --output="$work/rerun-%a.out" \
  "$repo/scripts/slurm/experiment.sbatch" "$work/sharded/shards" "$amloc" "${experiment[@]}")
for _ in $(seq 120); do
  [[ -z $(squeue -h -j "$rerun" 2> /dev/null) ]] && break
  sleep 0.5
done
grep -q "shard 2/4 in .* is complete: nothing to do" "$work/rerun-2.out" ||
  fail "the rerun task did not find its shard complete: $(cat "$work/rerun-2.out" 2>&1)"
echo "a rerun task found its complete shard and did nothing"
