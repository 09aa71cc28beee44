#!/usr/bin/env bash
# Builds and runs the test suite, in one of two tiers:
#   scripts/test.sh [build-dir]          the quick tier: the library's tests, examples and tests; every
#                                        equation, policy, CLI refusal and the golden hashes (ctest -LE
#                                        'slow|study'); benchmarks are not built
#   scripts/test.sh --full [build-dir]   everything: all targets, the whole suite (full-size generations,
#                                        the resume-after-SIGKILL test, the study sweep), the study sweep
#                                        through Slurm, and the suite under the sanitizers (CI runs this)
# Default build dir: build.
set -euo pipefail
cd "$(dirname "$0")/.."
full=0
if [[ ${1:-} == --full ]]; then
  full=1
  shift
fi
build=${1:-build}
start=$SECONDS
if ((full)); then
  # snakemake and matplotlib: the study workflow's sweep (tests/study/) runs in the full tier.
  bash scripts/install_dependencies.sh snakemake python3-matplotlib
  cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release -DMHBS_BUILD_BENCHMARKS=ON
  cmake --build "$build" -j"$(nproc)"
  ctest --test-dir "$build" -j"$(nproc)" --output-on-failure
  echo "test: suite done after $((SECONDS - start)) s"
  # The study workflow's tiny sweep through a single-node Slurm started and stopped by the test.
  bash tests/scripts/study_sweep.sh --slurm "$build/examples" "$build/study-slurm"
  echo "test: Slurm sweep done after $((SECONDS - start)) s"
  bash scripts/sanitize.sh "$build-asan" "$build-tsan"
  echo "test: sanitizers done after $((SECONDS - start)) s"
else
  bash scripts/install_dependencies.sh
  cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release -DMHBS_BUILD_BENCHMARKS=OFF
  cmake --build "$build" -j"$(nproc)"
  ctest --test-dir "$build" -j"$(nproc)" --output-on-failure -LE 'slow|study'
  echo "test: quick tier done after $((SECONDS - start)) s (the full tier: scripts/test.sh --full)"
fi
