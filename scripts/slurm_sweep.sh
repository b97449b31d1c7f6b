#!/usr/bin/env bash
# A sweep through a real Slurm on this machine: starts a single-node Slurm (Debian's slurm-wlm and
# munge: munged, slurmctld and slurmd, each with its configuration, state and log in a scratch
# folder), submits a small sweep as one array job with a throttle (--array=1-N%2), waits for it,
# collects it, and stops the daemons. As root (the daemons need it), with slurm-wlm and munge
# installed (they are not in scripts/debian_packages.txt: a cluster's tools, not the project's):
#
#   scripts/slurm_sweep.sh [build/scenarios/icub_forcesim_run]
#
# Exit status 0: every point ran under Slurm and collect found the sweep whole; 77: skipped (no
# Slurm or not root; ctest reports the test as skipped).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
program="$(realpath "${1:-$root/build/scenarios/icub_forcesim_run}")"
for tool in munged slurmctld slurmd sbatch squeue; do
  command -v "$tool" > /dev/null || { echo "slurm_sweep: $tool missing; apt-get install slurm-wlm munge" >&2; exit 77; }
done
[[ $EUID -eq 0 ]] || { echo "slurm_sweep: run as root (munged, slurmctld and slurmd)" >&2; exit 77; }

scratch="$(mktemp -d /tmp/forcesim_slurm.XXXX)"
host="$(hostname -s)"
port=$((20000 + ($$ % 10000) * 2))  # two ports of this run's own (another may run beside it)
pids=()
stop() {
  for pid in "${pids[@]}"; do kill "$pid" 2> /dev/null || true; done
  sleep 1
  echo "slurm_sweep: daemons stopped; logs in $scratch"
}
trap stop EXIT

# munge: a key of its own and a socket in the scratch folder
dd if=/dev/urandom of="$scratch/munge.key" bs=1024 count=1 status=none
chmod 400 "$scratch/munge.key"
munged --force --key-file="$scratch/munge.key" --socket="$scratch/munge.socket" \
  --pid-file="$scratch/munged.pid" --log-file="$scratch/munged.log" --seed-file="$scratch/munged.seed"
pids+=("$(cat "$scratch/munged.pid")")

mkdir -p "$scratch/state" "$scratch/spool"
cat > "$scratch/slurm.conf" << EOF
ClusterName=forcesim
SlurmctldHost=$host
SlurmUser=root
AuthType=auth/munge
AuthInfo=socket=$scratch/munge.socket
CredType=cred/munge
SlurmctldPort=$port
SlurmdPort=$((port + 1))
StateSaveLocation=$scratch/state
SlurmdSpoolDir=$scratch/spool
SlurmctldPidFile=$scratch/slurmctld.pid
SlurmdPidFile=$scratch/slurmd.pid
SlurmctldLogFile=$scratch/slurmctld.log
SlurmdLogFile=$scratch/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
SchedulerType=sched/builtin
ReturnToService=2
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
MpiDefault=none
NodeName=$host CPUs=$(nproc) RealMemory=1000 State=UNKNOWN
PartitionName=sweep Nodes=ALL Default=YES MaxTime=INFINITE State=UP
EOF
export SLURM_CONF="$scratch/slurm.conf"
slurmctld -f "$SLURM_CONF"
slurmd -f "$SLURM_CONF"
sleep 2
pids+=("$(cat "$scratch/slurmctld.pid")" "$(cat "$scratch/slurmd.pid")")
for _ in $(seq 30); do sinfo -h -o %t 2> /dev/null | grep -q idle && break; sleep 1; done
sinfo

# a three-point sweep of a short scenario
mkdir -p "$scratch/in"
cat > "$scratch/in/tiny.yaml" << 'EOF'
name: tiny
scene: icub_mjcf/scene.xml
duration: 1.0
controllers:
  - {law: joint_pd, groups: all, gains: {kp: 60}}
EOF
cat > "$scratch/in/sweep.yaml" << EOF
name: slurm
scenario: tiny.yaml
output: $scratch/runs
set: {duration: 0.5}
grid:
  - {field: "controllers[0].gains.kp", values: [30, 60, 90]}
flags: [--no-video, --no-plots]
EOF
"$program" sweep "$scratch/in/sweep.yaml" > "$scratch/commands.txt"
n=$(wc -l < "$scratch/commands.txt")
echo "slurm_sweep: $n points, at most 2 at once"
sbatch --wait --array="1-$n%2" --output="$scratch/task_%a.log" --chdir="$scratch" \
  --wrap "sed -n \"\${SLURM_ARRAY_TASK_ID}p\" $scratch/commands.txt | sh"
"$program" collect "$scratch/in/sweep.yaml"  # exits 4 if a point did not run or complete
completed=$(grep -c "^run.completed,1$" "$scratch"/runs/slurm_00?/metrics.csv | grep -c ":1$")
[[ $completed -eq $n ]] || { echo "slurm_sweep: $completed of $n points completed" >&2; exit 1; }
echo "slurm_sweep: done; the table is $scratch/runs/sweep.csv"
