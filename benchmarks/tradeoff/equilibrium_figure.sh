#!/usr/bin/env bash
# Draws docs/equilibrium_convergence.png from the convergence study's tracked results
# (benchmarks/results/equilibrium/, made by run_set.sh from equilibrium_runs.txt).
# usage: benchmarks/tradeoff/equilibrium_figure.sh [out.png]   (default docs/equilibrium_convergence.png)
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
[[ ${1:-} == --help ]] && { sed -n '2,4p' "$0" | sed 's/^# //'; exit 0; }
out=$(realpath -m "${1:-$root/docs/equilibrium_convergence.png}")
cd "$root/benchmarks/results/equilibrium"
sa=../speed_accuracy
ref="grown1500_t5e-5=driver tolerance 5e-5 (reference)"
/usr/bin/python3 "$root/benchmarks/tradeoff/convergence_figure.py" "$out" \
  "q against axial strain: the equilibrium driver's settings and constant rates on one grown specimen per size, 274 K / 10 MPa / 1 MPa, seed 1, stiff_debris + bridge, consolidation 0.125 1/s, runs of ed9757b to c922b5d (benchmarks/tradeoff/equilibrium_runs.txt, speed_accuracy_runs.txt)" \
  "1,500 discs to 15 %|0.15|$ref,grown1500_t1e-4=driver default,$sa/sa1500_aff_i25e-6_max2e-4=small increments (affine 2.5e-5 to 2e-4),$sa/sa1500_aff_i125e-7_max2e-4=small increments halved,grown1500_cr0625=constant 0.0625 1/s (main job)" \
  "1,500 discs, the peak|0.006|$ref,grown1500_cr0625=constant 0.0625 1/s,grown1500_cr03125=constant 0.03125 1/s,$sa/sa1500_cr015625=constant 0.015625 1/s" \
  "6,000 discs to 10 %|0.10|grown6k_aff_i25e-6_max2e-4_10=small increments,grown6k_aff_i2e-4_10=affine increments 2e-4,grown6k_aff_i2e-4_t5e-5_10=affine 2e-4 tolerance 5e-5" \
  "24,000 discs to 10 %|0.10|grown24k_aff_i25e-6_max2e-4_10=small increments (the full-size test),grown24k_aff_i125e-7_max2e-4_2=small increments halved,grown24k_aff_i2e-4_10=affine increments 2e-4,grown24k_aff_i2e-4_t5e-5_2=affine 2e-4 tolerance 5e-5" \
  "24,000 discs, the peak cascade|0.003|grown24k_cr_5pm=constant 8.33e-4 1/s (the source's 5 %/min),grown24k_aff_i2e-4_10=affine increments 2e-4,grown24k_aff_i1e-4_03=affine increments 1e-4,grown24k_aff_i25e-6_max2e-4_03=small increments,grown24k_aff_i125e-7_max2e-4_03=small increments halved"
echo "wrote $out"
