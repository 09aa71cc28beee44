#!/usr/bin/env bash
# The (T, sigma_w) study as a Snakemake workflow (workflows/study/, docs/study.md): biaxial runs,
# their shear bands, the envelopes and a report. A failed run stops only what needs it; at the end
# the failed jobs and their logs are listed. Rerun the same command to resume.
#
# Usage: scripts/study.sh [--plan] [--slurm] [--out DIR] [--bin DIR] [--jobs N] [--set KEY=VALUE].. [CONFIG] [-- snakemake options]
#   CONFIG     workflows/study/config.yaml (default: the small study), tiny.yaml, full.yaml, source.yaml
#   --plan     print the plan and exit: runs per part and size, how many are kept (the config's `keep`),
#              and the CPU hours of the rest (from its `cost`); nothing is run
#   --slurm    submit the runs with sbatch (Snakemake's generic cluster mode; MHBS_SBATCH_ARGS adds
#              e.g. "--partition=x --account=y"); default: run here on all cores
#   --out DIR  results folder (default: the config's `out`)
#   --bin DIR  the biaxial, localization, envelope, mh_properties and calibration programs (default: build them in build/)
#   --jobs N   cores here, or jobs in the Slurm queue at once (default: cores here, 50 on Slurm)
#   --set K=V  override a top-level config key, e.g. --set checkpoint_every=0.005
#   --unlock   only remove the lock a hard stop (kill -9, reboot) left in the results folder
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
slurm=0 unlock=0 plan=0 out="" bin=${MHBS_BIN:-} jobs="" config=$root/workflows/study/config.yaml extra=() sets=()
while (($#)); do
  case $1 in
    --slurm) slurm=1 ;;
    --plan) plan=1 ;;
    --out) out=$2; shift ;;
    --bin) bin=$2; shift ;;
    --jobs) jobs=$2; shift ;;
    --set) sets+=("$2"); shift ;;
    --unlock) unlock=1 ;;
    --) shift; extra=("$@"); break ;;
    -h | --help) sed -n '2,16p' "$0"; exit 0 ;;
    *) config=$1 ;;
  esac
  shift
done
[[ -f $config ]] || { echo "study: no config file '$config'" >&2; exit 2; }
# Paths given are relative to where the script was called from.
config=$(realpath "$config")
[[ -n $out ]] && out=$(realpath -m "$out")
[[ -n $bin ]] && bin=$(realpath -m "$bin")
cd "$root"

bash scripts/install_dependencies.sh snakemake python3-matplotlib
if [[ -z $bin ]]; then
  cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
  # The plan needs only mh_properties (the map's equilibrium temperatures).
  if ((plan)); then targets=(mh_properties); else targets=(biaxial localization envelope mh_properties calibration); fi
  cmake --build build -j"$(nproc)" --target "${targets[@]}"
  bin=build/examples
fi
bin=$(realpath "$bin")
if ((plan)); then
  exec python3 workflows/study/scripts/study_plan.py "$config" "$root" "${jobs:-$(nproc)}" "${sets[@]}" bin="$bin" \
    ${out:+out="$out"}
fi
for p in biaxial localization envelope mh_properties calibration; do
  [[ -x $bin/$p ]] || { echo "study: $bin/$p is missing (see --bin)" >&2; exit 2; }
done

# The results folder is also Snakemake's working directory: its .snakemake/ (locks, what ran)
# stays with the results, and two studies with different folders do not lock each other.
# One --config: Snakemake keeps only the last one given.
overrides=("${sets[@]}" bin="$bin" root="$root")
if [[ -n $out ]]; then
  overrides+=(out="$out")
else
  out=$(sed -n 's/^out: *\([^ #]*\).*/\1/p' "$config")
  [[ $out == /* ]] || out=$root/$out
fi
mkdir -p "$out/logs"

args=(-s workflows/study/Snakefile -d "$out" --configfile "$config" --config "${overrides[@]}")
if ((unlock)); then
  exec snakemake "${args[@]}" --unlock
fi
args+=(--keep-going --rerun-incomplete --show-failed-logs)
if ((slurm)); then
  mkdir -p "$out/logs/slurm"
  args+=(--jobs "${jobs:-50}" --local-cores 1 --latency-wait 30 --max-status-checks-per-second 2
    --cluster "sbatch --parsable --job-name=mhbs-{rule} --cpus-per-task={threads} --mem={resources.mem_mb}M --time={resources.runtime} --output=$out/logs/slurm/%j-{rule}.out ${MHBS_SBATCH_ARGS:-}"
    --cluster-status "python3 $root/workflows/study/slurm_status.py" --cluster-cancel scancel)
else
  args+=(--cores "${jobs:-$(nproc)}")
fi

echo "study: $config -> $out$( ((slurm)) && echo ' (through Slurm)')"
set +e
snakemake "${args[@]}" "${extra[@]}"
rc=$?
set -e
if [[ -s $out/failed.txt ]]; then
  echo "study: failed jobs (rule, run, log):"
  sed 's/^/  /' "$out/failed.txt"
fi
echo "study: exit code $rc; results in $out"
exit $rc
