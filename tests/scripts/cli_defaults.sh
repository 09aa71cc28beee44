#!/usr/bin/env bash
# biaxial's command line: defaults adapt to explicit values, explicit conflicts and oversubscribing
# thread counts are refused (exit 2, the option named) before any work.
# Usage: cli_defaults.sh path/to/biaxial work-dir
set -uo pipefail
biaxial=$1
dir=$2
rm -rf "$dir"
mkdir -p "$dir"
fail() { echo "FAIL: $*"; exit 1; }
expect_refused() {  # expect_refused NAME-IN-MESSAGE args...
  local name=$1
  shift
  "$biaxial" "$@" --out "$dir/refused" >"$dir/out.txt" 2>&1
  local rc=$?
  ((rc == 2)) || fail "'$*' exited with $rc, expected 2: $(cat "$dir/out.txt")"
  grep -q -- "$name" "$dir/out.txt" || fail "'$*' did not name $name: $(cat "$dir/out.txt")"
  [[ ! -e $dir/refused ]] || fail "'$*' wrote $dir/refused although it was refused"
}
cores=$(nproc)
expect_refused "--threads" --threads 999
expect_refused "--threads" --threads $((cores + 1))
expect_refused "--threads" --threads -1
expect_refused "--frame-strain" --max-strain 0.001 --frame-strain 0.005
expect_refused "sample_strain" --max-strain 0.001 --sample-strain 0.002
# The equilibrium driver's knobs: each refused out of its range, and without the driver.
expect_refused "equilibrium.tolerance" --loading equilibrium --tolerance 0
expect_refused "equilibrium.tolerance" --loading equilibrium --tolerance 0.5
expect_refused "equilibrium.side_tolerance" --loading equilibrium --side-tolerance -1
expect_refused "equilibrium.increment" --loading equilibrium --strain-increment 2e-4
expect_refused "equilibrium.platen_rate" --loading equilibrium --platen-rate 0
expect_refused "equilibrium.max_relax_steps" --loading equilibrium --max-relax-steps 0
expect_refused "--tolerance needs --loading equilibrium" --tolerance 1e-4
expect_refused "equilibrium.quiet_share" --loading equilibrium --quiet-share 1
expect_refused "--quiet-share needs --loading equilibrium" --quiet-share 1e-3
expect_refused "--loading" --loading slow
expect_refused "--check-convergence" --check-convergence tolerance
expect_refused "--check-convergence" --loading equilibrium --check-convergence rate
expect_refused "--check-rate" --loading equilibrium --check-rate
# --max-strain alone: frame and sample intervals and the start ramp shrink to fit.
OMP_NUM_THREADS=1 "$biaxial" --particles 60 --strain-rate 2 --max-strain 0.0005 --threads 1 --quiet \
  --out "$dir/short" >"$dir/short.txt" 2>&1 || fail "--max-strain 0.0005 alone was refused: $(cat "$dir/short.txt")"
[[ -s $dir/short/summary.json ]] || fail "the short run wrote no summary.json"
rows=$(($(wc -l <"$dir/short/history.csv") - 1))
((rows >= 10)) || fail "the short run has $rows history rows, expected at least 10"
# --preset reference is the converged run of docs/speed-accuracy.md: the driver, tolerances halved;
# an option given explicitly wins over the preset's.
expect_refused "--preset" --preset bogus
OMP_NUM_THREADS=1 "$biaxial" --preset reference --particles 60 --max-strain 0.0005 --side-tolerance 4e-3 --threads 1 \
  --quiet --out "$dir/reference" >"$dir/reference.txt" 2>&1 || fail "--preset reference was refused: $(cat "$dir/reference.txt")"
tr -d ' \n' <"$dir/reference/summary.json" >"$dir/reference.json"
for want in '"loading":"equilibrium"' '"tolerance":5.0000000000000002e-05' '"side_tolerance":0.0040000000000000001' '"particles":60'; do
  grep -q -- "$want" "$dir/reference.json" || fail "--preset reference: summary.json has no $want"
done
# --preset full-size is the full-size test of docs/biaxial.md: small affine increments; with a short
# --max-strain its largest increment shrinks with the sampling (a tenth of the run), not refused.
OMP_NUM_THREADS=1 "$biaxial" --preset full-size --particles 60 --max-strain 0.0005 --threads 1 \
  --quiet --out "$dir/full_size" >"$dir/full_size.txt" 2>&1 || fail "--preset full-size was refused: $(cat "$dir/full_size.txt")"
tr -d ' \n' <"$dir/full_size/summary.json" >"$dir/full_size.json"
for want in '"loading":"equilibrium"' '"move":"affine"' '"strain_increment":2.5000000000000001e-05' \
  '"max_increment":5.0000000000000002e-05' '"particles":60'; do
  grep -q -- "$want" "$dir/full_size.json" || fail "--preset full-size: summary.json has no $want"
done
# Long enough (0.4 %) for the preset's own largest increment and sampling, 2e-4, to stand unshrunk.
OMP_NUM_THREADS=1 "$biaxial" --preset full-size --particles 60 --max-strain 0.004 --frame-strain 0 --threads 1 \
  --quiet --out "$dir/full_size_own" >"$dir/full_size_own.txt" 2>&1 || fail "--preset full-size to 0.4 % was refused"
tr -d ' \n' <"$dir/full_size_own/summary.json" | grep -q '"max_increment":0.00020000000000000001' ||
  fail "--preset full-size: its largest increment is not 2e-4"
second_row=$(sed -n 3p "$dir/full_size_own/history.csv" | cut -d, -f3)
[[ $second_row == 0.00020000000* || $second_row == 0.00019999999* ]] || fail "--preset full-size: rows not every 2e-4 ($second_row)"
# --help-markdown (the table docs/biaxial.md embeds) lists every option --help lists, and runs nothing.
n_help=$("$biaxial" --help | grep -c '^  --')
n_md=$("$biaxial" --help-markdown --out "$dir/help_md" | grep -c '^| `--')
((n_help > 40 && n_md == n_help)) || fail "--help lists $n_help options, --help-markdown $n_md"
[[ ! -e $dir/help_md ]] || fail "--help-markdown ran a test"
echo "refusals named their options; --max-strain 0.0005 alone ran with $rows rows; $n_md options in both helps"
