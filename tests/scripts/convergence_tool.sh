#!/usr/bin/env bash
# build/examples/convergence on hand-made result folders whose changes are known: it applies the
# tolerances of protocol/rate_check.hpp (peak 5 %, residual 10 %, broken share 5 points), reads
# folders of runs still going (no summary.json), and sums a resumed run's timing pieces.
# Usage: convergence_tool.sh path/to/convergence work-dir
set -uo pipefail
conv=$1
dir=$2
rm -rf "$dir"
mkdir -p "$dir"
fail() { echo "FAIL: $*"; exit 1; }

# folder NAME PEAK_KPA RESIDUAL_KPA INTACT_AT_1 INTACT_AT_5: rows at 0, 1, ..., 6 % of axial
# strain, 1,000 bonds at O; q is PEAK at 1 % and RESIDUAL from 2 % on, so the residual (mean q over
# the second half of the range, rows at 3, 4, 5 and 6 %) is RESIDUAL. Intact bonds fall linearly from
# INTACT_AT_1 at 1 % to INTACT_AT_5 at 5 % and stay there.
folder() {
  local d=$dir/$1
  mkdir -p "$d"
  {
    echo "step,time,eps_a,sigma_1,sigma_3,q,eps_v,bonds_intact"
    for k in 0 1 2 3 4 5 6; do
      local q intact
      case $k in 0) q=0 ;; 1) q=$2 ;; *) q=$3 ;; esac
      if ((k == 0)); then intact=1000
      elif ((k >= 5)); then intact=$5
      else intact=$(( $4 + ($5 - $4) * (k - 1) / 4 )); fi
      echo "$((100 * k)),$k,0.0$k,0,0,${q}000,0,$intact"
    done
  } >"$d/history.csv"
}

# 1 and 2: peak 1000 -> 960 kPa is 4.17 % (passes), broken at 1 % 20 -> 24 % of the bonds is
# 4 points (passes), residual and broken at 5 % equal.
folder a 1000 500 800 600
folder b 960 500 760 600
"$conv" "$dir/a" "$dir/b" >"$dir/ab.txt" 2>&1 || fail "convergence a b: $(cat "$dir/ab.txt")"
grep -q "peak 4.2 %, residual 0.0 %, broken 4.0 / 0.0 points: passes" "$dir/ab.txt" || fail "a b: $(cat "$dir/ab.txt")"
grep -q "(unfinished)" "$dir/ab.txt" || fail "a folder without summary.json is not shown as unfinished: $(cat "$dir/ab.txt")"

# 3: peak 1000 -> 950 kPa is 5.26 %: fails.
folder c 950 500 800 600
"$conv" "$dir/a" "$dir/c" >"$dir/ac.txt" 2>&1 || fail "convergence a c: $(cat "$dir/ac.txt")"
grep -q "peak 5.3 %, .*: FAILS" "$dir/ac.txt" || fail "a c: $(cat "$dir/ac.txt")"

# 4: residual 500 -> 560 kPa is 10.7 % of 560: fails, the peak passing.
folder d 1000 560 800 600
"$conv" "$dir/a" "$dir/d" >"$dir/ad.txt" 2>&1 || fail "convergence a d: $(cat "$dir/ad.txt")"
grep -q "peak 0.0 %, residual 10.7 %, .*: FAILS" "$dir/ad.txt" || fail "a d: $(cat "$dir/ad.txt")"

# 5: broken at 5 % 40 -> 46 % of the bonds is 6 points: fails.
folder e 1000 500 800 540
"$conv" "$dir/a" "$dir/e" >"$dir/ae.txt" 2>&1 || fail "convergence a e: $(cat "$dir/ae.txt")"
grep -q "broken 0.0 / 6.0 points: FAILS" "$dir/ae.txt" || fail "a e: $(cat "$dir/ae.txt")"

# 6: a resumed run's clock restarts: pieces 10 -> 20 s and 5 -> 15 s are 35 s in all, 10 s of
# them before shear, 25 s of shear for 300 steps: 12 steps/s.
printf 'step,eps_a,wall_seconds\n100,0,10\n200,0.01,20\n300,0.02,5\n400,0.03,15\n' >"$dir/a/timing.csv"
"$conv" "$dir/a" "$dir/b" >"$dir/cost.txt" 2>&1 || fail "convergence cost: $(cat "$dir/cost.txt")"
grep -q "^| a | 10 | 25 | 300 | 12 |" "$dir/cost.txt" || fail "cost: $(cat "$dir/cost.txt")"

