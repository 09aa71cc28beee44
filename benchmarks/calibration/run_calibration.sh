#!/usr/bin/env bash
# The calibration study of the bond law's open choices (docs/calibration.md, spec sections 3, 4
# and 10). Runs build/examples/biaxial for every candidate (post-failure law : thickness : order
# of bonding) at every confining pressure, plus the unbonded specimen at each pressure, all on
# one seeded specimen (consolidation platen limited to 0.5 1/s whatever the shear rate), and then
# writes the table (benchmarks/calibration/calibration_table.sh). A run whose folder holds
# summary.json is not run again, so an interrupted study resumes where it stopped.
#
# usage: benchmarks/calibration/run_calibration.sh [results-dir]     (default out/calibration)
# environment:
#   BIAXIAL=path        the program (default build/examples/biaxial)
#   PARTICLES=1500      discs
#   RATES="0.0625"      shear strain rates (1/s); the halving check takes two, r and r/2
#   UNBONDED_RATES=...  rates of the unbonded reference runs (default: RATES)
#   CONFINING="0.5e6 1e6 2e6"
#   CANDIDATES="eq5a:bridge:consolidate_then_bond ..."  (default: all 18)
#   MAX_STRAIN=0.1      state E is at 10 %
#   SEED=1, JOBS=2 (runs side by side, one thread each), EXTRA="..." more biaxial options
set -euo pipefail
source "$(dirname "$0")/../common/script_help.sh" "$@"
root=$(cd "$(dirname "$0")/../.." && pwd)
bin=${BIAXIAL:-$root/build/examples/biaxial}
res=${1:-out/calibration}
particles=${PARTICLES:-1500}
rates=${RATES:-0.0625}
unbonded_rates=${UNBONDED_RATES:-$rates}
confining=${CONFINING:-0.5e6 1e6 2e6}
max_strain=${MAX_STRAIN:-0.1}
seed=${SEED:-1}
jobs=${JOBS:-2}
extra=${EXTRA:-}
if [ -z "${CANDIDATES:-}" ]; then
    CANDIDATES=""
    for post in eq5a residual_caps stiff_debris; do
        for thick in bridge constant gap_plus_bridge; do
            for order in consolidate_then_bond bond_then_consolidate; do CANDIDATES+=" $post:$thick:$order"; done
        done
    done
fi
[ -x "$bin" ] || { echo "run_calibration: $bin not found (cmake --build build --target biaxial)" >&2; exit 2; }
mkdir -p "$res"

# One line per run: folder, then the biaxial options.
plan="$res/plan.txt"
: > "$plan"
for rate in $rates; do
    for s3 in $confining; do
        case " $unbonded_rates " in *" $rate "*)
            echo "$res/n${particles}_seed${seed}_unbonded_s${s3}_r${rate} --no-bonds --confining $s3 --strain-rate $rate" >> "$plan" ;;
        esac
        for c in $CANDIDATES; do
            IFS=: read -r post thick order <<< "$c"
            echo "$res/n${particles}_seed${seed}_${post}_${thick}_${order}_s${s3}_r${rate} --post-failure $post --thickness $thick --bond-order $order --confining $s3 --strain-rate $rate" >> "$plan"
        done
    done
done

run_one() {
    local dir=$1
    shift
    [ -f "$dir/summary.json" ] && return 0
    echo "run_calibration: $(date +%T) start $dir"
    # shellcheck disable=SC2086
    if "$bin" --particles "$particles" --seed "$seed" --consolidation-rate 0.5 --max-strain "$max_strain" \
        --frame-strain 0 --threads 1 --quiet --out "$dir" "$@" $extra > "$dir.log" 2>&1; then
        echo "run_calibration: $(date +%T) done  $dir"
    else
        echo "run_calibration: FAILED $dir (see $dir.log)" >&2
    fi
}
export -f run_one
export bin particles seed max_strain extra
xargs -P "$jobs" -L 1 bash -c 'run_one "$@"' _ < "$plan"
bash "$(dirname "$0")/calibration_table.sh" "$res"
