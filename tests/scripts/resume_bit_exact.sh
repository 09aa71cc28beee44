#!/usr/bin/env bash
# Checkpoint and resume are bit-exact: a biaxial run killed with SIGKILL and resumed gives the same
# history.csv and particles_<S>.csv (cmp) as the same run uninterrupted, and summary.json differs
# only in wall-clock fields. Kill points: during consolidation, right after the first shear
# checkpoint, between the first two; resumed with 1 and 2 threads; each post-failure policy. Then: the
# newest checkpoint damaged (the older one is used, and said so), both damaged (refused, exit 2,
# nothing in the folder changed).
# Usage: resume_bit_exact.sh path/to/biaxial work-dir
set -uo pipefail
biaxial=$1
dir=$2
rm -rf "$dir"
mkdir -p "$dir"
fail() { echo "FAIL: $*"; exit 1; }
common=(--particles 200 --strain-rate 0.5 --max-strain 0.02 --sample-strain 1e-4 --checkpoint-every 0.004
        --checkpoint-steps 1000 --quiet)
loud=()  # the same options with progress, whose log names each checkpoint
for a in "${common[@]}"; do [[ $a != --quiet ]] && loud+=("$a"); done
without_clock() { grep -v -E '"(wall_seconds|steps_per_second|threads)"' "$1"; }  # threads: those of the piece that finished
same_results() {  # same_results REFERENCE RESUMED WHAT
  cmp "$1/history.csv" "$2/history.csv" || fail "$3: history.csv differs"
  local n=0
  for f in "$1"/particles_*.csv; do
    cmp "$f" "$2/$(basename "$f")" || fail "$3: $(basename "$f") differs"
    n=$((n + 1))
  done
  ((n >= 3)) || fail "$3: only $n particles files to compare"
  diff <(without_clock "$1/summary.json") <(without_clock "$2/summary.json") >/dev/null ||
    fail "$3: summary.json differs beyond wall-clock fields: $(diff <(without_clock "$1/summary.json") <(without_clock "$2/summary.json") | head -5)"
}
# kill_at RUN-DIR SEQUENCE EXTRA-SLEEP POLICY: starts the run, kills it with SIGKILL once checkpoint
# SEQUENCE exists (plus EXTRA-SLEEP seconds).
kill_at() {
  local run=$1 seq=$2 extra=$3 policy=$4
  OMP_NUM_THREADS=1 "$biaxial" "${common[@]}" --post-failure "$policy" --threads 1 --out "$run" >/dev/null 2>&1 &
  local pid=$!
  local file
  file=$(printf '%s/checkpoints/checkpoint_%06d.bin' "$run" "$seq")
  for _ in $(seq 1 3000); do
    [[ -e $file ]] && break
    kill -0 "$pid" 2>/dev/null || break
    sleep 0.005
  done
  [[ $extra != 0 ]] && sleep "$extra"
  kill -9 "$pid" 2>/dev/null || fail "the run ended before it could be killed at checkpoint $seq + ${extra} s"
  wait "$pid" 2>/dev/null
  [[ -e $file ]] || fail "checkpoint $seq never appeared"
}
cases=0
for policy in stiff_debris eq5a residual_caps; do
  ref=$dir/ref_$policy
  OMP_NUM_THREADS=1 "$biaxial" "${loud[@]}" --post-failure "$policy" --threads 1 --out "$ref" >"$ref.log" 2>&1 ||
    fail "reference run ($policy) failed"
  # Kill points by phase, from the reference run's log (the sequence numbers depend on how many
  # steps consolidation takes, which other compiler flags change): the third checkpoint (during
  # consolidation) and the first two checkpoints of shear.
  shear=$(awk '/^\[shear\] strain rate/ { s = 1 } s && /^\[checkpoint\]/ { sub(/.*checkpoint_0*/, ""); sub(/\.bin.*/, ""); print }' "$ref.log")
  first=$(echo "$shear" | sed -n 1p)
  second=$(echo "$shear" | sed -n 2p)
  [[ -n $first && -n $second && $first -gt 3 ]] || fail "reference log ($policy) has no consolidation and two shear checkpoints"
  threads=1
  for point in "3 0" "$first 0" "$second 0.05"; do
    read -r seq extra <<<"$point"
    run=$dir/kill_${policy}_$seq
    kill_at "$run" "$seq" "$extra" "$policy"
    rows_before=$(($(wc -l <"$run/history.csv")))
    OMP_NUM_THREADS=1 "$biaxial" --resume "$run" --threads "$threads" --quiet >"$run.log" 2>&1 ||
      fail "resume of $run failed: $(cat "$run.log")"
    grep -q "resuming from" "$run.log" || fail "resume did not say which checkpoint it used"
    same_results "$ref" "$run" "$policy killed at checkpoint $seq + $extra s ($rows_before rows), resumed with $threads threads"
    threads=$((3 - threads))
    cases=$((cases + 1))
  done
done
# The newest checkpoint damaged: the older one is used (kill points of the last policy's reference).
run=$dir/damaged
kill_at "$run" "$second" 0.05 residual_caps
newest=$(ls "$run"/checkpoints/checkpoint_*.bin | tail -1)
printf 'X' | dd of="$newest" bs=1 seek=200 conv=notrunc 2>/dev/null
OMP_NUM_THREADS=1 "$biaxial" --resume "$run" --quiet >"$run.log" 2>&1 || fail "resume past a damaged checkpoint failed: $(cat "$run.log")"
grep -q "skipped:.*checksum" "$run.log" || fail "the damaged checkpoint was not reported: $(cat "$run.log")"
same_results "$dir/ref_residual_caps" "$run" "resumed from the older checkpoint"
# Both damaged: refused, and the folder is left as it was.
run=$dir/refused
kill_at "$run" "$second" 0.05 residual_caps
for f in "$run"/checkpoints/checkpoint_*.bin; do truncate -s 100 "$f"; done
cp -r "$run" "$run.before"
OMP_NUM_THREADS=1 "$biaxial" --resume "$run" --quiet >"$run.log" 2>&1
rc=$?
((rc == 2)) || fail "resume with no usable checkpoint exited $rc, expected 2"
grep -q "no checkpoint in" "$run.log" || fail "the refusal does not say why: $(cat "$run.log")"
diff -r "$run" "$run.before" >/dev/null || fail "a refused resume changed the run folder"
echo "resume bit-exact in $cases kill cases (3 policies, 1 and 2 threads); damaged newest skipped; unusable refused"
