#!/usr/bin/env bash
# Fuzzes every reader of hostile input (tests/fuzz/readers.hpp) with clang's libFuzzer under
# AddressSanitizer and UndefinedBehaviorSanitizer, each for SECONDS, starting from the checked-in
# corpus (tests/fuzz/corpus/<reader>, which is not changed: the fuzzer works on a copy in WORK).
# A crash leaves its input in WORK/<reader>/crash-*; add it to the corpus once the bug is fixed.
# Usage: scripts/fuzz.sh [SECONDS=60] [WORK=build-fuzz]
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install_dependencies.sh clang libclang-rt-14-dev
seconds=${1:-60}
work=${2:-build-fuzz}
mkdir -p "$work"
readers=(packing_file particles_csv broken_bonds_csv contacts_csv summary_json checkpoint_file checkpoint_body command_line)
status=0
for k in "${!readers[@]}"; do
  r=${readers[k]}
  bin=$work/fuzz_$r
  clang++ -std=c++20 -O1 -g -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all -DMHBS_FUZZ_READER="$k" \
    -DFMT_SHARED -Iinclude -Itests -isystem /usr/include/eigen3 tests/fuzz/fuzz_target.cpp -lfmt -o "$bin"
  mkdir -p "$work/$r/corpus"
  cp -n tests/fuzz/corpus/"$r"/* "$work/$r/corpus/" 2>/dev/null || true
  (cd "$work/$r" && "../fuzz_$r" corpus -max_total_time="$seconds" -max_len=65536 -timeout=10 -rss_limit_mb=4096 \
     -print_final_stats=1 >fuzz.log 2>&1) || status=1
  runs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$work/$r/fuzz.log" | grep -o '[0-9]*$' || echo 0)
  crashes=$(find "$work/$r" -maxdepth 1 -name 'crash-*' -o -maxdepth 1 -name 'timeout-*' -o -maxdepth 1 -name 'oom-*' | wc -l)
  echo "$r: $seconds s, $runs inputs, corpus $(ls "$work/$r/corpus" | wc -l) files, $crashes crashes (log: $work/$r/fuzz.log)"
done
exit $status
