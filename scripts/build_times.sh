#!/usr/bin/env bash
# Where the build's time goes: configures a fresh build directory whose compiler launcher records
# each translation unit's wall time, builds the quick tier's targets (no benchmarks) with one job
# so that the times add up to the build's, and prints the slowest units and the total.
#   scripts/build_times.sh [build-dir] [top-N]     (default /tmp/mhbs-build-times, 15)
# Output: build-dir/tu_times.csv (seconds,object) and the table. One job: run it on a quiet
# machine, or read the ranking rather than the seconds.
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
# compiler launcher: run the compiler, append "seconds,object" for the unit it made.
start=$(date +%s.%N)
"$@"
rc=$?
end=$(date +%s.%N)
obj=""
prev=""
for a in "$@"; do [[ $prev == -o ]] && obj=$a; prev=$a; done
[[ -n $obj ]] && echo "$(awk -v a="$start" -v b="$end" 'BEGIN { printf "%.2f", b - a }'),$obj" >>"$TU_TIMES"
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
echo "| seconds | share | translation unit |"
echo "|---|---|---|"
head -n "$top" "$TU_TIMES" | awk -F, -v s="$sum" '{ o = $2; sub(/.*CMakeFiles\//, "", o); printf "| %.1f | %.1f %% | %s |\n", $1, 100 * $1 / s, o }'
echo
echo "$units units, $sum s compiling and $wall s wall with one job (links and CMake included), $build/tu_times.csv"
