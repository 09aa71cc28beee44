#!/usr/bin/env bash
# Side-by-side run of mhbs and Debian's LAMMPS on the same 24,000-disc packing (issues 2 and 5).
#
#   benchmarks/peers/lammps_side_by_side.sh            # 2000 steps, 3 interleaved repeats
#   STEPS=500 REPEATS=1 benchmarks/peers/lammps_side_by_side.sh   # quick check
#
# What it does, in order:
#   1. installs what is missing (lammps, g++, libfmt-dev, libeigen3-dev) with apt-get;
#   2. compiles benchmarks/peers/make_packing.cpp and mhbs_driver.cpp with g++ (-O3 -march=native
#      -mprefer-vector-width=256 -fopenmp, the flags of mhbs's own benchmark targets) into $WORK;
#   3. makes the packing once (generate_specimen(for_particles(24000)), seed $SEED, then settled
#      $SETTLE steps in the frictional scene; see make_packing.cpp) and caches it in
#      benchmarks/results/ (ignored by git);
#   4. converts it to a LAMMPS data file: atom_style sphere, 2d, z = 0, per-atom density chosen so
#      that LAMMPS's sphere mass 4/3 pi r^3 rho_l equals mhbs's disc mass per unit thickness
#      rho pi r^2 (rho_l = 0.75 rho / r, rho = 2600 kg/m3); the script prints both total masses;
#   5. runs, interleaved, REPEATS times:
#        LAMMPS gran/hooke/history 6e8 4e8 0 0 0.5 0          (frictional, 1 core)
#        mhbs frictional_scene                                (1 and 2 threads)
#        LAMMPS granular hooke + linear_history + rolling sds (rolling, 1 core)
#        mhbs rolling_scene                                   (1 and 2 threads)
#        mhbs mh_bonded_scene, bonds formed on every pair with a gap < l_cr (1 and 2 threads)
#      all between the same four rigid frictionless walls on the packing's box (kn 3e10 N/m;
#      LAMMPS: fix wall/gran hooke/history with xmu 0), fixed dt = 0.8 dt_crit of mhbs's frictional
#      scene for both codes (the bonded scene uses its own automatic dt: bonds are stiffer),
#      skin 1e-3 m with displacement-triggered rebuilds in both (LAMMPS: neigh_modify delay 0
#      every 1 check yes), 50 warm-up steps then STEPS timed steps;
#      With PRESSURE=1e6 the settled packing is then pressed between the four walls to 1 MPa (the
#      biaxial test's consolidated state: about three touching contacts per disc instead of one);
#      files get a _p<PRESSURE> suffix.
#   6. prints particle-steps/s (medians over the repeats) and the ratios mhbs/LAMMPS, and writes
#      benchmarks/results/$MACHINE.csv (raw rows) and $MACHINE-summary.csv.
#
# Thread counts: OMP_NUM_THREADS and taskset (1 thread on CPU 0, 2 threads on CPUs 0,1; LAMMPS on
# CPU 0). Differences that remain: mhbs's scenes use PFC local damping (alpha 0.7), LAMMPS none;
# LAMMPS integrates in 3-D vectors (enforce2d zeroes the rest); mhbs evaluates every neighbour row
# through the full kernel, LAMMPS skips non-touching pairs early.
set -euo pipefail
source "$(dirname "$0")/../common/script_help.sh" "$@"

ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
STEPS=${STEPS:-2000}
REPEATS=${REPEATS:-3}
PARTICLES=${PARTICLES:-24000}
SEED=${SEED:-2}          # seed 2 keeps earlier results comparable; seed 1 also generates (166 s, e 0.2700 on ddae801:
                         # "scaling pack 24000 1 out.txt"), the old note of a blow-up there was stale
SETTLE=${SETTLE:-4000}
PRESSURE=${PRESSURE:-0}  # > 0: press the settled packing between servo walls to this stress (Pa)
WARMUP=${WARMUP:-50}
WORK=${WORK:-$ROOT/build-peers}
RESULTS=$ROOT/benchmarks/results
MACHINE=${MACHINE:-$( (grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | tr -s ' ' | sed 's/^ //; s/(R)//g; s/(TM)//g; s/ CPU.*//'
                       ) | tr 'A-Z ' 'a-z-' | tr -cd 'a-z0-9-')-$(nproc)core}
