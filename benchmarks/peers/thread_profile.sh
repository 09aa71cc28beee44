#!/usr/bin/env bash
# Where a step's time goes with 1 and 2 threads (issue 14, item 2), and the 2-thread speed-up,
# for one commit of the library or the work tree.
#
#   bash benchmarks/peers/thread_profile.sh                  # the work tree
#   REV=17e90a7 bash benchmarks/peers/thread_profile.sh      # a commit ("before")
#
# The scene: benchmarks/peers/mhbs_driver.cpp (rigid walls on the packing's box, automatic dt,
# bonds at 274 K / 10 MPa formed on every pair within l_cr) on the 24,000-disc packing that
# benchmarks/scaling/cost_growth.sh makes (a 1,500-disc generated specimen tiled 16 times; it is
# made here if missing). For each scene and thread count: REPEATS timed runs of STEPS steps,
# interleaved (1 thread, 2 threads, 1 thread, ...), pinned with taskset (CPU 0; CPUs 0-1 with
# OMP_PROC_BIND=true); the median wall time per step and the speed-up (1-thread median over the
# 2-thread median). Then one `perf record` of each, and the share of the samples by part of the
# step: the force loop (force_block), the gather (gather_forces or gather_block), the integration
# (leapfrog step), the serial rest of the step (simulation::step, run or forces_and_motion, into
# which the compiler may inline step: bond log, boundary, checks), the rebuilds (neighbour list, time-step update), OpenMP's
# runtime (libgomp: barrier waits and spinning), and everything else. The machine's 1-minute load
# is printed with each block of runs.
#
# Knobs (environment): REV (work tree), SCENES ("bonded frictional rolling"), STEPS (1500),
# REPEATS (5), BUILD (build: its scaling program makes the packing).
set -euo pipefail
source "$(dirname "$0")/../common/script_help.sh" "$@"
ROOT=$(cd "$(dirname "$0")/../.." && pwd)
cd "$ROOT"
REV=${REV:-}
SCENES=${SCENES:-"bonded frictional rolling"}
STEPS=${STEPS:-1500}
REPEATS=${REPEATS:-5}
BUILD=${BUILD:-build}
source "$ROOT/benchmarks/common/driver_runs.sh"
command -v perf >/dev/null || { echo "thread_profile: perf is needed (apt-get install linux-perf)" >&2; exit 2; }
WORK=$(mktemp -d)
trap 'rm -rf "$WORK"' EXIT
SRC=$ROOT
if [ -n "$REV" ]; then
    mkdir -p "$WORK/src"
    git archive "$REV" include benchmarks/peers | tar -x -C "$WORK/src"
    SRC=$WORK/src
fi
build_driver "$SRC" "$WORK/mhbs_driver" -g

tile_packing
run() { timed_run "$WORK/mhbs_driver" "$1" "$2"; }  # $1 scene, $2 threads -> seconds

echo "== ${REV:-work tree}: $(wc -l <"$PACKING") lines in $PACKING, $STEPS steps, $REPEATS interleaved repeats"
for scene in $SCENES; do
    echo "-- $scene (load $(cut -d' ' -f1 /proc/loadavg))"
    : >"$WORK/t1"
    : >"$WORK/t2"
    for r in $(seq 1 "$REPEATS"); do
        run "$scene" 1 >>"$WORK/t1"
        run "$scene" 2 >>"$WORK/t2"
    done
    m1=$(median <"$WORK/t1")
    m2=$(median <"$WORK/t2")
    awk -v a="$m1" -v b="$m2" -v s="$STEPS" 'BEGIN { printf "   median ms per step: 1 thread %.3f, 2 threads %.3f, speed-up %.2f\n", 1e3 * a / s, 1e3 * b / s, a / b }'
    for t in 1 2; do
        pinned "$t" perf record -q -F 2000 -o "$WORK/perf.data" "$WORK/mhbs_driver" run "$PACKING" "$scene" "$STEPS" "$t" 0 50 >/dev/null 2>&1
        perf report -i "$WORK/perf.data" --no-children --sort dso,symbol --stdio -w 10,20,4000 2>/dev/null | awk -v t="$t" '
            /^ *[0-9.]+%/ {
                p = $1; sub("%", "", p); line = $0
                sub(/ +- +- *$/, "", line)          # perf pads the row with empty columns
                n = split(line, parts, ">::"); tail = parts[n]   # the function after its class
                if (line ~ /libgomp/) part = "openmp runtime"
                else if (line ~ /leapfrog</ && tail ~ /^step<(double|float)>/) part = "integration"
                else if (line !~ /simulation</) part = "other"
                else if (tail ~ /^(force_block|compute_contact_forces)/) part = "force loop"
                else if (tail ~ /^(gather_forces|gather_block)/) part = "gather"
                else if (tail ~ /^(step|run|forces_and_motion)/) part = "serial rest of step"
                else if (tail ~ /^(rebuild|update_time_step)/) part = "rebuild"
                else part = "other"
                share[part] += p
            }
            END {
                printf "   %d thread%s:", t, (t > 1 ? "s" : " ")
                n = split("force loop,gather,integration,serial rest of step,rebuild,openmp runtime,other", order, ",")
                for (k = 1; k <= n; k++) printf " %s %.1f %%%s", order[k], share[order[k]], k < n ? "," : "\n"
            }'
    done
done
