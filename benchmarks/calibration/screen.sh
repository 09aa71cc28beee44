#!/usr/bin/env bash
# The calibration screen (workflows/calibration/screen.yaml, issue #36), one candidate after the
# other: each candidate's runs go through the study workflow (scripts/study.sh) with a config of that
# candidate alone, so a screen stopped midway leaves whole candidates, and kept runs are restored,
# not rerun. Then the report over every candidate that has results.
# usage: benchmarks/calibration/screen.sh [--jobs N] [--bin DIR] [CONFIG] [CANDIDATE...]
#   CONFIG      default workflows/calibration/screen.yaml; CANDIDATE: names of its `policies`
#               (default: all, in the config's order)
set -euo pipefail
source "$(dirname "$0")/../common/script_help.sh" "$@"
root=$(cd "$(dirname "$0")/../.." && pwd)
jobs=2 bin=$root/build/examples config=$root/workflows/calibration/screen.yaml names=()
while (($#)); do
  case $1 in
    --jobs) jobs=$2; shift ;;
    --bin) bin=$(realpath "$2"); shift ;;
    *.yaml) config=$(realpath "$1") ;;
    *) names+=("$1") ;;
  esac
  shift
done
cd "$root"
out=$(/usr/bin/python3 -c 'import sys, yaml; print(yaml.safe_load(open(sys.argv[1]))["out"])' "$config")
mkdir -p "$out/candidates"
# One config per candidate: the screen's, its `policies` cut to that candidate.
mapfile -t all < <(/usr/bin/python3 -c 'import sys, yaml; print("\n".join(yaml.safe_load(open(sys.argv[1]))["policies"]))' "$config")
((${#names[@]})) || names=("${all[@]}")
for name in "${names[@]}"; do
  printf '%s\n' "${all[@]}" | grep -qxF "$name" || { echo "screen: no candidate '$name' in $config (${all[*]})" >&2; exit 2; }
  one=$out/candidates/$name.yaml
  /usr/bin/python3 - "$config" "$name" "$one" <<'PY'
import sys, yaml
config, name, path = sys.argv[1:]
c = yaml.safe_load(open(config))
c["policies"] = {name: c["policies"][name]}
c["out"] = f"{c['out']}/{name}"  # its own Snakemake folder and report; the kept runs are shared
yaml.safe_dump(c, open(path, "w"), sort_keys=False)
PY
  echo "screen: $(date -u +%T) candidate $name"
  bash scripts/study.sh --bin "$bin" --jobs "$jobs" "$one" || echo "screen: candidate $name had failed jobs (see above)"
done
echo "screen: $(date -u +%T) done"