source "$ROOT/benchmarks/common/driver_runs.sh"

need=()
command -v lmp >/dev/null || need+=(lammps)
command -v g++ >/dev/null || need+=(g++)
[ -e /usr/include/fmt/format.h ] || need+=(libfmt-dev)
[ -e /usr/include/eigen3/Eigen/Core ] || need+=(libeigen3-dev)
command -v taskset >/dev/null || need+=(util-linux)
if [ ${#need[@]} -gt 0 ]; then
    echo "installing: ${need[*]}"
    apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq "${need[@]}"
fi

mkdir -p "$WORK" "$RESULTS"
echo "== compiling drivers ($BENCH_CXXFLAGS)"
build_driver "$ROOT" "$WORK/mhbs_driver"
# shellcheck disable=SC2086  # the flags are words
g++ $BENCH_CXXFLAGS -std=c++20 -fopenmp -I "$ROOT/include" -I /usr/include/eigen3 \
    "$ROOT/benchmarks/peers/make_packing.cpp" -lfmt -o "$WORK/make_packing"

SUFFIX=""
[ "$PRESSURE" != 0 ] && SUFFIX=_p$PRESSURE
PACKING=$RESULTS/packing_${PARTICLES}_seed${SEED}${SUFFIX}.txt
if [ ! -s "$PACKING" ]; then
    echo "== generating $PACKING (about 2 minutes for 24,000 discs)"
    # one thread: on a shared machine a waiting OpenMP thread can stall every step (a 2-thread
    # generation took over 4 minutes under load instead of about 70 s on one thread)
    LOOSE=$RESULTS/packing_${PARTICLES}_seed${SEED}.txt
    if [ "$PRESSURE" != 0 ] && [ -s "$LOOSE" ]; then
        OMP_NUM_THREADS=1 "$WORK/make_packing" --press "$LOOSE" "$PACKING.tmp" "$PRESSURE"
    else
        OMP_NUM_THREADS=1 "$WORK/make_packing" "$PACKING.tmp" "$PARTICLES" "$SEED" "$SETTLE" "$PRESSURE"
    fi
    mv "$PACKING.tmp" "$PACKING"
fi

DT=$(OMP_NUM_THREADS=1 "$WORK/mhbs_driver" dt "$PACKING")
echo "== packing $PACKING, dt = $DT s (0.8 dt_crit of the frictional scene), $STEPS steps"

# --- LAMMPS data file and inputs ------------------------------------------------------------
DATA=$WORK/packing.data
awk -v rho=2600 '
    /^#/ { next }
    $1 == "box" { x0 = $2; y0 = $3; x1 = $4; y1 = $5; next }
    $1 == "discs" { n = $2; next }
    NF == 3 { k++; X[k] = $1; Y[k] = $2; R[k] = $3; mass += rho * 3.14159265358979 * $3 * $3 }
    END {
        pad = 0.01
        printf "mhbs packing -> LAMMPS (atom_style sphere, 2d)\n\n%d atoms\n1 atom types\n\n", k
        printf "%.17g %.17g xlo xhi\n%.17g %.17g ylo yhi\n-0.005 0.005 zlo zhi\n\nAtoms # sphere\n\n", x0 - pad, x1 + pad, y0 - pad, y1 + pad
        for (i = 1; i <= k; i++) printf "%d 1 %.17g %.17g %.17g %.17g 0\n", i, 2 * R[i], 0.75 * rho / R[i], X[i], Y[i]
        printf "%.10g %.17g %.17g %.17g %.17g\n", mass, x0, y0, x1, y1 > "/dev/stderr"
    }' "$PACKING" >"$DATA" 2>"$WORK/packing.meta"
read -r MASS BX0 BY0 BX1 BY1 <"$WORK/packing.meta"

lammps_input() {  # $1: hooke | rolling
    cat <<EOF
units si
dimension 2
boundary f f p
atom_style sphere
comm_modify vel yes
read_data $DATA
variable total_mass equal mass(all)
print "LAMMPS total mass \${total_mass} kg (mhbs: $MASS kg per m of thickness)"
EOF
    if [ "$1" = hooke ]; then
        echo "pair_style gran/hooke/history 6.0e8 4.0e8 0.0 0.0 0.5 0"
        echo "pair_coeff * *"
    else
        # k_roll = km / R_eff^2 and mu_roll = beta r_c / (6 R_eff) with mhbs's km = kn (beta r_c)^2 / 12,
        # r_c = 2 R_eff, beta = 0.5: k_roll = kn / 12 = 5e7 N/m, mu_roll = 1/6.
        echo "pair_style granular"
        echo "pair_coeff * * hooke 6.0e8 0.0 tangential linear_history 4.0e8 0.0 0.5 rolling sds 5.0e7 0.0 0.16666667"
    fi
    cat <<EOF
neighbor 1.0e-3 bin
neigh_modify delay 0 every 1 check yes
fix integrate all nve/sphere disc
fix plane all enforce2d
fix wallx all wall/gran hooke/history 3.0e10 NULL 0.0 NULL 0.0 0 xplane $BX0 $BX1
fix wally all wall/gran hooke/history 3.0e10 NULL 0.0 NULL 0.0 0 yplane $BY0 $BY1
timestep $DT
thermo_style custom step ke
run $WARMUP
run $STEPS
EOF
}
lammps_input hooke >"$WORK/in.hooke"
lammps_input rolling >"$WORK/in.rolling"

# --- runs --------------------------------------------------------------------------------------
RAW=$RESULTS/$MACHINE$SUFFIX.csv
if [ -z "${SUMMARY_ONLY:-}" ]; then  # SUMMARY_ONLY=1: recompute the summary of an existing $RAW
echo "repeat,code,scene,threads,discs,steps,seconds,particle_steps_per_s,dt,rebuilds,rows,touching,bonds,cpu_seconds" >"$RAW"

run_lammps() {  # $1 repeat, $2 scene name, $3 input
    local log=$WORK/log.$2.$1
    pinned 1 lmp -in "$3" -log "$log" -screen none -nocite
    [ "$1" = 1 ] && grep -m1 "^LAMMPS total mass" "$log" | sed 's/^/   /'
    local loop atoms builds cpu
    loop=$(grep "^Loop time" "$log" | tail -1)
    atoms=$(echo "$loop" | awk '{print $(NF-1)}')
    builds=$(grep "^Neighbor list builds" "$log" | tail -1 | awk '{print $NF}')
    # "NN.N% CPU use": CPU time of the loop = loop time x that share (the second run's line)
    cpu=$(grep "CPU use" "$log" | tail -1 | awk '{ sub("%", "", $1); print $1 / 100 }')
    echo "$loop" | awk -v r="$1" -v s="$2" -v a="$atoms" -v dt="$DT" -v b="$builds" -v c="$cpu" \
        '{ t = $4; n = $9; printf "%s,lammps,%s,1,%d,%d,%.4f,%.6g,%s,%s,,,,%.4f\n", r, s, a, n, t, a * n / t, dt, b, t * c }' >>"$RAW"
    tail -1 "$RAW"
}
run_mhbs() {  # $1 repeat, $2 scene, $3 threads, $4 dt
    echo -n "$1," >>"$RAW"
    pinned "$3" "$WORK/mhbs_driver" run "$PACKING" "$2" "$STEPS" "$3" "$4" "$WARMUP" >>"$RAW"
    tail -1 "$RAW"
}

echo "== runs (load average before: $(cut -d' ' -f1-3 /proc/loadavg))"
start=$(date +%s)
for rep in $(seq 1 "$REPEATS"); do
    run_lammps "$rep" gran_hooke_history "$WORK/in.hooke"
    run_mhbs "$rep" frictional 1 "$DT"
    run_mhbs "$rep" frictional 2 "$DT"
    run_lammps "$rep" granular_rolling_sds "$WORK/in.rolling"
    run_mhbs "$rep" rolling 1 "$DT"
    run_mhbs "$rep" rolling 2 "$DT"
    run_mhbs "$rep" bonded 1 0
    run_mhbs "$rep" bonded 2 0
done
echo "== done in $(($(date +%s) - start)) s (load average after: $(cut -d' ' -f1-3 /proc/loadavg))"
fi

# --- medians and ratios ------------------------------------------------------------------------
SUMMARY=$RESULTS/$MACHINE$SUFFIX-summary.csv
awk -F, 'NR > 1 { key = $2 "," $3 "," $4; v[key] = v[key] " " $8 }
    END {
        for (k in v) {
            n = split(v[k], a, " ");
            for (i = 1; i <= n; i++) for (j = i + 1; j <= n; j++) if (a[j] < a[i]) { t = a[i]; a[i] = a[j]; a[j] = t }
            med = n % 2 ? a[(n + 1) / 2] : (a[n / 2] + a[n / 2 + 1]) / 2
            print k "," med "," n
        }
    }' "$RAW" | sort >"$WORK/medians.csv"
med() { awk -F, -v k="$1,$2,$3" '($1 "," $2 "," $3) == k { print $4 }' "$WORK/medians.csv"; }
L_H=$(med lammps gran_hooke_history 1)
L_R=$(med lammps granular_rolling_sds 1)
{
    echo "quantity,value,target,met"
    for s in frictional rolling bonded; do
        for t in 1 2; do echo "mhbs_${s}_${t}t_particle_steps_per_s,$(med mhbs $s $t),,"; done
    done
    echo "lammps_gran_hooke_history_particle_steps_per_s,$L_H,,"
    echo "lammps_granular_rolling_sds_particle_steps_per_s,$L_R,,"
    # Targets of issue 14: settled packing (PRESSURE=0) / consolidated (PRESSURE > 0).
    if [ "$PRESSURE" != 0 ]; then t_f=6; t_r=8; t_b=4; else t_f=5; t_r=6; t_b=3; fi
    ratio() {  # $1 name, $2 mhbs rate, $3 LAMMPS rate, $4 target
        awk -v n="$1" -v a="$2" -v b="$3" -v t="$4" 'BEGIN { r = a / b; printf "%s,%.3f,%s,%s\n", n, r, t, (r >= t ? "yes" : "no") }'
    }
    ratio ratio_frictional_1t_vs_gran_hooke_history "$(med mhbs frictional 1)" "$L_H" $t_f
    ratio ratio_rolling_1t_vs_granular_rolling_sds "$(med mhbs rolling 1)" "$L_R" $t_r
    ratio ratio_bonded_1t_vs_gran_hooke_history "$(med mhbs bonded 1)" "$L_H" $t_b
    for s in frictional rolling bonded; do
        ratio speedup_${s}_2t_vs_1t "$(med mhbs $s 2)" "$(med mhbs $s 1)" 1.85
    done
    # The same 1-thread ratios from CPU time (particle-steps per CPU second): on a shared machine
    # this leaves out the time either code waited for its core. Wall-time ratios above are the
    # figures quoted; these say how much of a difference is load.
    cmed() { awk -F, -v k="$1,$2,1" 'NR > 1 && ($2 "," $3 "," $4) == k && $14 > 0 { print $5 * $6 / $14 }' "$RAW" | sort -g |
             awk '{ a[NR] = $1 } END { print NR % 2 ? a[(NR + 1) / 2] : (a[NR / 2] + a[NR / 2 + 1]) / 2 }'; }
    awk -v a="$(cmed mhbs frictional)" -v b="$(cmed lammps gran_hooke_history)" 'BEGIN { printf "cpu_ratio_frictional_1t_vs_gran_hooke_history,%.3f,,\n", a / b }'
    awk -v a="$(cmed mhbs rolling)" -v b="$(cmed lammps granular_rolling_sds)" 'BEGIN { printf "cpu_ratio_rolling_1t_vs_granular_rolling_sds,%.3f,,\n", a / b }'
    awk -v a="$(cmed mhbs bonded)" -v b="$(cmed lammps gran_hooke_history)" 'BEGIN { printf "cpu_ratio_bonded_1t_vs_gran_hooke_history,%.3f,,\n", a / b }'
} >"$SUMMARY"
echo "== medians of $REPEATS (particle-steps/s) and ratios: $SUMMARY"
column -s, -t <"$SUMMARY"
echo "raw rows: $RAW"
