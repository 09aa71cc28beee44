#!/usr/bin/env bash
# A fresh results folder and the tracked kept results of the tiny sweep (tests/study/kept_tiny, made by
# `scripts/study.sh --set keep=... workflows/study/tiny.yaml`): the study restores every kept job and
# writes its report without running any program. The programs given are stand-ins that fail if
# called (mh_properties, which the report asks for the equilibrium line, is the real one); the one job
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
# The section-10 table reads the band case's softening off its kept summary: 1 - residual / peak q.
soft=$(python3 - "$kept/runs/n250-seed1-rate0.0625-calibrated/T274K-w10MPa/sigma3_1000kPa/summary.json" <<'EOF'
import json, sys
s = json.load(open(sys.argv[1]))
print(f"{100 * (1 - s['residual_q'] / s['peak_q']):.0f} %")
EOF
)
check "the section-10 table gives the band case's softening from its kept summary ($soft)" \
  grep -qE "^\| a peak followed by strain softening \| [^|]* \| $soft \|" "$out/report.md"
check "the report has its seven figures, the band case's pictures among them" test "$(ls "$out"/report/*.png 2>/dev/null | wc -l)" -eq 7
check "the report lists the one failed job" grep -qF "T400K-w10MPa/sigma3_1000kPa.log" "$out/report.md"
echo "study from kept results: $passed passed, $failed failed"
((failed == 0))
