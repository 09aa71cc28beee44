#!/usr/bin/env bash
# Draws docs/equilibrium_convergence.png from the convergence study's tracked results
# (benchmarks/results/equilibrium/, made by run_set.sh from equilibrium_runs.txt).
# usage: benchmarks/tradeoff/equilibrium_figure.sh [out.png]   (default docs/equilibrium_convergence.png)
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
[[ ${1:-} == --help ]] && { sed -n '2,4p' "$0" | sed 's/^# //'; exit 0; }
out=$(realpath -m "${1:-$root/docs/equilibrium_convergence.png}")
cd "$root/benchmarks/results/equilibrium"
eq="eq1500_t1e-4=equilibrium tol 1e-4 inc 1e-4,eq1500_t5e-5=tol 5e-5,eq1500_t2.5e-5=tol 2.5e-5,eq1500_i5e-5=inc 5e-5"
/usr/bin/python3 "$root/benchmarks/tradeoff/convergence_figure.py" "$out" \
  "q against axial strain: equilibrium driver and constant rates on one specimen per size, 274 K / 10 MPa / 1 MPa, seed 1, stiff_debris + bridge, runs of commit 5274736 (benchmarks/tradeoff/equilibrium_runs.txt)" \
  "1,500 discs to 15 %|0.15|$eq,cr1500_015625=constant 0.015625 1/s" \
  "1,500 discs, the peak|0.006|$eq,cr1500_0625=constant 0.0625 1/s,cr1500_03125=constant 0.03125 1/s,cr1500_015625=constant 0.015625 1/s" \
  "6,000 discs to 2 %|0.02|eq6k_default=equilibrium tol 1e-4,eq6k_t5e-5=tol 5e-5" \
  "24,000 discs to 1 %|0.01|eq24k_default=equilibrium tol 1e-4,eq24k_t5e-5=tol 5e-5"
echo "wrote $out"
