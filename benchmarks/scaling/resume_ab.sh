#!/usr/bin/env bash
# A/B of two biaxial programs on the same sheared specimen: both resume copies of one run folder's
# last checkpoint for SECS seconds, and the speed is read from that copy's timing.csv (steps per
# second from the first to the last row written after the resume, so the checkpoint load does not
# count). Then the history rows the two copies share are compared (step to broken bonds).
#
#   OLD=build-old/examples/biaxial NEW=build/examples/biaxial \
#     bash benchmarks/scaling/resume_ab.sh results/full_size/n24000_seed1_r0.0625_to0.02
#
# Knobs (environment): SECS (150), THREADS (1), MODE (side: both at once; seq: one after the other),
# WORK (a scratch folder, /tmp/resume_ab). The run folder itself is only read.
set -euo pipefail
source "$(dirname "$0")/../common/script_help.sh" "$@"
[ $# -eq 1 ] || { sed -n '2,11p' "$0"; exit 2; }
src=$1
OLD=${OLD:?OLD=path of the first biaxial program}
NEW=${NEW:?NEW=path of the second biaxial program}
SECS=${SECS:-150}
THREADS=${THREADS:-1}
MODE=${MODE:-side}
WORK=${WORK:-/tmp/resume_ab}
ls "$src"/checkpoints/checkpoint_*.bin >/dev/null 2>&1 || { echo "resume_ab: no checkpoint in $src/checkpoints" >&2; exit 2; }
mkdir -p "$WORK"
echo "load before: $(cut -d' ' -f1-3 /proc/loadavg)"

run() {  # name program
    local d=$WORK/$1
    rm -rf "$d"
    cp -r "$src" "$d"
    rm -f "$d/summary.json"
    # timeout's INT ends the run like Ctrl-C: the rows written so far stay.
    timeout -s INT "$SECS" "$2" --resume "$d" --threads "$THREADS" >"$d.log" 2>&1 || true
}
if [ "$MODE" = side ]; then
    run old "$OLD" &
    run new "$NEW" &
    wait
else
    run old "$OLD"
    run new "$NEW"
fi
echo "load after: $(cut -d' ' -f1-3 /proc/loadavg)"

/usr/bin/python3 - "$WORK/old" "$WORK/new" "$THREADS" "$MODE" <<'EOF'
import csv, sys
old, new, threads, mode = sys.argv[1:5]

def resumed_rows(folder):
    # The copy's timing.csv restarts its clock at the resume: its rows after the drop are this run's.
    rows = list(csv.DictReader(open(f"{folder}/timing.csv")))
    start = max((k for k in range(1, len(rows)) if float(rows[k]["wall_seconds"]) < float(rows[k - 1]["wall_seconds"])),
                default=None)
    if start is None or len(rows) - start < 2:
        sys.exit(f"resume_ab: {folder} wrote fewer than two timing rows after the resume; raise SECS")
    return rows[start:]

speeds = {}
for name, folder in (("old", old), ("new", new)):
    t = resumed_rows(folder)
    steps = int(t[-1]["step"]) - int(t[0]["step"])
    wall = float(t[-1]["wall_seconds"]) - float(t[0]["wall_seconds"])
    speeds[name] = steps / wall
    print(f"{name}: {steps} steps in {wall:.1f} s ({threads} thread(s), {mode}): {steps / wall:.1f} steps/s, "
          f"up to eps_a {100 * float(t[-1]['eps_a']):.3f} %")
print(f"new / old: {speeds['new'] / speeds['old']:.3f}")

def history(folder):
    return [",".join(line.rstrip("\n").split(",")[:12]) for line in open(f"{folder}/history.csv")]

a, b = history(old), history(new)
n = min(len(a), len(b))
same = a[:n] == b[:n]
print(f"history rows: {n} shared, {'identical' if same else 'DIFFERENT'} (columns step to broken bonds)")
sys.exit(0 if same else 1)
EOF
