#!/usr/bin/env bash
# Stops the single-node Slurm cluster that start_single_node.sh started in DIR: cancels its jobs,
# then ends slurmd, slurmctld and munged by the process ids in their pid files. Safe to call twice.
# Usage: scripts/slurm/stop.sh DIR      (exit code 1 if a daemon is still running afterwards)
set -uo pipefail
[[ $# == 1 ]] || { sed -n '2,4p' "$0"; exit 2; }
dir=$1
[[ -d $dir ]] || exit 0

# Only a pid whose program is still the daemon named (a pid file can outlive its process); a zombie
# waiting for init to reap it has let go of its ports and files, so it counts as stopped.
alive() {
  local pid stat
  pid=$(cat "$dir/$1.pid" 2>/dev/null) || return 1
  [[ -n $pid && $(cat "/proc/$pid/comm" 2>/dev/null) == "$1" ]] || return 1
  stat=$(cut -d' ' -f3 "/proc/$pid/stat" 2>/dev/null)
  [[ -n $stat && $stat != Z ]] && echo "$pid"
}

if alive slurmctld >/dev/null && [[ -f $dir/slurm.conf ]]; then
  SLURM_CONF=$dir/slurm.conf scancel --user "$(id -un)" 2>/dev/null
  for ((k = 0; k < 20; ++k)); do
    [[ -z $(SLURM_CONF=$dir/slurm.conf squeue -h 2>/dev/null) ]] && break
    sleep 0.5
  done
fi

status=0
for daemon in slurmd slurmctld munged; do
  pid=$(alive "$daemon") || continue
  kill "$pid" 2>/dev/null
  for ((k = 0; k < 40; ++k)); do
    alive "$daemon" >/dev/null || break
    sleep 0.25
  done
  if alive "$daemon" >/dev/null; then
    kill -KILL "$pid" 2>/dev/null
    sleep 0.5
  fi
  if alive "$daemon" >/dev/null; then
    echo "slurm: $daemon (pid $pid) is still running" >&2
    status=1
  else
    echo "slurm: stopped $daemon (pid $pid)"
  fi
done
exit $status
