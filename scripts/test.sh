#!/usr/bin/env bash
# Builds everything (library checks, tests, examples, benchmarks) and runs the test suite.
# Usage: scripts/test.sh [build-dir]     (default: build)
set -euo pipefail
cd "$(dirname "$0")/.."
# snakemake and matplotlib: the study workflow's sweep (tests/study/) runs in the suite.
bash scripts/install_dependencies.sh snakemake python3-matplotlib
build=${1:-build}
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release
cmake --build "$build" -j"$(nproc)"
ctest --test-dir "$build" -j"$(nproc)" --output-on-failure
