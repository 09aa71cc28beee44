#!/usr/bin/env bash
# Where the bonded peak stops depending on the loading rate (docs/speed-accuracy.md, "Strain rate
# below the reference"). Runs build/examples/biaxial on one specimen (seed 1, consolidation platen
# limited to 0.5 1/s whatever the shear rate, so every rate shears the same bonded specimen) at
# 274 K / 10 MPa / 1 MPa to 3 % axial strain, one rate at a time on one thread, and writes
# <results>/rates.csv: cost, peak q, q at 1 % and 2 %, and where the bonds broke by state B (peak)
# and C (2 %), counted per quarter of the specimen height (bottom to top). A loading wave from the
# moving top platen shows as breakage piled up in the top quarter; a quasi-static test breaks
# bonds over the whole height. A rate whose folder has summary.json is not run again.
#
# usage: benchmarks/tradeoff/rate_convergence.sh [results-dir]      (default out/rate_convergence)
# environment:
#   BIAXIAL=path         the program (default build/examples/biaxial)
#   RATES="0.25 ..."     shear strain rates, 1/s (default 0.25 0.0625 0.015625)
#   PARTICLES=1500       number of discs
set -euo pipefail
source "$(dirname "$0")/../common/script_help.sh" "$@"
root=$(cd "$(dirname "$0")/../.." && pwd)
bin=${BIAXIAL:-$root/build/examples/biaxial}
res=${1:-out/rate_convergence}
rates=${RATES:-0.25 0.0625 0.015625}
particles=${PARTICLES:-1500}
[ -x "$bin" ] || { echo "rate_convergence: $bin not found (cmake --build build --target biaxial)" >&2; exit 2; }
mkdir -p "$res"

json_number() { sed -n "s/.*\"$2\": \([-0-9.eE+]*\).*/\1/p" "$1" | head -1; }

# Broken bonds of a state per quarter of the specimen height at that state: "q1 q2 q3 q4".
quarters() {
    local dir=$1 state=$2
    awk -F, 'FNR == 1 { next }
             FILENAME ~ /particles_/ { if (lo == "" || $2 < lo) lo = $2; if (hi == "" || $2 > hi) hi = $2; next }
             { k = int(4 * ($2 - lo) / (hi - lo)); if (k < 0) k = 0; if (k > 3) k = 3; n[k]++ }
             END { printf "%d %d %d %d", n[0], n[1], n[2], n[3] }' \
        "$dir/particles_$state.csv" "$dir/broken_bonds_$state.csv"
}

# q (kPa) at the first history row at or past an axial strain.
q_at() {
    awk -F, -v e="$2" 'NR > 1 && $3 + 1e-9 >= e { printf "%.1f", $6 / 1e3; exit }' "$1/history.csv"
}

out="$res/rates.csv"
echo "particles,rate,steps,wall_s,bonds,peak_q_kpa,eps_a_peak,q_1pct_kpa,q_2pct_kpa,broken_B_q1,broken_B_q2,broken_B_q3,broken_B_q4,broken_C_q1,broken_C_q2,broken_C_q3,broken_C_q4" > "$out.tmp"
for rate in $rates; do
    dir="$res/n${particles}_r$rate"
    if [ ! -f "$dir/summary.json" ]; then
        echo "rate_convergence: $particles discs at $rate 1/s -> $dir"
        "$bin" --particles "$particles" --strain-rate "$rate" --consolidation-rate 0.5 --max-strain 0.03 \
            --frame-strain 0 --threads 1 --quiet --out "$dir" > "$dir.log" 2>&1 || { echo "run failed: $dir.log" >&2; exit 1; }
    fi
    s="$dir/summary.json"
    for state in B C; do
        [ -f "$dir/broken_bonds_$state.csv" ] || { echo "rate_convergence: $dir has no state $state" >&2; exit 1; }
    done
    peak=$(json_number "$s" peak_q)
    [ -n "$peak" ] || { echo "rate_convergence: $s has no peak_q" >&2; exit 1; }
    echo "$particles,$rate,$(json_number "$s" steps),$(json_number "$s" wall_seconds),$(json_number "$s" bonds_initial),$(awk -v p="$peak" 'BEGIN { printf "%.1f", p / 1e3 }'),$(json_number "$s" eps_a_at_peak),$(q_at "$dir" 0.01),$(q_at "$dir" 0.02),$(quarters "$dir" B | tr ' ' ','),$(quarters "$dir" C | tr ' ' ',')" >> "$out.tmp"
done
mv "$out.tmp" "$out"
column -s, -t < "$out"
