#!/usr/bin/env bash
# Stability at the extremes, study rows (issue 5, item 4): the largest stable dt / dt_crit with and
# without PFC local damping, and float against double over 1e6 steps.
#
#   bash benchmarks/stability/run_stability.sh
#
# Knobs (environment): BUILD (build), SIZES ("1000 3000"), ALPHAS ("0.7 0"),
# WALL_KNS ("3e10 6e8"), STEPS (20000 steps per dt trial), SEED (1), TOUCHING (3.5 static touching
# contacts per disc after the affine compression; settling lowers or raises it a little: the
# settled value is in each result row), PRECISION_STEPS (1000000),
# STRIDE (10: energy sampled every STRIDE steps in the precision rows).
#
# Writes benchmarks/results/stability.csv (columns in benchmarks/stability/stability.cpp, plus the
# 1-minute load average when the call started). One thread; nothing runs in parallel.
set -euo pipefail
source "$(dirname "$0")/../common/script_help.sh" "$@"
cd "$(dirname "$0")/../.."
BUILD=${BUILD:-build}
SIZES=${SIZES:-"1000 3000"}
ALPHAS=${ALPHAS:-"0.7 0"}
WALL_KNS=${WALL_KNS:-"3e10 6e8"}
STEPS=${STEPS:-20000}
TOUCHING=${TOUCHING:-3.5}
SEED=${SEED:-1}
PRECISION_STEPS=${PRECISION_STEPS:-1000000}
STRIDE=${STRIDE:-10}
RES=benchmarks/results
CSV=$RES/stability.csv
BIN=$BUILD/benchmarks/stability

[[ -d $BUILD ]] || cmake -S . -B "$BUILD" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$BUILD" --target stability -j2 >/dev/null
mkdir -p "$RES"
echo "uptime before: $(uptime)"
echo "study,scalar,discs,alpha,wall_kn,dt_fraction,steps,outcome,ke_max_over_e0,ke_end_over_e0,drift_over_e0,max_dev_over_e0,drift_over_ke_peak,wall_s,note,load1" >"$CSV"
call() {
    local load
    load=$(cut -d' ' -f1 /proc/loadavg)
    OMP_NUM_THREADS=1 "$BIN" "$@" | sed "s/\$/,$load/" | tee -a "$CSV"
}
for n in $SIZES; do
    for kn in $WALL_KNS; do
        for a in $ALPHAS; do call dtlimit "$n" "$SEED" "$a" "$kn" "$STEPS" "$TOUCHING"; done
    done
done
for s in double float; do call precision "$s" "$PRECISION_STEPS" "$STRIDE"; done
echo "uptime after: $(uptime)"

# Summary: the limits, and the precision rows.
echo
awk -F, '$1 == "dt_limit_result" {
        printf "N %5d  alpha %-3s  wall kn %-6s  %-16s dt/dt_crit = %.4f  (%s)\n", $3, $4, $5, $8, $6, $15 }' "$CSV"
awk -F, '$1 == "precision" { printf "%-6s %8d steps  drift/E0 %s  max|E-E0|/E0 %s  drift/KE_peak %s\n", $2, $7, $11, $12, $13 }
         $1 == "precision_time" { printf "%-6s %8d steps  wall %s s (%s)\n", $2, $7, $14, $15 }' "$CSV"
echo "wrote $CSV"
