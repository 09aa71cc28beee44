#!/usr/bin/env bash
# Specimen generation time and quality against size and seed (issue 13, item 6).
#
#   bash benchmarks/scaling/generation_time.sh                 # 1,500 to 24,000 discs, seeds 1-5
#   SIZES="24000" SEEDS="1 2" bash benchmarks/scaling/generation_time.sh
#
# Runs `scaling pack N SEED` (generate_specimen(for_particles(N)), one thread) PASSES times over
# every size and seed, one after the other, and prints one row per run: wall seconds, steps,
# void ratio, the layers' void ratios (lowest, highest), the largest overlap over the mean
# radius, and the 1-minute load average when the run started (the machine is shared). Rows go
# to benchmarks/results/generation_time.csv as they finish.
set -euo pipefail
source "$(dirname "$0")/../common/script_help.sh" "$@"
cd "$(dirname "$0")/../.."
BUILD=${BUILD:-build}
SIZES=${SIZES:-"1500 6000 24000"}
SEEDS=${SEEDS:-"1 2 3 4 5"}
PASSES=${PASSES:-1}
CSV=benchmarks/results/generation_time.csv
[ -x "$BUILD/benchmarks/scaling" ] || cmake --build "$BUILD" --target scaling
mkdir -p benchmarks/results
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
echo "discs,seed,pass,seconds,steps,void_ratio,layer_e_min,layer_e_max,max_overlap_r_mean,load_1min" >"$CSV"
printf '%7s %5s %4s %9s %8s %7s %15s %12s %6s\n' discs seed pass seconds steps e_p "layer e_p" "max overlap" load
for pass in $(seq 1 "$PASSES"); do
  for n in $SIZES; do
    for seed in $SEEDS; do
      load=$(cut -d' ' -f1 /proc/loadavg)
      line=$(OMP_NUM_THREADS=1 "$BUILD/benchmarks/scaling" pack "$n" "$seed" "$tmp/p.txt" 2>&1 >/dev/null | grep '^scaling:')
      # scaling: N discs in S s (K steps), void ratio E, layers A to B, max overlap O r_mean, ...
      read -r sec steps e lo hi ov <<<"$(sed -E 's/.* in ([0-9.]+) s \(([0-9]+) steps\), void ratio ([0-9.]+), layers ([0-9.]+) to ([0-9.]+), max overlap ([0-9.e+-]+) r_mean.*/\1 \2 \3 \4 \5 \6/' <<<"$line")"
      echo "$n,$seed,$pass,$sec,$steps,$e,$lo,$hi,$ov,$load" >>"$CSV"
      printf '%7s %5s %4s %9s %8s %7s %7s-%-7s %12s %6s\n' "$n" "$seed" "$pass" "$sec" "$steps" "$e" "$lo" "$hi" "$ov" "$load"
    done
  done
done
echo "rows in $CSV"
