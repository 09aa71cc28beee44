#!/usr/bin/env bash
# A biaxial run killed half way leaves a history.csv that is complete to its last row.
# Usage: kill_midway.sh path/to/biaxial work-dir
set -euo pipefail
biaxial=$1
dir=$2
rm -rf "$dir"
OMP_NUM_THREADS=1 "$biaxial" --particles 200 --strain-rate 2 --max-strain 0.2 --sample-strain 1e-4 --quiet \
  --out "$dir" >/dev/null 2>&1 &
pid=$!
for _ in $(seq 1 600); do
  rows=$(($(wc -l <"$dir/history.csv" 2>/dev/null || echo 0)))
  ((rows > 20)) && break
  sleep 0.1
done
kill -9 "$pid"
wait "$pid" 2>/dev/null || true
rows=$(wc -l <"$dir/history.csv")
((rows > 20)) || { echo "only $rows rows before the kill"; exit 1; }
[[ $(tail -c 1 "$dir/history.csv" | od -An -c | tr -d ' ') == '\n' ]] || { echo "last row cut short"; exit 1; }
awk -F, 'NR == 1 { n = NF } NF != n { print "row " NR " has " NF " fields, header " n; bad = 1 } END { exit bad }' \
  "$dir/history.csv"
[[ ! -e $dir/summary.json ]] || { echo "summary.json written by a run that did not finish"; exit 1; }
echo "killed after $rows complete rows"
