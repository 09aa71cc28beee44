#!/usr/bin/env bash
# The test suite under the sanitizers, as CI runs it after the normal suite:
#  1. AddressSanitizer + UndefinedBehaviorSanitizer (GCC, -O1): every test but the compile-fail and
#     consumer ones (they build other targets, not run code), those labelled `slow` (full-size
#     generation, the resume test; their code paths run in the fast tests too) and the
#     study workflow's sweep (Snakemake driving the same programs the script tests run);
#  2. ThreadSanitizer (clang with LLVM's OpenMP and its Archer tool, which tells TSan about OpenMP's
#     barriers and reductions): the threaded tests, every loop on 2 and 4 threads. Debian's libomp
#     is not instrumented, so its own locks are ignored (ignore_noninstrumented_modules); a canary
#     checks first that a real race is still reported and a reduction is not.
# Usage: scripts/sanitize.sh [asan-build-dir] [tsan-build-dir]   (defaults build-asan, build-tsan)
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install_dependencies.sh clang libomp-14-dev libclang-rt-14-dev
asan=${1:-build-asan}
tsan=${2:-build-tsan}
jobs=$(nproc)

echo "== AddressSanitizer + UndefinedBehaviorSanitizer"
cmake -S . -B "$asan" -DCMAKE_BUILD_TYPE=Debug -DMHBS_BUILD_BENCHMARKS=OFF \
  -DCMAKE_CXX_FLAGS="-O1 -g1 -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer" \
  -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" >/dev/null
cmake --build "$asan" -j"$jobs"
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  ctest --test-dir "$asan" -j"$jobs" --output-on-failure -LE 'compile_fail|slow|study' -E '^consumer\.'

echo "== ThreadSanitizer"
omp_lib=/usr/lib/llvm-14/lib
tsan_flags="-O1 -g1 -fsanitize=thread"
export OMP_TOOL_LIBRARIES="$omp_lib/libarcher.so"
export TSAN_OPTIONS="halt_on_error=1:second_deadlock_stack=1:ignore_noninstrumented_modules=1"
mkdir -p "$tsan"
clang++ $tsan_flags -fopenmp=libomp scripts/tsan_canary.cpp -o "$tsan/tsan_canary" -L"$omp_lib" -Wl,-rpath,"$omp_lib"
"$tsan/tsan_canary" >/dev/null || { echo "sanitize: TSan flagged an OpenMP reduction (false positive)"; exit 1; }
if "$tsan/tsan_canary" race >/dev/null 2>"$tsan/canary.log"; then
  echo "sanitize: TSan did not report the canary's race: the threaded tests would prove nothing"; exit 1
fi
grep -q "WARNING: ThreadSanitizer: data race" "$tsan/canary.log"
echo "canary: the race is reported, the reduction is not"
cmake -S . -B "$tsan" -DCMAKE_BUILD_TYPE=Debug -DMHBS_BUILD_BENCHMARKS=OFF -DMHBS_BUILD_EXAMPLES=OFF \
  -DCMAKE_CXX_COMPILER=clang++ -DOpenMP_CXX_FLAGS="-fopenmp=libomp" -DOpenMP_CXX_LIB_NAMES=omp \
  -DOpenMP_omp_LIBRARY="$omp_lib/libomp.so" \
  -DCMAKE_CXX_FLAGS="$tsan_flags" -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=thread -Wl,-rpath,$omp_lib" >/dev/null
cmake --build "$tsan" -j"$jobs" --target test_engine test_bond test_protocol
"$tsan/tests/test_engine" "[determinism],[threads],[neighbour]"
"$tsan/tests/test_bond" "[determinism]"
"$tsan/tests/test_protocol" "[golden]"
echo "sanitizers: ASan+UBSan suite and TSan threaded tests passed"
