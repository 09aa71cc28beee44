#!/usr/bin/env bash
# Cost growth (issue 14, item 6): time per step against the disc count, 1 and 2 threads, and
# memory per disc, for the bonded MH scene (the library's main scene) and the frictional one.
#
#   bash benchmarks/scaling/cost_growth.sh
#   SCENES=bonded TILES="1 4 16" PASSES=1 bash benchmarks/scaling/cost_growth.sh   # a quick look
#
# The packings: one 1,500-disc specimen from the library's generator (`scaling pack 1500 SEED`,
# multi-layer compaction, e_p = 0.27), tiled K times side by side (`scaling tile`), so every size
# has the same structure per disc: 1,500 x (1 2 4 8 16 32 64) = 1,500 to 96,000 discs. Each run is
# `mhbs_driver run PACKING SCENE STEPS THREADS 0 WARMUP` (benchmarks/peers/mhbs_driver.cpp, the
# peer script's driver: rigid walls on the packing's box, automatic dt, bonds formed on every pair
# with a gap below l_cr for the bonded scene), pinned with taskset (1 thread on CPU 0, 2 threads
# on CPUs 0-1, OMP_PROC_BIND=true), under /usr/bin/time for the peak resident memory.
# STEPS = max(50, BUDGET / N), so every run does about the same work (BUDGET disc-steps).
#
# Knobs (environment): BUILD (build: its benchmarks/scaling program makes the packings), SEED (1),
# TILES ("1 2 4 8 16 32 64"), SCENES ("bonded frictional"), THREADS ("1 2"), PASSES (2: the whole
# sweep runs PASSES times, one pass after the other), BUDGET (6e7 disc-steps), WARMUP (50).
#
# Writes benchmarks/results/cost_growth_raw.csv (one row per run, with the 1-minute load average
# when it started) as runs finish, then benchmarks/results/cost_growth.csv (median over passes of
# the nanoseconds per disc and step, per scene, threads and size) and prints both summaries:
# cost per disc-step against N, and memory per disc (least-squares slope of peak RSS against N).
set -euo pipefail
source "$(dirname "$0")/../common/script_help.sh" "$@"
ROOT=$(cd "$(dirname "$0")/../.." && pwd)
cd "$ROOT"
BUILD=${BUILD:-build}
SEED=${SEED:-1}
TILES=${TILES:-"1 2 4 8 16 32 64"}
SCENES=${SCENES:-"bonded frictional"}
THREADS=${THREADS:-"1 2"}
PASSES=${PASSES:-2}
BUDGET=${BUDGET:-6e7}
WARMUP=${WARMUP:-50}
source "$ROOT/benchmarks/common/driver_runs.sh"
RES=benchmarks/results
RAW=$RES/cost_growth_raw.csv
CSV=$RES/cost_growth.csv
WORK=${WORK:-/tmp/mhbs_cost_growth}
mkdir -p "$RES" "$WORK"

[ -x "$BUILD/benchmarks/scaling" ] || cmake --build "$BUILD" --target scaling
[ -x /usr/bin/time ] || { echo "cost_growth: /usr/bin/time is needed (apt-get install time)" >&2; exit 2; }
build_driver "$ROOT" "$WORK/mhbs_driver"

BASE=$RES/packing_growth_1500_seed$SEED.txt
if [ ! -s "$BASE" ]; then
    OMP_NUM_THREADS=1 "$BUILD/benchmarks/scaling" pack 1500 "$SEED" "$BASE.tmp"
    mv "$BASE.tmp" "$BASE"
fi
for k in $TILES; do
    f=$RES/packing_growth_1500_seed${SEED}_x$k.txt
    [ -s "$f" ] || "$BUILD/benchmarks/scaling" tile "$BASE" "$k" "$f"
done

