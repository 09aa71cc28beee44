#!/usr/bin/env bash
# Runs a set of biaxial tests listed in a file, a few at a time, resumable: a run whose folder holds
# summary.json is done; one whose folder holds a checkpoint but no summary.json (stopped, or killed)
# is resumed from it with `biaxial --resume`; one whose folder exists without either is left alone
# (running, or failed before its first checkpoint: remove the folder to start it again). Each
# folder gets command.txt (the exact command) and OUT/NAME.log (the run's output, appended on
# resume). Compare the folders with build/examples/convergence.
#
# usage: benchmarks/tradeoff/run_set.sh RUNS-FILE OUT-DIR
#   RUNS-FILE: one run per line, "NAME OPTION...", options of build/examples/biaxial; # starts a comment
# environment: BIAXIAL=path (default build/examples/biaxial), JOBS=n runs at a time (default 2),
#   THREADS=n threads per run (default 1)
# example: benchmarks/tradeoff/run_set.sh benchmarks/tradeoff/equilibrium_runs.txt out/equilibrium
set -euo pipefail
if [[ ${1:-} == --help || $# -ne 2 ]]; then
  sed -n '2,14p' "$0" | sed 's/^# \{0,1\}//'
  [[ ${1:-} == --help ]] && exit 0 || exit 2
fi
root=$(cd "$(dirname "$0")/../.." && pwd)
bin=${BIAXIAL:-$root/build/examples/biaxial}
jobs=${JOBS:-2}
threads=${THREADS:-1}
runs=$1
out=$2
[[ -x $bin ]] || { echo "run_set: $bin not found (cmake --build build --target biaxial)" >&2; exit 2; }
[[ -r $runs ]] || { echo "run_set: cannot read $runs" >&2; exit 2; }
mkdir -p "$out"
while read -r name options; do
  [[ -z $name || $name == \#* ]] && continue
  dir=$out/$name
  if [[ -e $dir/summary.json ]]; then
    echo "run_set: $name is done"
    continue
  fi
  if compgen -G "$dir/checkpoints/checkpoint_*.bin" >/dev/null; then
    cmd=("$bin" --resume "$dir" --threads "$threads")
  elif [[ -e $dir ]]; then
    echo "run_set: $name exists without a checkpoint or summary.json, not run again"
    continue
  else
    # shellcheck disable=SC2086  # the options are words
    cmd=("$bin" --frame-strain 0 --threads "$threads" --out "$dir" $options)
  fi
  while (($(jobs -rp | wc -l) >= jobs)); do sleep 5; done
  echo "run_set: $name: ${cmd[*]}"
  (
    mkdir -p "$dir"
    echo "${cmd[*]}" >>"$dir/command.txt"
    "${cmd[@]}" >>"$out/$name.log" 2>&1 || echo "run_set: $name failed, see $out/$name.log" >&2
  ) &
done <"$runs"
wait
echo "run_set: all runs of $runs are in $out"
