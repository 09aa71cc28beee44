#!/usr/bin/env bash
# Draws docs/speed_accuracy.png from the speed-accuracy runs' tracked results
# (benchmarks/results/equilibrium/grown1500_* and benchmarks/results/speed_accuracy/, made by
# run_set.sh from equilibrium_runs.txt and speed_accuracy_runs.txt): every run against the reference.
# usage: benchmarks/tradeoff/speed_accuracy_figure.sh [out.png]   (default docs/speed_accuracy.png)
# environment: CONVERGENCE=path (default build/examples/convergence)
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
[[ ${1:-} == --help ]] && { sed -n '2,6p' "$0" | sed 's/^# //'; exit 0; }
out=$(realpath -m "${1:-$root/docs/speed_accuracy.png}")
conv=${CONVERGENCE:-$root/build/examples/convergence}
cd "$root/benchmarks/results"
table=$(mktemp)
trap 'rm -f "$table"' EXIT
"$conv" --against first --csv "$table" equilibrium/grown1500_t5e-5 \
  equilibrium/grown1500_t1e-4 speed_accuracy/sa1500_t1.01e-4 \
  equilibrium/grown1500_cr0625 equilibrium/grown1500_cr03125 speed_accuracy/sa1500_cr015625 \
  speed_accuracy/sa1500_aff_i2e-4 speed_accuracy/sa1500_aff_i2e-4_t5e-5 speed_accuracy/sa1500_dt095 \
  speed_accuracy/sa1500_F4 speed_accuracy/sa1500_aff_i25e-6_max2e-4 speed_accuracy/sa1500_aff_i125e-7_max2e-4 speed_accuracy/sa400_default speed_accuracy/sa400_fast >/dev/null
/usr/bin/python3 "$root/benchmarks/tradeoff/speed_accuracy_figure.py" "$table" "$out" \
  "Error against cost of the bonded biaxial test (274 K / 10 MPa / 1 MPa, seed 1): each run against the converged grown1500_t5e-5 (1,500 discs, equilibrium driver, tolerance 5e-5); 1,500 discs but the two sa400 runs; binaries of d3eeca9, ed9757b and 2942e9b (docs/speed-accuracy.md)" \
  "$("$conv" --tolerances)" sa1500_t1.01e-4
echo "wrote $out"
