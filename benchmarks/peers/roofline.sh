#!/usr/bin/env bash
# Distance of each scene's step to its roofline bound on this machine, 1 thread (issue 14, item 3).
#
#   benchmarks/peers/roofline.sh                 # 2 passes, 3 interleaved repeats, 1000 steps
#   PASSES=1 REPEATS=1 STEPS=300 benchmarks/peers/roofline.sh   # quick look
#
# Uses the packings and the drivers of lammps_side_by_side.sh (run it first, with and without
# PRESSURE=1e6): the settled and the consolidated 24,000-disc packing, between the same rigid walls.
#
# Per scene, the bytes a step must move and the flops it must do are counted by hand from the
# kernels (below, per contact row and per disc). The bound is the smaller of
#   copy bandwidth / bytes per particle-step   and   FMA peak / flops per particle-step,
# with the bandwidth that `machine_limits` measures for a copy of the scene's working set (the
# columns the step streams; at 24,000 discs they fit in this machine's 32 MiB L3), and, for
# reference, of a 512 MiB copy (memory-resident). The fraction is the measured rate over the bound.
set -euo pipefail
source "$(dirname "$0")/../common/script_help.sh" "$@"

ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
PASSES=${PASSES:-2}
REPEATS=${REPEATS:-3}
STEPS=${STEPS:-1000}
WORK=${WORK:-$ROOT/build-peers}
RESULTS=$ROOT/benchmarks/results
PACKINGS=${PACKINGS:-"$RESULTS/packing_24000_seed2.txt $RESULTS/packing_24000_seed2_p1e6.txt"}
source "$ROOT/benchmarks/common/driver_runs.sh"

for p in $PACKINGS; do
    [ -s "$p" ] || { echo "roofline: no packing $p; run benchmarks/peers/lammps_side_by_side.sh (and PRESSURE=1e6) first" >&2; exit 1; }
done
mkdir -p "$WORK"
g++ -O3 -march=native -fopenmp "$ROOT/benchmarks/peers/machine_limits.cpp" -o "$WORK/machine_limits"
build_driver "$ROOT" "$WORK/mhbs_driver"

# --- hand counts -----------------------------------------------------------------------------
# Streamed bytes per contact row (8-byte columns, 4-byte indices):
#   force loop: indices i, j 8; history read and written; outputs fn, fs, fx, fy (and m with rolling
#   or bonds) written. Gather: 2 incidence entries 8, then fx, fy, fs (and m) of the row per side.
#   frictional: 8 + fs_p r+w 16 + 4 outputs 32 = 56; gather 8 + 2 x 24 = 56             -> 112 B
#   rolling:    8 + fs_p, m_p r+w 32 + 5 outputs 40 = 80; gather 8 + 2 x 32 = 72        -> 152 B
#   bonded:     8 + 9 history columns read 72 (fs_p, m_p, state, un0, kn, width, fs, m, mode)
#               + 7 written 56 (fs_p, m_p, state, fs, m, mode, event) + 5 outputs 40 = 176;
#               failure count reads event 8; gather 72                                  -> 256 B
# Per disc: integration reads 11 columns and writes 6 (leapfrog.hpp), 136; gather reads offsets 4
#   and r 8 and writes fx, fy, torque 24, 36; the force loop's indexed reads of x, y, vx, vy, w, r
#   at least once, 48                                                                   -> 220 B
# Flops per row (sqrt, div, compare, select and min/max count one each; mask logic not counted):
#   kinematics 27 (kinematics.hpp: d 2, d^2 3, sqrt, 1/d, n 2, u_n 2, r_c 4, dv 2, du_s 8, dtheta 2);
#   linear_coulomb 7 (kn u_n, select, mu Fn, Fs + ks du_s 2, two-sided cap 2); world frame 6;
#   gather 14 (sign 2, per side fx and fy 2 x 2, torque 2)                                 -> 54
#   rolling adds the law 11 (cap 3, km 4, trial 2, cap 2) and the gathered moment 4        -> 69
#   bonded adds 2 cap selects, the bond pass 65 (hydrate_bond.hpp apply_deferred: state tests 3,
#   stiffnesses 4, trials 7, strengths 2, failure tests 3, envelope point 5, lower bounds 7,
#   the holds test 7, tension/compression picks 3, debris force 10, selects of state and outputs 15),
#   its sum into the row 3 and the failure count 1                                       -> 140
# Per disc: integration 41 (leapfrog.hpp: 1/m 2, ax, ay 7 each, aw 5, v 6, x 6, speed 4, probe 4).
row_bytes() { case $1 in frictional) echo 112 ;; rolling) echo 152 ;; bonded) echo 256 ;; esac; }
row_flops() { case $1 in frictional) echo 54 ;; rolling) echo 69 ;; bonded) echo 140 ;; esac; }
# Working set (distinct bytes the step streams): per row indices 8, history 8 per column, outputs,
# incidence 8; per disc 12 columns and the CSR offset, 100.
row_footprint() { case $1 in frictional) echo 56 ;; rolling) echo 72 ;; bonded) echo 136 ;; esac; }
DISC_BYTES=220
DISC_FLOPS=41
DISC_FOOTPRINT=100


