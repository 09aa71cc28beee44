#!/usr/bin/env bash
# A fresh results folder and the tracked kept results of the tiny sweep (tests/study/kept_tiny, made by
# `scripts/study.sh --set keep=... workflows/study/tiny.yaml`): the study restores every kept job and
# writes its report without running any program. The programs given are stand-ins that fail if
# called (mh_properties, which the report asks for the equilibrium line, and calibration, which scores the runs, are the real ones); the one job
# that was never kept, the deliberate T = 400 K failure, calls its stand-in and fails again.
#
# Usage: tests/scripts/study_from_kept.sh BIN_DIR WORK_DIR
set -uo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
[[ $# == 2 ]] || { sed -n '2,8p' "$0"; exit 2; }
bin=$(realpath "$1")
source "$root/tests/scripts/checks.sh"
fresh_work_dir study_from_kept "$2"
mkdir -p "$work/bin"
kept=$root/tests/study/kept_tiny

bash "$root/scripts/install_dependencies.sh" snakemake python3-matplotlib || exit 1
for p in biaxial localization envelope; do
  printf '#!/bin/sh\necho "study_from_kept: %s was run: $*" >&2\nexit 3\n' "$p" >"$work/bin/$p"
  chmod +x "$work/bin/$p"
done
ln -s "$bin/mh_properties" "$work/bin/mh_properties"
# The report scores the runs with the real calibration program (a reader of the kept files).
ln -s "$bin/calibration" "$work/bin/calibration"
# The kept folder is read only: a copy, so that nothing the study does can touch the tracked one.
cp -r "$kept" "$work/kept"
out=$work/out
bash "$root/scripts/study.sh" --bin "$work/bin" --out "$out" --set keep="$work/kept" --jobs 2 \
  "$root/workflows/study/tiny.yaml" >"$work/study.log" 2>&1
rc=$?
echo "study from kept results: exit code $rc; output in $work/study.log"

count() { find "$out/runs" -name "$1" 2>/dev/null | wc -l; }
ran=$(grep -rl "was run" "$out/logs" 2>/dev/null)
bad=$out/logs/biaxial/n250-seed1-rate0.0625-calibrated/T400K-w10MPa/sigma3_1000kPa.log
check "every kept run was restored ($(count summary.json) of 8 summaries)" test "$(count summary.json)" -eq 8
check "and its shear bands ($(count bands.json) of 8)" test "$(count bands.json)" -eq 8
check "and the three envelopes ($(count envelope.json) of 3)" test "$(count envelope.json)" -eq 3
check "no program ran but the never-kept failing job's (ran: ${ran:-none})" test "$ran" == "$bad"
check "the kept folder is unchanged" diff -r "$kept" "$work/kept"
# The report's envelope row carries the kept fit: c and phi of 274 K / 10 MPa, as the report rounds them.
row=$(python3 - "$kept/runs/n250-seed1-rate0.0625-calibrated/T274K-w10MPa/envelope.json" <<'EOF'
import json, sys
e = json.load(open(sys.argv[1]))
print(f"| 274 K, 10 MPa (n250-seed1-rate0.0625-calibrated) | 500, 1000 | {e['cohesion_peak'] / 1e3:.1f} | {e['phi_peak_deg']:.1f} |")
EOF
)
check "the report's envelope row is the kept fit ($row)" grep -qF "$row" "$out/report.md"
# The section-10 scorecard reads the softening of the bonded 1 MPa runs off their kept files:
# 1 - residual / peak q, the residual the mean q over the second half of the strain (spec section 9;
# the kept summaries predate it, so it comes from history.csv).
soft=$(python3 - "$kept/runs" <<'EOF'
import csv, glob, json, os, sys
vals = []
for f in glob.glob(os.path.join(sys.argv[1], "*", "*", "sigma3_1000kPa", "summary.json")):
    s = json.load(open(f))
    if not s["bonds_initial"]:
        continue
    rows = list(csv.DictReader(open(os.path.join(os.path.dirname(f), "history.csv"))))
    end = float(rows[-1]["eps_a"])
    q = [float(r["q"]) for r in rows if float(r["eps_a"]) + 1e-9 >= end / 2]
    vals.append(1 - sum(q) / len(q) / s["peak_q"])
print(f"{min(vals):.3g} to {max(vals):.3g} over {len(vals)} runs")
EOF
)
check "the section-10 scorecard gives the 1 MPa runs' softening from their kept files ($soft)" \
  grep -qE "^\| a peak followed by strain softening \| [^|]* \| $soft \|" "$out/report.md"
check "the report has its seven figures, the band case's pictures among them" test "$(ls "$out"/report/*.png 2>/dev/null | wc -l)" -eq 7
check "the report lists the one failed job" grep -qF "T400K-w10MPa/sigma3_1000kPa.log" "$out/report.md"
echo "study from kept results: $passed passed, $failed failed"
((failed == 0))
