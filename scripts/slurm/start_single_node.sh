#!/usr/bin/env bash
# A single-node Slurm cluster on this machine, for testing the study workflow against a real
# scheduler: munged, slurmctld and slurmd as root, everything (key, config, state, logs, sockets)
# in one folder. proctrack/linuxproc and task/none need no cgroups; no accounting database.
#
# Usage: scripts/slurm/start_single_node.sh DIR     (DIR is created if missing)
# Then:  source DIR/env.sh   (sets SLURM_CONF) ... and at the end: scripts/slurm/stop.sh DIR
# Ports: MHBS_SLURM_PORT (default 6817) for slurmctld and the next one for slurmd.
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
[[ $# == 1 ]] || { sed -n '2,9p' "$0"; exit 2; }
dir=$1
port=${MHBS_SLURM_PORT:-6817}
bash "$root/scripts/install_dependencies.sh" slurm-wlm munge

for p in "$port" $((port + 1)); do
  if (exec 3<>"/dev/tcp/127.0.0.1/$p") 2>/dev/null; then
    echo "slurm: port $p is in use (another Slurm?); set MHBS_SLURM_PORT" >&2
    exit 2
  fi
done

mkdir -p "$dir"
dir=$(realpath "$dir")
# munged refuses a socket folder without search permission for all, and a key readable by others.
chmod 755 "$dir"
mkdir -p "$dir/munge" "$dir/spool" "$dir/state" "$dir/log"
chmod 755 "$dir/munge"
# Whatever was started is stopped again if a later step fails.
trap 'echo "slurm: start failed, stopping what was started" >&2; bash "$root/scripts/slurm/stop.sh" "$dir"' ERR

if command -v mungekey >/dev/null; then
  mungekey --create --keyfile="$dir/munge/munge.key" --force
else
  dd if=/dev/urandom of="$dir/munge/munge.key" bs=1024 count=1 status=none
fi
chmod 600 "$dir/munge/munge.key"
munged --key-file="$dir/munge/munge.key" --socket="$dir/munge/munge.socket" --pid-file="$dir/munged.pid" \
  --log-file="$dir/log/munged.log" --seed-file="$dir/munge/munged.seed"

host=$(hostname -s)
cpus=$(nproc)
# A little below what slurmd measures: a node configured with more memory than it has is drained.
mem=$(($(awk '/MemTotal/ {print int($2 / 1024)}' /proc/meminfo) * 9 / 10))
user=$(id -un)
cat >"$dir/slurm.conf" <<EOF
# Written by scripts/slurm/start_single_node.sh: one node, no cgroups, no accounting.
ClusterName=mhbs-test
SlurmctldHost=$host(127.0.0.1)
SlurmUser=$user
SlurmdUser=$user
AuthType=auth/munge
AuthInfo=socket=$dir/munge/munge.socket
CredType=cred/munge
SlurmctldPort=$port
SlurmdPort=$((port + 1))
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/slurmctld.pid
SlurmdPidFile=$dir/slurmd.pid
SlurmctldLogFile=$dir/log/slurmctld.log
SlurmdLogFile=$dir/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
MpiDefault=none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core_Memory
SchedulerType=sched/backfill
# Keep finished jobs an hour: without accounting, scontrol is the only record of how a job ended.
MinJobAge=3600
ReturnToService=2
NodeName=$host NodeAddr=127.0.0.1 CPUs=$cpus RealMemory=$mem State=UNKNOWN
PartitionName=main Nodes=$host Default=YES MaxTime=INFINITE State=UP
EOF
echo "export SLURM_CONF=$dir/slurm.conf" >"$dir/env.sh"
export SLURM_CONF=$dir/slurm.conf

# -c: no jobs recovered from a previous cluster's state in $dir/state.
slurmctld -c
slurmd

for ((k = 0; k < 60; ++k)); do
  state=$(sinfo -h -n "$host" -o %t 2>/dev/null || true)
  [[ $state == idle ]] && break
  sleep 1
done
if [[ $state != idle ]]; then
  echo "slurm: node $host is '${state:-unknown}' after 60 s, not idle; logs in $dir/log" >&2
  tail -n 5 "$dir/log/slurmctld.log" "$dir/log/slurmd.log" >&2 || true
  false
fi
trap - ERR
sinfo
echo "slurm: single-node cluster up ($host, $cpus CPUs, $mem MB); source $dir/env.sh; stop with scripts/slurm/stop.sh $dir"