for pass in $(seq 1 "$PASSES"); do
    echo "== pass $pass of $PASSES ($STEPS steps, $REPEATS interleaved repeats, 1 thread on CPU 0; load $(cut -d' ' -f1-3 /proc/loadavg))"
    printf '%-12s %-10s %9s %8s %9s %9s %11s %11s %9s %11s %-6s %9s %9s\n' packing scene rows/disc B/step flop/step "ws (MB)" "copy ws" "measured" "GB/s" "bound ws" "limit" "fraction" "vs DRAM"
    for packing in $PACKINGS; do
        kind=settled
        [[ $packing == *_p* ]] && kind=consolidated
        DT=$(OMP_NUM_THREADS=1 "$WORK/mhbs_driver" dt "$packing")
        declare -A rate=() rows=() discs=()
        for rep in $(seq 1 "$REPEATS"); do
            for scene in frictional rolling bonded; do
                dt=$DT
                [ $scene = bonded ] && dt=0
                line=$(pinned 1 "$WORK/mhbs_driver" run "$packing" $scene "$STEPS" 1 "$dt" 50)
                rate[$scene]+="$(echo "$line" | cut -d, -f7) "
                rows[$scene]=$(echo "$line" | cut -d, -f10)
                discs[$scene]=$(echo "$line" | cut -d, -f4)
            done
        done
        for scene in frictional rolling bonded; do
            n=${discs[$scene]}
            r=${rows[$scene]}
            measured=$(echo "${rate[$scene]}" | tr ' ' '\n' | grep . | median)
            ws=$(awk -v r="$r" -v n="$n" -v f="$(row_footprint $scene)" -v d=$DISC_FOOTPRINT 'BEGIN { printf "%.0f", r * f + n * d }')
            limits=$(pinned 1 "$WORK/machine_limits" "$ws")
            awk -v kind=$kind -v scene=$scene -v r="$r" -v n="$n" -v rb="$(row_bytes $scene)" -v rf="$(row_flops $scene)" \
                -v db=$DISC_BYTES -v df=$DISC_FLOPS -v ws="$ws" -v m="$measured" -v lim="$limits" 'BEGIN {
                split(lim, L, ",")
                dram = L[4] * 1e9; peak = L[6] * 1e9; wsbw = L[10] * 1e9
                rpd = r / n
                bytes = rpd * rb + db; flops = rpd * rf + df
                fl_bound = peak / flops
                bound_ws = wsbw / bytes; limit = "memory"
                if (fl_bound < bound_ws) { bound_ws = fl_bound; limit = "flops" }
                bound_dram = dram / bytes; if (fl_bound < bound_dram) bound_dram = fl_bound
                printf "%-12s %-10s %9.2f %8.0f %9.0f %9.1f %11.1f %11.4g %9.1f %11.4g %-6s %8.0f%% %8.0f%%\n",
                    kind, scene, rpd, bytes, flops, ws / 1e6, wsbw / 1e9, m, m * bytes / 1e9, bound_ws, limit,
                    100 * m / bound_ws, 100 * m / bound_dram
            }'
        done
        unset rate rows discs
    done
    echo "   columns: B/step and flop/step per particle-step; copy ws: copy bandwidth (GB/s) over the working set;"
    echo "   measured: particle-steps/s (median); GB/s: measured x B/step; bound ws: the roofline bound in"
    echo "   particle-steps/s with the working-set bandwidth; limit: which roof is lower; vs DRAM: the fraction"
    echo "   against the bound with a 512 MiB copy's bandwidth instead"
    echo "   (machine: $(pinned 1 "$WORK/machine_limits"))"
done
