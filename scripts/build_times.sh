#!/usr/bin/env bash
# Where the build's time goes: configures a fresh build directory whose compiler launcher records
# each translation unit's CPU time (user + system of the compiler) and wall time, builds the quick
# tier's targets (no benchmarks) with one job so that the times add up to the build's, and prints
# the slowest units and the totals.
#   scripts/build_times.sh [build-dir] [top-N]     (default /tmp/mhbs-build-times, 15)
# Output: build-dir/tu_times.csv (cpu_seconds,wall_seconds,object), ranked by CPU time, and the
# table. CPU time is what to compare on a busy machine: wall time there grows with the load.
set -euo pipefail
source "$(dirname "$0")/../benchmarks/common/script_help.sh" "$@"
root=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-/tmp/mhbs-build-times}
top=${2:-15}
rm -rf "$build"
mkdir -p "$build"
launcher=$build/time_tu.sh
cat >"$launcher" <<'LAUNCH'
#!/usr/bin/env bash
# compiler launcher: run the compiler, append "cpu_seconds,wall_seconds,object" for the unit it made.
start=$(date +%s.%N)
"$@"
rc=$?
end=$(date +%s.%N)
# `times`, second line: user and system time of this shell's children (the compiler), as 1m2.345s;
# written to a file, since in a pipe or $(...) it would run in a subshell that has no children yet.
times >"$TU_TIMES.$$"
cpu=$(tail -n 1 "$TU_TIMES.$$" | awk '{ s = 0; for (i = 1; i <= 2; ++i) { split($i, p, /[ms]/); s += 60 * p[1] + p[2] }; printf "%.2f", s }')
rm -f "$TU_TIMES.$$"
obj=""
prev=""
for a in "$@"; do [[ $prev == -o ]] && obj=$a; prev=$a; done
[[ -n $obj ]] && echo "$cpu,$(awk -v a="$start" -v b="$end" 'BEGIN { printf "%.2f", b - a }'),$obj" >>"$TU_TIMES"
exit $rc
LAUNCH
chmod +x "$launcher"
export TU_TIMES=$build/tu_times.csv
: >"$TU_TIMES"
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release -DMHBS_BUILD_BENCHMARKS=OFF \
  -DCMAKE_CXX_COMPILER_LAUNCHER="$launcher" >/dev/null
start=$SECONDS
cmake --build "$build" -j1 >"$build/build.log" 2>&1 || { tail -20 "$build/build.log"; exit 1; }
wall=$((SECONDS - start))
sort -t, -k1,1 -g -r "$TU_TIMES" >"$TU_TIMES.sorted" && mv "$TU_TIMES.sorted" "$TU_TIMES"
units=$(wc -l <"$TU_TIMES")
sum=$(awk -F, '{ s += $1 } END { printf "%.0f", s }' "$TU_TIMES")
sum_wall=$(awk -F, '{ s += $2 } END { printf "%.0f", s }' "$TU_TIMES")
echo "| CPU s | share | wall s | translation unit |"
echo "|---|---|---|---|"
head -n "$top" "$TU_TIMES" | awk -F, -v s="$sum" '{ o = $3; sub(/.*CMakeFiles\//, "", o); printf "| %.1f | %.1f %% | %.1f | %s |\n", $1, 100 * $1 / s, $2, o }'
echo
echo "$units units, $sum CPU s ($sum_wall s wall) compiling; $wall s wall with one job (links and CMake included), $build/tu_times.csv"
