#!/usr/bin/env bash
# build/examples/calibration score on hand-made result folders: it finds every run below the folders
# given, reads the bands of localization/bands.json, fits the envelope of each condition and seed,
# and refuses what it cannot read by name.
# Usage: calibration_tool.sh path/to/calibration work-dir
set -uo pipefail
tool=$1
dir=$2
rm -rf "$dir"
mkdir -p "$dir"
fail() { echo "FAIL: $*"; exit 1; }

# run DIR T W S3 SEED PEAK_KPA RESIDUAL_KPA: rows at 0, 1, ..., 6 % of axial strain, q PEAK at 1 %
# and RESIDUAL from 2 % on (so the second half, 3-6 %, averages to RESIDUAL); 1,000 bonds, 100 broken
# by 1 % and 500 by 6 %, shear-tension 300 of them. States O, A (0.5 %), B (1 %).
run() {
  local d=$dir/$1
  mkdir -p "$d"
  {
    echo "step,time,eps_a,sigma_1,sigma_3,q,eps_v,bonds_intact"
    for k in 0 1 2 3 4 5 6; do
      local q intact
      case $k in 0) q=0 ;; 1) q=$6 ;; *) q=$7 ;; esac
      case $k in 0) intact=1000 ;; 1) intact=900 ;; *) intact=$((900 - 80 * (k - 1))) ;; esac
      echo "$k,$k,0.0$k,0,0,${q}000,0,$intact"
    done
  } >"$d/history.csv"
  cat >"$d/summary.json" <<JSON
{"peak_q": ${6}000, "eps_a_at_peak": 0.01, "residual_q": ${7}000, "residual_q_std": 0, "bonds_initial": 1000,
 "states": "OAB", "states_eps_a": [0, 0.005, 0.01], "final_eps_v": 0,
 "broken_tension": 0, "broken_compression": 100, "broken_shear_tension": 300, "broken_shear_compression": 100,
 "inputs": {"temperature": $2, "water_pressure": $3, "confining": $4, "seed": $5}}
JSON
}
# sigma_1 = s3 + q at 0.5 / 1 / 2 MPa: peaks 1500 / 2000 / 3000 kPa give s = 1250, 2000, 3500 and
# t = 750, 1000, 1500 kPa: t = 333.3 + s / 3 exactly, sin(phi) = 1/3 (phi 19.47 deg), c = 333.3 /
# cos(phi) = 353.6 kPa. Residuals 1000 / 2000 / 4000 kPa: s = 1000, 2000, 4000, t = 500, 1000, 2000:
# t = s / 2, phi_r 30 deg, c_r 0.
run a/T274/s500 274 1.0e7 5.0e5 1 1500 1000
run a/T274/s1000 274 1.0e7 1.0e6 1 2000 2000
run a/T274/s2000 274 1.0e7 2.0e6 1 3000 4000
mkdir -p "$dir/a/T274/s1000/localization"
echo '{"results": {"E": {"since_O": {"average": {"type": 2}}}}, "breakage_since_B_in_band": {"E": {"fraction_inside": 0.7}}}' \
  >"$dir/a/T274/s1000/localization/bands.json"

"$tool" score "$dir/a" >"$dir/score.md" 2>&1 || fail "score: $(cat "$dir/score.md")"
grep -q "^| a significant peak cohesion.* | 274 K / 10 MPa: 354 | not met (0 of 1) |" "$dir/score.md" ||
  fail "peak c 354 kPa is below 700 at 274 K / 10 MPa: $(cat "$dir/score.md")"
grep -q "^| a peak friction angle below the residual one .* | 274 K / 10 MPa: 19.5 / 30.0 | met (1 of 1) |" "$dir/score.md" ||
  fail "phi 19.5 against 30.0: $(cat "$dir/score.md")"
# The 1 MPa run is the single test: 100 of 1000 broken by A at 0.5 % (interpolated: 1 - 950/1000 =
# 0.05, not below 0.05), shear-tension-dominated with type 2, 70 % of the later breakage in its band.
grep -q "^| little bond breakage before initial yield (A) .* | not met (0 of 1) |" "$dir/score.md" || fail "A: $(cat "$dir/score.md")"
grep -q "^| the great majority of the later breakage in the band .* | 0.7 to 0.7 over 1 runs | met (1 of 1) |" "$dir/score.md" ||
  fail "band share: $(cat "$dir/score.md")"
grep -q "^| shear-tension-dominated specimens form band types 1 and 2.* | met (1 of 1) |" "$dir/score.md" ||
  fail "band type against mode: $(cat "$dir/score.md")"
"$tool" score --table envelopes "$dir/a" >"$dir/env.md" 2>&1 || fail "envelopes: $(cat "$dir/env.md")"
grep -q "^| 274 K / 10 MPa | 1 | 354 | 19.5 | 0 | 30.0 |" "$dir/env.md" || fail "envelope table: $(cat "$dir/env.md")"
# points: each run's peak at 1 % comes after its largest breakage rate (between 0 and 1 %, midpoint
# 0.5 %), so it is a later maximum; no bond broke before shear, 500 of 1000 by the end.
"$tool" score --table points "$dir/a" | grep -q "^| 274 K / 10 MPa | 1000 | 1 | 2000 | 1.00 | a later maximum | 2000 | 0.0 | 50 |" ||
  fail "points table: $("$tool" score --table points "$dir/a")"