# 7: two specimens (--pairs) whose residuals swap: 600 against 500 kPa (+20 %), then 400 against
# 500 (-20 %); each pair fails alone, the means (500 and 500) do not move. Paired differences +100
# and -100 kPa: sd 141.4, standard error 100 kPa = 20 % of 500, so the check passes unresolved.
# Broken at 1 %: 20 -> 24 and 20 -> 22 % of the bonds: means 20 / 23 %, 3 points; differences -4 and
# -2 points: sd 1.414, standard error 1 point.
folder p1 1000 600 800 600
folder p1h 1000 500 760 600
folder p2 1000 400 800 600
folder p2h 1000 500 780 600
"$conv" --pairs --table seeds "$dir/p1" "$dir/p1h" "$dir/p2" "$dir/p2h" >"$dir/seeds.txt" 2>&1 || fail "convergence --pairs: $(cat "$dir/seeds.txt")"
grep -q "^| residual q (kPa) | 500 | 500 | 0.0 % | 20.0 % | +20.0, -20.0 % | 10 % | passes, unresolved |" "$dir/seeds.txt" ||
  fail "--pairs residual: $(cat "$dir/seeds.txt")"
grep -q "^| broken at 1 % (share of the bonds) | 20.0 % | 23.0 % | 3.0 points | 1.0 points | -4.0, -2.0 points | 5 points | passes |" "$dir/seeds.txt" ||
  fail "--pairs broken share: $(cat "$dir/seeds.txt")"
"$conv" --pairs "$dir/p1" "$dir/p1h" "$dir/p2" "$dir/p2h" >"$dir/pairs.txt" 2>&1 || fail "convergence --pairs: $(cat "$dir/pairs.txt")"
grep -q "residual 20.0 %, .*: FAILS" "$dir/pairs.txt" || fail "--pairs does not show each pair failing alone: $(cat "$dir/pairs.txt")"
# A mean change over the limit with more noise than the limit: FAILS, unresolved. Residuals 720 /
# 500 and 400 / 500: means 560 / 500, 12 %; differences +220 and -100: sd 226.3, standard error 160
# kPa = 32 % of 500.
folder p3 1000 720 800 600
"$conv" --pairs --table seeds "$dir/p3" "$dir/p1h" "$dir/p2" "$dir/p2h" >"$dir/seeds2.txt" 2>&1 || fail "convergence --pairs: $(cat "$dir/seeds2.txt")"
grep -q "^| residual q (kPa) | 560 | 500 | 12.0 % | 32.0 % | +44.0, -20.0 % | 10 % | FAILS, unresolved |" "$dir/seeds2.txt" ||
  fail "--pairs failing unresolved residual: $(cat "$dir/seeds2.txt")"
"$conv" --pairs "$dir/p1" "$dir/p1h" "$dir/p2" >"$dir/odd.txt" 2>&1
(($? == 2)) && grep -q "got 3 folders" "$dir/odd.txt" || fail "an odd number of folders under --pairs was not refused: $(cat "$dir/odd.txt")"

# 8: the residual is the mean q over the second half of the range (spec section 9). w is a with q
# 1000 kPa at 2 % and 3 %. Over the 6 % of both, the window is 3-6 % (rows 3, 4, 5, 6): w's residual
# is (1000 + 3 x 500) / 4 = 625 kPa, 25 % over a's 500. Cut at 4 % by a shorter run x (rows to 4 %),
# the window is 2-4 % (rows 2, 3, 4): w's is (2 x 1000 + 500) / 3 = 833.3 kPa against x's 500: but
# neither reached 5 %, so no residual is judged ("-").
folder w 1000 500 800 600
sed -i 's/^\(200,2,0.02,0,0,\)500000,/\11000000,/; s/^\(300,3,0.03,0,0,\)500000,/\11000000,/' "$dir/w/history.csv"
"$conv" "$dir/a" "$dir/w" >"$dir/w2.txt" 2>&1 || fail "convergence a w: $(cat "$dir/w2.txt")"
grep -q "residual 20.0 %" "$dir/w2.txt" || fail "a w over the second half (500 against 625: 20 % of 625): $(cat "$dir/w2.txt")"
grep -q "^| w | 6.00 % (unfinished) | 1000 at 1.00 % | 625 |" "$dir/w2.txt" || fail "w's own residual: $(cat "$dir/w2.txt")"
folder x 1000 500 800 600
sed -i '/^[56]00,/d' "$dir/x/history.csv"
"$conv" "$dir/w" "$dir/x" >"$dir/wx.txt" 2>&1 || fail "convergence w x: $(cat "$dir/wx.txt")"
grep -q "to 4 %: peak 0.0 %, residual - %" "$dir/wx.txt" || fail "a residual judged before 5 %: $(cat "$dir/wx.txt")"
"$conv" --table none "$dir/a" "$dir/w" >"$dir/none.txt" 2>&1
(($? == 2)) && grep -q "got 'none'" "$dir/none.txt" || fail "--table none was not refused: $(cat "$dir/none.txt")"

# 9: the limits as scripts read them, and refusals.
[[ $("$conv" --tolerances) == "peak 0.05 residual 0.1 broken_share 0.05" ]] || fail "--tolerances: $("$conv" --tolerances)"
"$conv" "$dir/a" >"$dir/one.txt" 2>&1
(($? == 2)) || fail "one folder was not refused with exit code 2"
"$conv" "$dir/a" "$dir/missing" >"$dir/missing.txt" 2>&1
(($? != 0)) && grep -q "missing" "$dir/missing.txt" || fail "a missing folder was not refused by name: $(cat "$dir/missing.txt")"
echo "convergence_tool: all checks passed"
