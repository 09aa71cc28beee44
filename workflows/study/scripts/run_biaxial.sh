#!/usr/bin/env bash
# One biaxial run of the study (the Snakefile's biaxial rule).
# Usage: run_biaxial.sh BIN DIR THREADS CHECKPOINT_EVERY ROOT -- biaxial options...
# A folder left with checkpoints by an interrupted run of the same command and the same program is
# resumed, so a long run stopped with its Slurm job (time limit, preemption, Ctrl-C) loses at most
# one checkpoint interval.
set -uo pipefail
bin=$1 dir=$2 threads=$3 every=$4 root=$5
shift 6
cmd=("$bin/biaxial" "$@" --out "$dir" --threads "$threads")
[[ $every != 0 ]] && cmd+=(--checkpoint-every "$every")
program="program: $(sha256sum "$bin/biaxial" | cut -d' ' -f1) $bin/biaxial"

finish() {
  # A finished run keeps no checkpoints: a forced rerun must start afresh, not resume.
  [[ $1 == 0 ]] && rm -rf "$dir/checkpoints"
  exit "$1"
}

if [[ -d $dir/checkpoints && -f $dir/command.txt && $(head -n 1 "$dir/command.txt") == "${cmd[*]}" ]] &&
  grep -qxF "$program" "$dir/command.txt"; then
  echo "resuming $dir from its newest checkpoint"
  "$bin/biaxial" --resume "$dir" --threads "$threads"
  rc=$?
  # 2: no usable checkpoint and the folder left as it was; anything else is the run's own result.
  [[ $rc != 2 ]] && finish $rc
  echo "no usable checkpoint: starting again"
fi

rm -rf "$dir"
mkdir -p "$dir"
{
  echo "${cmd[*]}"
  echo "version: $(git -C "$root" describe --always --dirty --abbrev=12 2>/dev/null || echo unknown)"
  echo "$program"
  echo "host: $(hostname)${SLURM_JOB_ID:+, slurm job $SLURM_JOB_ID}"
} >"$dir/command.txt"
echo "${cmd[*]}"
"${cmd[@]}"
finish $?