# modes: the histories of a/ stop before the per-mode counts, so they give no row; c/ has them:
# (t, c, st, sc) 0 at 0 %, (0, 60, 20, 20) at the peak (1 %), then c + 8, st + 56, sc + 16 per %, so
# (0, 100, 300, 100) at 6 %: 100 of 1000 to the peak (10.0 %, mix 0 / 60 / 20 / 20), 400 after it
# (40.0 %: 0 / 40 / 280 / 80 of 400 = 0 / 10 / 70 / 20).
[[ $("$tool" score --table modes "$dir/a" | grep -c '^| 274') == 0 ]] || fail "modes without per-mode counts: $("$tool" score --table modes "$dir/a")"
run c/T274/s1000 274 1.0e7 1.0e6 1 2000 2000
{
  echo "step,time,eps_a,sigma_1,sigma_3,q,eps_v,bonds_intact,broken_tension,broken_compression,broken_shear_tension,broken_shear_compression,breakage_rate"
  echo "0,0,0.00,0,0,0,0,1000,0,0,0,0,0"
  for k in 1 2 3 4 5 6; do
    echo "$k,$k,0.0$k,0,0,2000000,0,$((900 - 80 * (k - 1))),0,$((60 + 8 * (k - 1))),$((20 + 56 * (k - 1))),$((20 + 16 * (k - 1))),0"
  done
} >"$dir/c/T274/s1000/history.csv"
"$tool" score --table modes "$dir/c" | grep -q "^| 274 K / 10 MPa | 1000 | 1 | 10.0 | 0 / 60 / 20 / 20 | 40.0 | 0 / 10 / 70 / 20 |" ||
  fail "modes table: $("$tool" score --table modes "$dir/c")"
# host: an unbonded run of the same seed and sigma_3' (q 500 kPa at 1 %, 800 from 2 % on): at a's
# 1 MPa peak (2000 kPa at 1 %) the host carries 500, the bonds 1500; residuals 2000 against 800.
run h/T274/s1000 274 1.0e7 1.0e6 1 500 800
sed -i 's/"seed": 1}/"seed": 1, "bonds": false}/' "$dir/h/T274/s1000/summary.json"
"$tool" score --table host --host "$dir/h" "$dir/a" | grep -q "^| 274 K / 10 MPa | 1000 | 1 | 2000 | 500 | 1500 | 2000 | 800 | 1200 |" ||
  fail "host table: $("$tool" score --table host --host "$dir/h" "$dir/a")"
"$tool" score --table host --host "$dir/a" "$dir/a" >"$dir/host_bonded.txt" 2>&1
(($? == 2)) && grep -q "holds bonded runs" "$dir/host_bonded.txt" || fail "a bonded --host was not refused: $(cat "$dir/host_bonded.txt")"
"$tool" score --table verdicts --label today "$dir/a" | grep -q "^| today | not met (0 of 1) | met (1 of 1) | met (1 of 1) |" ||
  fail "verdict row: $("$tool" score --table verdicts --label today "$dir/a")"

run b/T274/s1000 274 1.0e7 1.0e6 1 2000 2000
sed -i 's/"seed": 1}/"seed": 1, "phase": "signed"}/' "$dir/b/T274/s1000/summary.json"
# compare: one header (its rule line aside), one row per candidate (b holds one run, no envelope: its
# envelope rows are not measured).
"$tool" compare "today=$dir/a" "other=$dir/b" >"$dir/compare.md" 2>&1 || fail "compare: $(cat "$dir/compare.md")"
[[ $(grep -c '^| ' "$dir/compare.md") == 3 ]] && grep -q "^| candidate | a significant peak cohesion" "$dir/compare.md" &&
  grep -q "^| today | not met (0 of 1) |" "$dir/compare.md" && grep -q "^| other | not measured | not measured |" "$dir/compare.md" ||
  fail "compare table: $(cat "$dir/compare.md")"
"$tool" compare "$dir/a" >"$dir/compare_bad.txt" 2>&1
(($? == 2)) && grep -q "NAME=DIR" "$dir/compare_bad.txt" || fail "compare without a name was not refused: $(cat "$dir/compare_bad.txt")"

# Refusals, each with exit code 2 and the bad value named.
"$tool" "$dir/a" >"$dir/no_score.txt" 2>&1
(($? == 2)) && grep -q "'score'" "$dir/no_score.txt" || fail "a missing 'score' was not refused: $(cat "$dir/no_score.txt")"
"$tool" score "$dir/missing" >"$dir/missing.txt" 2>&1
(($? == 2)) && grep -q "missing" "$dir/missing.txt" || fail "a missing folder was not refused by name: $(cat "$dir/missing.txt")"
"$tool" score --table all "$dir/a" >"$dir/table.txt" 2>&1
(($? == 2)) && grep -q "got 'all'" "$dir/table.txt" || fail "--table all was not refused: $(cat "$dir/table.txt")"
"$tool" score "$dir/a" "$dir/b" >"$dir/mixed.txt" 2>&1
(($? == 2)) && grep -q "two candidates" "$dir/mixed.txt" && grep -q "phase signed" "$dir/mixed.txt" ||
  fail "runs of two candidates were not refused: $(cat "$dir/mixed.txt")"
mkdir -p "$dir/empty"
"$tool" score "$dir/empty" >"$dir/empty.txt" 2>&1
(($? == 2)) && grep -q "no summary.json" "$dir/empty.txt" || fail "a folder without runs was not refused: $(cat "$dir/empty.txt")"
echo "calibration_tool: all checks passed"
