#!/usr/bin/env bash
# Runs the sweep job array of scripts/sweep_array.sbatch on a real Slurm scheduler: a one-node cluster on
# localhost (munged, slurmctld, slurmd; keys, config, state and logs in a temporary folder, ports chosen
# free) executes a 4-shard sweep of data_samples with `sbatch --array=0-3`; `sweep merge` of the shards
# must equal a single-process run of the same grid row for row. Everything it starts is stopped on exit.
# Needs root (slurmd launches the jobs). Installs Debian's slurm-wlm and munge if they are missing.
#   SCORETRACK=path   binary under test (default build/scoretrack)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
bin=$(realpath "${SCORETRACK:-$root/build/scoretrack}")
[[ -x $bin ]] || { echo "test_slurm: no binary at $bin (set SCORETRACK)" >&2; exit 1; }
[[ $(id -u) -eq 0 ]] || { echo "test_slurm: needs root (slurmd runs the jobs)" >&2; exit 1; }
source "$root/scripts/sweep_test_common.sh"
"$root/scripts/install_deps.sh" slurm

work=$(mktemp -d /tmp/scoretrack-slurm.XXXXXX)
chmod 700 "$work"
mkdir -p "$work/state" "$work/spool" "$work/log"
stop_daemon() {  # pid file: TERM, wait up to 10 s, then KILL
  local f=$1 pid
  [[ -f $f ]] || return 0
  pid=$(cat "$f")
  kill "$pid" 2>/dev/null || return 0
  for _ in $(seq 100); do kill -0 "$pid" 2>/dev/null || return 0; sleep 0.1; done
  kill -9 "$pid" 2>/dev/null || true
}
cleanup() {
  local rc=$?
  if [[ -n ${SLURM_CONF:-} && -f $work/slurmctld.pid ]]; then
    scancel --quiet --user=root 2>/dev/null || true
  fi
  stop_daemon "$work/slurmd.pid"
  stop_daemon "$work/slurmctld.pid"
  stop_daemon "$work/munged.pid"
  if ((rc != 0)); then
    for f in "$work"/log/*.log "$work"/out/slurm-*.out; do
      [[ -f $f ]] && { echo "--- $f"; tail -n 30 "$f"; }
    done >&2
  fi
  rm -rf "$work"
}
trap cleanup EXIT

# munge: a fresh key and socket of our own, so a system munged (if any) is left alone.
dd if=/dev/urandom of="$work/munge.key" bs=1024 count=1 status=none
chmod 400 "$work/munge.key"
munged --force --socket="$work/munge.socket" --key-file="$work/munge.key" --pid-file="$work/munged.pid" \
  --log-file="$work/log/munged.log" --seed-file="$work/munged.seed"
wait_for 10 test -S "$work/munge.socket"

ctld_port=$(free_port)
slurmd_port=$(free_port "$ctld_port")
mem_mb=$(awk '/MemTotal/ { m = int($2 / 1024); print (m < 2048 ? m : 2048) }' /proc/meminfo)
# No cgroups: proctrack/linuxproc follows a job's processes through /proc and task/none binds nothing,
# so slurmd runs in containers and VMs without a delegated cgroup tree.
cat >"$work/slurm.conf" <<EOF
ClusterName=scoretrack-test
SlurmctldHost=localhost(127.0.0.1)
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket=$work/munge.socket
CredType=cred/munge
StateSaveLocation=$work/state
SlurmdSpoolDir=$work/spool
SlurmctldPidFile=$work/slurmctld.pid
SlurmdPidFile=$work/slurmd.pid
SlurmctldLogFile=$work/log/slurmctld.log
SlurmdLogFile=$work/log/slurmd.log
PlugStackConfig=$work/plugstack.conf
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
SwitchType=switch/none
MpiDefault=none
SchedulerType=sched/builtin
SelectType=select/cons_tres
SelectTypeParameters=CR_Core_Memory
ReturnToService=2
NodeName=localhost NodeAddr=127.0.0.1 CPUs=$(nproc) RealMemory=$mem_mb State=UNKNOWN
PartitionName=test Nodes=localhost Default=YES MaxTime=INFINITE State=UP
EOF
: >"$work/plugstack.conf"
export SLURM_CONF=$work/slurm.conf
slurmctld -f "$SLURM_CONF"
slurmd -f "$SLURM_CONF" -N localhost
if ! wait_for 30 bash -c '[[ $(sinfo -h -n localhost -o %T 2>/dev/null) == idle ]]'; then
  echo "test_slurm: the node did not become idle: $(sinfo -h -o '%T %E' 2>&1)" >&2
  exit 1
fi
echo "test_slurm: one-node cluster up ($(sinfo -h -o '%P %D %T %c CPUs %m MB'), ports $ctld_port/$slurmd_port)"

make_grid "$work/grid.json"
mkdir -p "$work/out"
# The job array as a user submits it: the #SBATCH defaults of the script (32 tasks, 4 CPUs, 6 GB) are
# overridden to fit this node.
start=$(date +%s.%N)
SCORETRACK=$bin timeout 300 sbatch --wait --quiet --array=0-3 --cpus-per-task=1 --mem=400M \
  --output="$work/out/slurm-%A_%a.out" --chdir="$work" \
  "$root/scripts/sweep_array.sbatch" "$samples/detections.json" "$samples" "$work/grid.json" "$work/out"
echo "test_slurm: job array of 4 tasks finished in $(awk -v s="$start" -v e="$(date +%s.%N)" 'BEGIN { printf "%.1f", e - s }') s"
for i in 0 1 2 3; do
  [[ -f $work/out/shard-$i/results.csv ]] || { echo "test_slurm: shard $i wrote no results" >&2; exit 1; }
  grep -q "sweep: .* in shard $i/4" "$work"/out/slurm-*_"$i".out ||
    { echo "test_slurm: task $i did not run shard $i/4" >&2; exit 1; }
done
grep -q "memory" "$work"/out/slurm-*_0.out || { echo "test_slurm: no memory estimate printed" >&2; exit 1; }

"$bin" -q sweep merge "$work"/out/shard-* --out "$work/merged" >/dev/null
"$bin" -q sweep --detections "$samples/detections.json" --dataroot "$samples" --split val \
  --config cbmot-score --grid-file "$work/grid.json" --jobs 2 --out "$work/single" >/dev/null
compare_sweeps "$work/merged" "$work/single" test_slurm
