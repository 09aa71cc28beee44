#!/usr/bin/env bash
# A commit against the work tree, interleaved run by run, with 1 and 2 threads (issue 14, item 2).
#
#   REV=8b1a5f2 bash benchmarks/peers/ab_threads.sh
#
# On a shared machine the speed of a core drifts by tens of percent within minutes, so two profiles
# taken one after the other do not compare. Here every repeat runs, back to back on the same
# packing: before 1 thread, after 1 thread, before 2 threads, after 2 threads. Printed per scene:
# the median ms per step of each, the 2-thread speed-up of each, and the median of the per-repeat
# ratios after / before (below 1: the work tree is faster). The scene and packing are those of
# thread_profile.sh (mhbs_driver on the 24,000-disc tile of cost_growth.sh, automatic dt).
#
# Knobs (environment): REV (required), SCENES ("bonded frictional rolling"), STEPS (1500),
# REPEATS (9), PACKING (the tile), BUILD (build: its scaling program makes the packing).
set -euo pipefail
source "$(dirname "$0")/../common/script_help.sh" "$@"
ROOT=$(cd "$(dirname "$0")/../.." && pwd)
cd "$ROOT"
REV=${REV:?set REV to the commit to compare against}
SCENES=${SCENES:-"bonded frictional rolling"}
STEPS=${STEPS:-1500}
REPEATS=${REPEATS:-9}
BUILD=${BUILD:-build}
source "$ROOT/benchmarks/common/driver_runs.sh"
WORK=$(mktemp -d)
trap 'rm -rf "$WORK"' EXIT
mkdir -p "$WORK/before"
git archive "$REV" include benchmarks/peers | tar -x -C "$WORK/before"
for side in before after; do
    src=$ROOT
    [ $side = before ] && src=$WORK/before
    build_driver "$src" "$WORK/driver_$side"
done

tile_packing
run() { timed_run "$WORK/driver_$1" "$2" "$3"; }  # $1 side, $2 scene, $3 threads -> seconds

echo "== $REV (before) against the work tree (after): $(($(wc -l <"$PACKING") - 3)) discs in $PACKING, $STEPS steps, $REPEATS interleaved repeats"
for scene in $SCENES; do
    echo "-- $scene (load before $(cut -d' ' -f1 /proc/loadavg))"
    : >"$WORK/rows"
    for r in $(seq 1 "$REPEATS"); do
        echo "$(run before "$scene" 1) $(run after "$scene" 1) $(run before "$scene" 2) $(run after "$scene" 2)" >>"$WORK/rows"
    done
    col() { awk -v c="$1" '{ print $c }' "$WORK/rows" | median; }
    b1=$(col 1) a1=$(col 2) b2=$(col 3) a2=$(col 4)
    r1=$(awk '{ print $2 / $1 }' "$WORK/rows" | median)
    r2=$(awk '{ print $4 / $3 }' "$WORK/rows" | median)
    awk -v b1="$b1" -v a1="$a1" -v b2="$b2" -v a2="$a2" -v r1="$r1" -v r2="$r2" -v s="$STEPS" -v l="$(cut -d' ' -f1 /proc/loadavg)" 'BEGIN {
        printf "   median ms per step: before 1 thread %.3f, 2 threads %.3f (speed-up %.2f); after 1 thread %.3f, 2 threads %.3f (speed-up %.2f)\n",
            1e3 * b1 / s, 1e3 * b2 / s, b1 / b2, 1e3 * a1 / s, 1e3 * a2 / s, a1 / a2
        printf "   after / before, median of the per-repeat ratios: 1 thread %.3f, 2 threads %.3f (load after %s)\n", r1, r2, l
    }'
done
