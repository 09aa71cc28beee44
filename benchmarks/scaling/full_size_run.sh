#!/usr/bin/env bash
# The full-size test (issue 14, item 4): the source's 24,000 discs at 274 K / 10 MPa / 1 MPa to
# 10 % axial strain, at one or more platen rates, each resumable from its checkpoints.
#
#   bash benchmarks/scaling/full_size_run.sh RATE [RATE...]     # run (or resume) and report
#   REPORT_ONLY=1 bash benchmarks/scaling/full_size_run.sh 0.0625 0.03125
#   MAX_STRAIN=0.02 THREADS=1 bash benchmarks/scaling/full_size_run.sh 0.0625 0.03125   # the peak's halving only
#
# Knobs (environment): BIN (build/examples), OUT (results/full_size), PARTICLES (24000), SEED (1),
# THREADS (1 per run: the runs of several rates go side by side, one core each), MAX_STRAIN (0.10),
# CHECKPOINT (0.01 of axial strain between checkpoints), CONSOLIDATION_RATE (0.125 1/s for every
# rate, so the halving check compares one specimen).
#
# Each rate runs `biaxial --particles N --seed S --strain-rate RATE --max-strain 0.10
# --checkpoint-every 0.01 --out OUT/nN_seedS_rRATE` (the calibrated defaults otherwise), with its
# terminal output in OUT/nN_seedS_rRATE.log; a folder that already holds a checkpoint is resumed
# with `biaxial --resume`. The rates given run at the same time. Then, for every rate, the report:
# steps, the wall time before shearing (generation and consolidation), shearing, and in total
# (from timing.csv; a resumed run's pieces are summed from the log), the shear steps per second,
# peak q and its strain, q at 10 %, broken bonds; and for each pair of rates r, r/2 the halving
# check (peak q within 5 %, residual within 10 %, docs/calibration.md section 4).
set -euo pipefail
ROOT=$(cd "$(dirname "$0")/../.." && pwd)
cd "$ROOT"
BIN=${BIN:-build/examples}
OUT=${OUT:-results/full_size}
PARTICLES=${PARTICLES:-24000}
SEED=${SEED:-1}
THREADS=${THREADS:-1}
MAX_STRAIN=${MAX_STRAIN:-0.10}
CHECKPOINT=${CHECKPOINT:-0.01}
# One consolidated specimen for every rate (biaxial's default is twice --strain-rate, which gives
# each rate its own specimen): twice the fastest rate the issue uses.
CONSOLIDATION_RATE=${CONSOLIDATION_RATE:-0.125}
[ $# -ge 1 ] || { sed -n '2,8p' "$0"; exit 2; }
mkdir -p "$OUT"
# A run that stops short of 10 % gets its own folder: it is not a piece of the 10 % run.
suffix=""
awk -v m="$MAX_STRAIN" 'BEGIN { exit !(m < 0.10) }' && suffix="_to$MAX_STRAIN"
dir_of() { echo "$OUT/n${PARTICLES}_seed${SEED}_r$1$suffix"; }

if [ -z "${REPORT_ONLY:-}" ]; then
    pids=()
    for rate in "$@"; do
        d=$(dir_of "$rate")
        if ls "$d"/checkpoints/checkpoint_*.bin >/dev/null 2>&1 && [ ! -s "$d/summary.json" ]; then
            echo "== resuming $d"
            ( /usr/bin/time -f "process wall %e s, max RSS %M kB" "$BIN/biaxial" --resume "$d" --threads "$THREADS" \
                  >>"$d.log" 2>&1 ) &
        elif [ ! -s "$d/summary.json" ]; then
            echo "== starting $d (log $d.log)"
            ( /usr/bin/time -f "process wall %e s, max RSS %M kB" "$BIN/biaxial" --particles "$PARTICLES" --seed "$SEED" \
                  --temperature 274 --water-pressure 1e7 --confining 1e6 --strain-rate "$rate" \
                  --max-strain "$MAX_STRAIN" --consolidation-rate "$CONSOLIDATION_RATE" \
                  --checkpoint-every "$CHECKPOINT" --threads "$THREADS" --out "$d" \
                  >"$d.log" 2>&1 ) &
        else
            echo "== $d is complete"
            continue
        fi
        pids+=($!)
    done
    status=0
    for p in "${pids[@]}"; do wait "$p" || status=1; done
    [ "$status" = 0 ] || echo "full_size_run: a run failed; see its log" >&2
fi

echo
q_label="q10 kPa"
[ -n "$suffix" ] && q_label="q end kPa"  # runs that stop short of 10 %: q at their last strain
printf '%9s %9s %9s %10s %10s %10s %9s %10s %8s %9s %8s\n' rate steps "consol." "before (s)" "shear (s)" "total (s)" "steps/s" "peak kPa" "at %" "$q_label" broken
for rate in "$@"; do
    d=$(dir_of "$rate")
    [ -s "$d/summary.json" ] || { printf '%9s   (not finished)\n' "$rate"; continue; }
    /usr/bin/python3 - "$d" "$rate" <<'EOF'
import csv, json, sys
d, rate = sys.argv[1], sys.argv[2]
s = json.load(open(f"{d}/summary.json"))
t = list(csv.DictReader(open(f"{d}/timing.csv")))
h = list(csv.DictReader(open(f"{d}/history.csv")))
before = float(t[0]["wall_seconds"])
# A resumed run restarts its clock: sum the pieces where the wall time drops.
total, last = 0.0, 0.0
for row in t:
    w = float(row["wall_seconds"])
    if w < last:
        total += last
    last = w
total += last
shear_steps = int(t[-1]["step"]) - int(t[0]["step"])
q10 = min(h, key=lambda r: abs(float(r["eps_a"]) - 0.10))
broken = s["bonds_initial"] - s["bonds_intact_end"]
print(f"{rate:>9} {s['steps']:>9} {s['consolidation_steps']:>9} {before:>10.0f} {total - before:>10.0f} {total:>10.0f} "
      f"{shear_steps / (total - before):>9.0f} {s['peak_q'] / 1e3:>10.1f} {100 * s['eps_a_at_peak']:>8.2f} "
      f"{float(q10['q']) / 1e3:>9.1f} {broken:>8}")
EOF
done
echo
set -- $(printf '%s\n' "$@" | sort -g -r)
while [ $# -ge 2 ]; do
    a=$(dir_of "$1") b=$(dir_of "$2")
    if [ -s "$a/summary.json" ] && [ -s "$b/summary.json" ]; then
        /usr/bin/python3 - "$a" "$b" "$1" "$2" "$MAX_STRAIN" <<'EOF'
import json, sys
a, b = (json.load(open(f"{p}/summary.json")) for p in sys.argv[1:3])
dp = abs(a["peak_q"] - b["peak_q"]) / b["peak_q"]
if float(sys.argv[5]) < 0.10:
    # Stopped short of 10 %: there is no residual to compare, only the peak.
    verdict = "passes" if dp < 0.05 else "fails"
    print(f"halving {sys.argv[3]} -> {sys.argv[4]} 1/s (peak only: runs stop at {100*float(sys.argv[5]):.0f} %): "
          f"peak {a['peak_q']/1e3:.1f} -> {b['peak_q']/1e3:.1f} kPa ({100*dp:.1f} %): {verdict} on the peak (within 5 %)")
    sys.exit()
dr = abs(a["residual_q"] - b["residual_q"]) / b["residual_q"]
verdict = "passes" if dp < 0.05 and dr < 0.10 else "fails"
print(f"halving {sys.argv[3]} -> {sys.argv[4]} 1/s: peak {a['peak_q']/1e3:.1f} -> {b['peak_q']/1e3:.1f} kPa ({100*dp:.1f} %), "
      f"residual {a['residual_q']/1e3:.1f} -> {b['residual_q']/1e3:.1f} kPa ({100*dr:.1f} %): {verdict} "
      f"(peak within 5 %, residual within 10 %)")
EOF
    fi
    shift
done