echo "pass,scene,threads,discs,steps,seconds,cpu_seconds,ns_per_disc_step,rows,touching,bonds,rebuilds,max_rss_kb,load_1min" >"$RAW"
printf '%4s %10s %7s %7s %7s %9s %11s %9s %8s %6s\n' pass scene threads discs steps seconds "ns/disc-st" "rows/disc" "RSS MB" load
for pass in $(seq 1 "$PASSES"); do
    for k in $TILES; do
        f=$RES/packing_growth_1500_seed${SEED}_x$k.txt
        n=$((1500 * k))
        steps=$(awk -v b="$BUDGET" -v n="$n" 'BEGIN { s = int(b / n); print (s < 50 ? 50 : s) }')
        for scene in $SCENES; do
            for t in $THREADS; do
                load=$(cut -d' ' -f1 /proc/loadavg)
                out=$(pinned "$t" /usr/bin/time -f 'rss %M' "$WORK/mhbs_driver" run "$f" "$scene" "$steps" "$t" 0 "$WARMUP" 2>&1)
                row=$(grep '^mhbs,' <<<"$out")
                rss=$(sed -n 's/^rss //p' <<<"$out")
                # mhbs,scene,threads,discs,steps,seconds,disc_steps_per_s,dt,rebuilds,rows,touching,bonds,cpu_seconds
                IFS=, read -r _ _ _ discs st sec _ _ reb rows touch bonds cpu <<<"$row"
                ns=$(awk -v s="$sec" -v n="$discs" -v st="$st" 'BEGIN { printf "%.2f", 1e9 * s / (n * st) }')
                echo "$pass,$scene,$t,$discs,$st,$sec,$cpu,$ns,$rows,$touch,$bonds,$reb,$rss,$load" >>"$RAW"
                printf '%4s %10s %7s %7s %7s %9s %11s %9.3f %8.1f %6s\n' "$pass" "$scene" "$t" "$discs" "$st" "$sec" "$ns" \
                    "$(awk -v r="$rows" -v n="$discs" 'BEGIN { print r / n }')" "$(awk -v m="$rss" 'BEGIN { print m / 1024 }')" "$load"
            done
        done
    done
done

# Medians over passes, and the memory slope.
awk -F, 'NR > 1 { key = $2 "," $3 "," $4; v[key] = v[key] " " $8; r[key] = $13; rows[key] = $9 / $4; bonds[key] = $11 / $4 }
END {
    print "scene,threads,discs,median_ns_per_disc_step,min_ns,max_ns,passes,rows_per_disc,bonds_per_disc,max_rss_kb"
    for (key in v) {
        n = split(substr(v[key], 2), a, " ")
        for (i = 1; i <= n; i++) for (j = i + 1; j <= n; j++) if (a[j] < a[i]) { t = a[i]; a[i] = a[j]; a[j] = t }
        med = n % 2 ? a[(n + 1) / 2] : 0.5 * (a[n / 2] + a[n / 2 + 1])
        printf "%s,%.2f,%.2f,%.2f,%d,%.3f,%.3f,%s\n", key, med, a[1], a[n], n, rows[key], bonds[key], r[key]
    }
}' "$RAW" | (read -r head; echo "$head"; sort -t, -k1,1 -k2,2n -k3,3n) >"$CSV"

echo
echo "== median ns per disc and step (over $PASSES passes), $CSV"
awk -F, 'NR > 1 { printf "%10s %2s threads %7d discs %8.2f ns  (min %.2f, max %.2f)\n", $1, $2, $3, $4, $5, $6 }' "$CSV"
echo
echo "== memory per disc: least-squares slope of peak RSS against N (1 thread)"
awk -F, 'NR > 1 && $2 == 1 { n[$1]++; x = $3; y = $10 * 1024; sx[$1] += x; sy[$1] += y; sxx[$1] += x * x; sxy[$1] += x * y }
END { for (s in n) { b = (n[s] * sxy[s] - sx[s] * sy[s]) / (n[s] * sxx[s] - sx[s] * sx[s]); a = (sy[s] - b * sx[s]) / n[s]
      printf "%10s %8.0f bytes per disc, %6.1f MB fixed\n", s, b, a / 1048576 } }' "$CSV"
echo "rows in $RAW"
