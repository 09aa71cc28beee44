#!/usr/bin/env bash
# Stability at the extremes of the biaxial options: each case either runs to its end or is refused
# before any work with a clear error; none may blow up midway. A case still running after LIMIT
# seconds (a stiff bond makes the time step tiny) is stopped and reported with how far it got.
# Prints one table row per case.
#   bash benchmarks/stability/extremes.sh [path/to/biaxial] [LIMIT=60]
source "$(dirname "$0")/../common/script_help.sh" "$@"
set -uo pipefail
cd "$(dirname "$0")/../.."
biaxial=${1:-build/examples/biaxial}
limit=${2:-60}
work=$(mktemp -d)
base=(--particles 200 --strain-rate 2 --max-strain 0.01 --threads 1 --quiet)
printf '| case | options | outcome | peak q (kPa) | steps | dt (s) | time (s) |\n|---|---|---|---|---|---|---|\n'
row() {  # row NAME OPTIONS...
  local name=$1
  shift
  local out=$work/$name start end rc
  start=$(date +%s.%N)
  timeout "$limit" "$biaxial" "${base[@]}" "$@" --out "$out" >"$out.log" 2>&1
  rc=$?
  end=$(date +%s.%N)
  local t
  t=$(printf '%.1f' "$(echo "$end - $start" | bc)")
  if ((rc == 0)); then
    local peak steps dt
    peak=$(grep -o '"peak_q": [-0-9.e+]*' "$out/summary.json" | awk '{printf "%.0f", $2 / 1e3}')
    steps=$(grep -o '"steps": [0-9]*' "$out/summary.json" | awk '{print $2}')
    dt=$(grep -o '"dt": [-0-9.e+]*' "$out/summary.json" | head -1 | awk '{printf "%.3g", $2}')
    printf '| %s | `%s` | ran to the end | %s | %s | %s | %s |\n' "$name" "$*" "$peak" "$steps" "$dt" "$t"
  elif ((rc == 124)); then
    local rows last
    rows=$(($(wc -l <"$out/history.csv" 2>/dev/null || echo 1) - 1))
    last=$(tail -1 "$out/history.csv" 2>/dev/null | cut -d, -f1,3 | awk -F, '{printf "step %s, eps_a %.3g %%", $1, 100 * $2}')
    printf '| %s | `%s` | still running without blow-up when stopped after %s s (%s history rows, %s) | | | | %s |\n' \
      "$name" "$*" "$limit" "$rows" "$last" "$t"
  else
    printf '| %s | `%s` | exit %d: %s | | | | %s |\n' "$name" "$*" "$rc" "$(tail -1 "$out.log" | cut -c1-160)" "$t"
  fi
}
row reference
row stiffest_constant_bond --thickness constant --lmin 1e-9
row thinnest_accepted_lmin --thickness constant --lmin 0
row largest_density_scaling --density-scaling 1e12
row density_scaling_1e8 --density-scaling 1e8
row huge_density_scaling --density-scaling 1e300
row largest_dt_safety --dt-safety 1
row dt_safety_above_one --dt-safety 1.01
row fixed_dt_above_bound --dt 1e-3
rm -rf "$work"
