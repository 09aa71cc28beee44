#!/usr/bin/env bash
# Draws docs/seed_pairs.png from the tracked results of the check over seeds (docs/calibration.md
# section 4, "Over seeds"): q against axial strain for the small increments and their halving on
# each 6,000-disc seed, one panel a seed.
# usage: benchmarks/tradeoff/seed_figure.sh [out.png]   (default docs/seed_pairs.png)
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
[[ ${1:-} == --help ]] && { sed -n '2,5p' "$0" | sed 's/^# //'; exit 0; }
out=$(realpath -m "${1:-$root/docs/seed_pairs.png}")
cd "$root/benchmarks/results/equilibrium"
panels=()
for s in 1 2 3 4; do
  tag=$([[ $s == 1 ]] && echo "" || echo "_s$s")
  [[ -f grown6k${tag}_aff_i25e-6_max2e-4_10/history.csv ]] || continue
  panels+=("6,000 discs seed $s to 10 %|0.10|grown6k${tag}_aff_i25e-6_max2e-4_10=small increments (2.5e-5 to 2e-4),grown6k${tag}_aff_i125e-7_max2e-4_10=halved (1.25e-5 to 2e-4)")
done
/usr/bin/python3 "$root/benchmarks/tradeoff/convergence_figure.py" "$out" \
  "q against axial strain: the small increments and their halving on four 6,000-disc specimens (seeds), 274 K / 10 MPa / 1 MPa, stiff_debris + bridge, consolidation 0.125 1/s, binaries of c922b5d (seed 1), ad2c4ef (seeds 2, 3) and 47fb7ff (seed 4) (benchmarks/tradeoff/equilibrium_runs.txt)" \
  "${panels[@]}"
echo "wrote $out"
