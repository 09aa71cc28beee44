#!/usr/bin/env bash
# The study workflow's tiny sweep (workflows/study/tiny.yaml) end to end: nine biaxial jobs, one
# refused on purpose (T = 400 K), their shear bands, three envelopes (one on a second seed) and the
# report. Checks that the
# failure is reported with its log while every other job finishes. With --slurm the jobs go through a
# single-node Slurm started for the test (scripts/slurm/) and stopped at the end, also on failure.
#
# Usage: tests/scripts/study_sweep.sh [--slurm] BIN_DIR WORK_DIR
set -uo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
slurm=0
[[ ${1:-} == --slurm ]] && { slurm=1; shift; }
[[ $# == 2 ]] || { sed -n '2,7p' "$0"; exit 2; }
bin=$(realpath "$1")
source "$root/tests/scripts/checks.sh"
fresh_work_dir study_sweep "$2"
out=$work/out
mode=$( ((slurm)) && echo slurm || echo local)

bash "$root/scripts/install_dependencies.sh" snakemake python3-matplotlib || exit 1
cluster=$work/slurm
if ((slurm)); then
  # Snakemake 7 polls cluster jobs every 10 s, every second when CI=true (its only use of CI).
  export CI=true
  trap 'bash "$root/scripts/slurm/stop.sh" "$cluster" >/dev/null 2>&1' EXIT
  bash "$root/scripts/slurm/start_single_node.sh" "$cluster" || exit 1
  source "$cluster/env.sh"
fi

t0=$(date +%s)
study_args=(--bin "$bin" --out "$out" --jobs 2)
((slurm)) && study_args=(--slurm "${study_args[@]}")
bash "$root/scripts/study.sh" "${study_args[@]}" "$root/workflows/study/tiny.yaml" >"$work/study.log" 2>&1
rc=$?
seconds=$(($(date +%s) - t0))
echo "tiny sweep ($mode): exit code $rc after $seconds s; output in $work/study.log"
tail -n 12 "$work/study.log"

bad=n250-seed1-rate0.0625-calibrated/T400K-w10MPa/sigma3_1000kPa
bad_log=$out/logs/biaxial/$bad.log
count() { find "$out/runs" -name "$1" 2>/dev/null | wc -l; }
check "snakemake reports the failure (exit code $rc)" test "$rc" -ne 0
check "every valid biaxial run finished ($(count summary.json) of 8)" test "$(count summary.json)" -eq 8
check "every finished run was analysed ($(count bands.json) bands.json)" test "$(count bands.json)" -eq 8
check "the three envelopes were fitted ($(count envelope.json))" test "$(count envelope.json)" -eq 3
check "exactly the deliberate job failed (failed.txt: $(wc -l <"$out/failed.txt" 2>/dev/null) line)" \
  test "$(cat "$out/failed.txt" 2>/dev/null)" == "$(printf 'biaxial\t%s\t%s' "$bad" "$bad_log")"
check "its log names the refused value" grep -q "invalid temperature T: 400" "$bad_log"
# The report gives paths inside the repository relative to it.
check "the report lists the failed job with its log" grep -qF "logs/biaxial/$bad.log\` | biaxial: invalid temperature" "$out/report.md"
check "the report has its seven figures" test "$(ls "$out"/report/*.png 2>/dev/null | wc -l)" -eq 7
check "the report shows the seed scatter of 274 K / 10 MPa" grep -q "^| 274 K, 10 MPa[^|]* | 1, 2 |" "$out/report.md"
check "the report shows the band case" grep -q "^### The band cases (250 discs)" "$out/report.md"
check "the report is marked incomplete" test ! -e "$out/report.complete"
check "study.sh names the failed job and its log" grep -qF "$bad_log" "$work/study.log"

if ((slurm)); then
  jobs=$(scontrol -o show job 2>/dev/null)
  done_jobs=$(grep -c "JobState=COMPLETED" <<<"$jobs")
  failed_jobs=$(grep "JobState=FAILED" <<<"$jobs")
  check "at least four Slurm jobs completed ($done_jobs)" test "$done_jobs" -ge 4
  check "exactly one Slurm job failed, a biaxial one" test "$(grep -c . <<<"$failed_jobs")" -eq 1 -a \
    "$(grep -c "JobName=mhbs-biaxial" <<<"$failed_jobs")" -eq 1
  pids=$(cat "$cluster"/*.pid 2>/dev/null)
  bash "$root/scripts/slurm/stop.sh" "$cluster"
  trap - EXIT
  gone() {
    local p
    for p in $pids; do
      [[ -e /proc/$p && $(cut -d' ' -f3 "/proc/$p/stat" 2>/dev/null) != Z ]] && return 1
    done
    ! sinfo -h >/dev/null 2>&1
  }
  check "the daemons are stopped (pids $(echo $pids))" gone
else
  check "at least four biaxial jobs ran ($(find "$out/logs/biaxial" -name '*.log' | wc -l) logs)" \
    test "$(find "$out/logs/biaxial" -name '*.log' | wc -l)" -ge 4
fi
check "the sweep took under 3 minutes ($seconds s)" test "$seconds" -lt 180
echo "study sweep ($mode): $passed passed, $failed failed"
((failed == 0))
