#!/usr/bin/env bash
# Speed-accuracy trade study of the bonded biaxial test (issue 5, item 1; docs/speed-accuracy.md).
#
# Runs build/examples/biaxial at 274 K / 10 MPa / 1 MPa for a reference setting and for one knob
# at a time varied from it, each run into its own folder under the results dir, one run at a time
# on one thread. A run whose summary.json exists is skipped, so the script resumes where it stopped.
# Then it writes, without Python (awk only):
#   <results>/table.csv      one row per (knob, value): cost, results, errors against the reference
#   <results>/sizes.csv      particle count: mean and spread over the seeds of each size
#   <results>/means.csv      every setting run with several seeds: seed mean, error against the
#                            seed mean of the reference
#   <results>/pareto.svg     error in peak q and largest error against wall time (log-log), Pareto
#                            front, seed spread of the reference; .png if
#                            rsvg-convert is installed
# and, for the rows added after the platen-stress change of b2e3077 (each platen's load divided by
# its own width; the "v2" rows, compared only with the reference rerun by the same binary, ref_v2):
#   <results>/knobs.csv      float against double, linked cells against the Verlet list, Verlet
#                            skin (benchmarks/tradeoff/knobs.cpp), errors against ref_v2; also the
#                            particle-count rows, without errors (other settings)
#   <results>/sizes_v2.csv   particle count at 1 1/s to 5 %: mean and spread over the seeds, platen speed
#   <results>/knobs_check/   knobs --skin 1e-3 against biaxial on a short run: history.csv identical?
#
# usage: benchmarks/tradeoff/run_study.sh [results-dir]        (default out/tradeoff)
# environment:
#   BIAXIAL=path        the program (default build/examples/biaxial)
#   KNOBS=path          the knob program (default build/benchmarks/knobs; cmake --build build --target knobs)
#   SEEDS_6000="1 2 3"  seeds of the 6,000-disc runs at 1 1/s to 10 % (e.g. "1" when time is short)
#   SEEDS_24000="1 2 3" seeds of the 24,000-disc v2 runs (1 1/s to 5 %); "" runs none
#   JOBS=1              simulations run at the same time (each on one thread)
#   SUMMARY_ONLY=1      do not run anything, only summarise what is there
#
# Each run's folder also gets time.txt: "real user sys" seconds of the process (bash's time).
set -euo pipefail
source "$(dirname "$0")/../common/script_help.sh" "$@"
root=$(cd "$(dirname "$0")/../.." && pwd)
bin=${BIAXIAL:-$root/build/examples/biaxial}
knobs=${KNOBS:-$root/build/benchmarks/knobs}
res=${1:-out/tradeoff}
seeds_6000=${SEEDS_6000:-1 2 3}
seeds_24000=${SEEDS_24000-1 2 3}
jobs_max=${JOBS:-1}
mkdir -p "$res"
[[ -x $bin ]] || { echo "run_study.sh: $bin not found (cmake --build build --target biaxial)" >&2; exit 2; }

# Fixed for every run: the state, a short test (10 % axial strain), history rows every 2e-5 of axial
# strain (the bonded peak is near 3-6e-4: the default 1e-4 would quantise eps_a at peak by ~20 %).
# --max-strain is given per row (0.10; the v2 particle-count rows 0.05).
common=(--temperature 274 --water-pressure 10e6 --confining 1e6 --sample-strain 2e-5 --threads 1 --quiet)
# The reference: the most accurate setting affordable here.
REF_N=1500 REF_RATE=0.25 REF_SAFETY=0.5 REF_F=1 REF_SEED=1

# rows: knob value seed folder; the folder is shared when two rows are the same run
rows=()
declare -A launched=()
run_with() {  # run_with PROGRAM FOLDER ARGS...: one simulation unless its summary.json exists
    local prog=$1 dir=$res/$2
    shift 2
    if [[ -f $dir/summary.json ]]; then
        echo "skip  $dir (summary.json exists)"
        return
    fi
    # a folder shared by two rows runs once (with JOBS > 1 its summary.json may not exist yet)
    [[ -n ${launched[$dir]:-} ]] && return
    [[ -n ${SUMMARY_ONLY:-} ]] && { echo "missing $dir"; return; }
    [[ -x $prog ]] || { echo "run_study.sh: $prog not found, $dir not run" >&2; return; }
    # at most jobs_max simulations at a time
    while (( $(jobs -rp | wc -l) >= jobs_max )); do wait -n || true; done
    mkdir -p "$dir"
    local cmd=("$prog" "${common[@]}" "$@" --out "$dir")
    echo "${cmd[*]}" >"$dir/command.txt"
    echo "run   ${cmd[*]}"
    launched[$dir]=1
    (
        TIMEFORMAT='%R %U %S'
        if ! { time "${cmd[@]}" >"$dir/run.log" 2>&1; } 2>"$dir/time.txt"; then
            echo "run_study.sh: failed, see $dir/run.log" >&2
            rm -f "$dir/summary.json"
        fi
    ) &
    (( jobs_max > 1 )) || wait
}
run() { run_with "$bin" "$@"; }
point() {  # point KNOB VALUE FOLDER N RATE SAFETY F SEED
    rows+=("$1 $2 $8 $3")
    run "$3" --particles "$4" --strain-rate "$5" --dt-safety "$6" --density-scaling "$7" --seed "$8" --max-strain 0.10
}

point reference "-" ref $REF_N $REF_RATE $REF_SAFETY $REF_F $REF_SEED
# strain rate (inertial number in the table)
point strain_rate $REF_RATE ref $REF_N $REF_RATE $REF_SAFETY $REF_F $REF_SEED
for r in 0.5 1 2 4 8; do point strain_rate $r rate_$r $REF_N $r $REF_SAFETY $REF_F $REF_SEED; done
# time-step safety factor
point dt_safety $REF_SAFETY ref $REF_N $REF_RATE $REF_SAFETY $REF_F $REF_SEED
for f in 0.8 0.95; do point dt_safety $f safety_$f $REF_N $REF_RATE $f $REF_F $REF_SEED; done
# density scaling
point density_scaling $REF_F ref $REF_N $REF_RATE $REF_SAFETY $REF_F $REF_SEED
for F in 10 100 1000; do point density_scaling $F scaling_$F $REF_N $REF_RATE $REF_SAFETY $F $REF_SEED; done
# equivalence check: F at rate r is the test at rate r sqrt(F) unscaled (F = 100 at 0.1 = F = 1 at 1)
point scaling_check "F=100@0.1" check_F100_rate0.1 $REF_N 0.1 $REF_SAFETY 100 $REF_SEED
point scaling_check "F=1@1" rate_1 $REF_N 1 $REF_SAFETY 1 $REF_SEED
# particle count at rate 1 (the 1,500-disc seed-1 run is rate_1), 3 seeds per size
for n in 400 1500 6000; do
    seeds="1 2 3"
    [[ $n == 6000 ]] && seeds=$seeds_6000
    for s in $seeds; do
        folder=n${n}_seed$s
        [[ $n == 1500 && $s == 1 ]] && folder=rate_1
        point particles $n "$folder" $n 1 $REF_SAFETY $REF_F $s
    done
done
# seed spread at the reference settings: the noise floor of every error above
for s in 2 3; do point seed $s ref_seed$s $REF_N $REF_RATE $REF_SAFETY $REF_F $s; done
# is the reference converged in rate? half its rate, both at dt safety 0.95 (the safety_0.95 run)
point rate_at_safety_0.95 0.25 safety_0.95 $REF_N $REF_RATE 0.95 $REF_F $REF_SEED
point rate_at_safety_0.95 0.125 rate_0.125_safety_0.95 $REF_N 0.125 0.95 $REF_F $REF_SEED
# size at equal platen speed (strain rate x height): 400 discs (half the height) at twice the rate of a
# 1,500-disc run, 6,000 discs (twice the height) at half the rate
for s in 1 2 3; do point equal_platen_speed 400@2 n400_rate2_seed$s 400 2 $REF_SAFETY $REF_F $s; done
for s in 1 2 3; do point equal_platen_speed 400@0.5 n400_rate0.5_seed$s 400 0.5 $REF_SAFETY $REF_F $s; done
point equal_platen_speed 6000@0.5 n6000_rate0.5_seed1 6000 0.5 $REF_SAFETY $REF_F 1
# the fast preset of build/examples/biaxial (--preset fast: 400 discs, 0.5 1/s, dt safety 0.95, F = 1), 3 seeds
for s in 1 2 3; do point preset_fast 400@0.5/s0.95 fast_seed$s 400 0.5 0.95 1 $s; done

# ---- v2 rows: after b2e3077 (each platen's stress uses its own width) ------------------------------
# The rows above ran before that commit; their reference is not comparable with a run of a later
# binary. ref_v2 reruns the reference with the current binary, and every v2 knob row is compared
# with it only.
rows2=()
point2() {  # point2 KNOB VALUE FOLDER PROGRAM ARGS...: the reference settings plus ARGS
    local knob=$1 value=$2 folder=$3 prog=$4
    shift 4
    rows2+=("$knob $value $REF_SEED $folder")
    run_with "$prog" "$folder" --particles $REF_N --strain-rate $REF_RATE --dt-safety $REF_SAFETY \
        --density-scaling $REF_F --seed $REF_SEED --max-strain 0.10 "$@"
}
point2 reference_v2 - ref_v2 "$bin"
# scalar type: mh_biaxial<float> (Verlet list, skin 1e-3 m) against mh_biaxial<double> (ref_v2)
point2 scalar double ref_v2 "$bin"
point2 scalar float knob_float "$knobs" --scalar float
# neighbour policy: linked cells rebuilt every step against the Verlet list (skin 1e-3 m, ref_v2)
point2 neighbour verlet ref_v2 "$bin"
point2 neighbour linked_cells knob_cells "$knobs" --neighbour cells
# Verlet skin (m); 1e-3 is mh_biaxial<double>'s default, i.e. ref_v2 (knobs_check: the same bits)
for k in 2.5e-4 5e-4; do point2 skin $k knob_skin_$k "$knobs" --skin $k; done
point2 skin 1e-3 ref_v2 "$bin"
point2 skin 2e-3 knob_skin_2e-3 "$knobs" --skin 2e-3
# particle count with seed spread, at 1 1/s to 5 % axial strain. Platen speed = 1 1/s x height:
# about 0.41, 0.82 and 1.64 m/s for 1,500, 6,000 and 24,000 discs (sizes_v2.csv).
for n in 1500 6000 24000; do
    seeds="1 2 3"
    [[ $n == 24000 ]] && seeds=$seeds_24000
    for s in $seeds; do
        rows2+=("particles_v2 $n $s v2_n${n}_rate1_seed$s")
        run v2_n${n}_rate1_seed$s --particles $n --strain-rate 1 --dt-safety $REF_SAFETY --density-scaling $REF_F \
            --seed $s --max-strain 0.05
    done
done
# knobs --skin 1e-3 computes what biaxial computes: a short run of both, history.csv compared
check=$res/knobs_check
if [[ -z ${SUMMARY_ONLY:-} && ! -f $check/result.txt && -x $knobs ]]; then
    wait
    short=(--particles 400 --strain-rate 1 --dt-safety 0.5 --density-scaling 1 --seed 1 --max-strain 0.01)
    mkdir -p "$check"
    "$bin" "${common[@]}" "${short[@]}" --out "$check/biaxial" >"$check/biaxial.log" 2>&1 || true
    "$knobs" "${common[@]}" "${short[@]}" --skin 1e-3 --out "$check/knobs" >"$check/knobs.log" 2>&1 || true
    if cmp -s "$check/biaxial/history.csv" "$check/knobs/history.csv"; then
        echo "identical: history.csv of biaxial and of knobs --skin 1e-3 (${short[*]})" >"$check/result.txt"
    else
        echo "DIFFERENT: history.csv of biaxial and of knobs --skin 1e-3 (${short[*]})" >"$check/result.txt"
    fi
fi
wait  # the last simulations

# ---- summary (awk) ----------------------------------------------------------------------------
# One line per folder from its summary.json (top-level keys are indented by two spaces).
extract() {
    awk -v run="$2" '
        /^  "[a-z_]+": / {
            key = $1; gsub(/[":]/, "", key); val = $2; gsub(/,$/, "", val); v[key] = val
        }
        END {
            broken = v["broken_tension"] + v["broken_compression"] + v["broken_shear_tension"] + v["broken_shear_compression"]
            printf "%s %s %s %s %s %s %s %s %s %s %s %s\n", run, v["wall_seconds"], v["peak_q"], v["eps_a_at_peak"],
                   v["residual_q"], v["final_eps_v"], broken, v["inertial_number"], v["steps"], v["particles"],
                   v["bonds_initial"], v["dt"]
        }' "$1"
}
data=$res/.runs.txt
: >"$data"
for row in "${rows[@]}"; do
    read -r knob value seed folder <<<"$row"
    [[ -f $res/$folder/summary.json ]] || continue
    echo "$knob $value $seed $(extract "$res/$folder/summary.json" "$folder")" >>"$data"
done

# table.csv: errors in % against the reference. For broken bonds both the count and the fraction of
# the bonds formed are given (the count grows with the particle number); max_abs_err_pct is the
# largest of |error| in peak q, eps_a at peak, residual q, final eps_v and the broken fraction.
awk '
    function err(x, r) { return r == 0 ? 0 : 100 * (x - r) / (r < 0 ? -r : r) }
    function abs(x) { return x < 0 ? -x : x }
    { line[NR] = $0 }
    $1 == "reference" { for (k = 1; k <= NF; ++k) ref[k] = $k; ref[16] = ref[10] / ref[14]; have = 1 }
    END {
        if (!have) { print "run_study.sh: the reference has not run" > "/dev/stderr"; exit 1 }
        print "knob,value,seed,run,particles,steps,wall_seconds,peak_q,eps_a_at_peak,residual_q,final_eps_v,broken_bonds," \
              "bonds_initial,broken_fraction,inertial_number,dt_end,err_peak_q_pct,err_eps_a_at_peak_pct,err_residual_q_pct," \
              "err_final_eps_v_pct,err_broken_bonds_pct,err_broken_fraction_pct,max_abs_err_pct"
        for (n = 1; n <= NR; ++n) {
            split(line[n], f, " ")
            if (f[1] == "reference") continue
            f[16] = f[10] / f[14]
            for (k = 6; k <= 10; ++k) e[k] = err(f[k], ref[k])
            e[16] = err(f[16], ref[16])
            m = abs(e[16])
            for (k = 6; k <= 9; ++k) if (abs(e[k]) > m) m = abs(e[k])
            printf "%s,%s,%s,%s,%s,%s,%.2f,%.6g,%.6g,%.6g,%.6g,%d,%d,%.4f,%.3g,%.4g,%.2f,%.2f,%.2f,%.2f,%.2f,%.2f,%.2f\n",
                   f[1], f[2], f[3], f[4], f[13], f[12], f[5], f[6], f[7], f[8], f[9], f[10], f[14], f[16], f[11], f[15],
                   e[6], e[7], e[8], e[9], e[10], e[16], m
        }
    }' "$data" >"$res/table.csv"

# sizes.csv: particle count, mean and spread (max - min, and sample standard deviation) over the seeds.
awk -F, '
    NR > 1 && $1 == "particles" {
        n = $2; c[n]++; w[n] += $7
        for (j = 1; j <= 5; ++j) {
            k = col[j]; s[n, j] += $k; s2[n, j] += $k * $k
            if (!((n, j) in lo) || $k < lo[n, j]) lo[n, j] = $k
            if (!((n, j) in hi) || $k > hi[n, j]) hi[n, j] = $k
        }
        if (!(n in seen)) { seen[n] = 1; order[++m] = n }
    }
    BEGIN { split("8 9 10 11 14", col, " "); split("peak_q eps_a_at_peak residual_q final_eps_v broken_fraction", name, " ") }
    END {
        printf "particles,seeds,mean_wall_seconds"
        for (j = 1; j <= 5; ++j) printf ",%s_mean,%s_range,%s_sd", name[j], name[j], name[j]
        printf "\n"
        for (i = 1; i <= m; ++i) {
            n = order[i]; printf "%s,%d,%.1f", n, c[n], w[n] / c[n]
            for (j = 1; j <= 5; ++j) {
                mu = s[n, j] / c[n]; v = c[n] > 1 ? (s2[n, j] - c[n] * mu * mu) / (c[n] - 1) : 0
                printf ",%.6g,%.3g,%.3g", mu, hi[n, j] - lo[n, j], (v > 0 ? sqrt(v) : 0)
            }
            printf "\n"
        }
    }' "$res/table.csv" >"$res/sizes.csv"

# means.csv: every setting run with more than one seed, mean over its seeds, and the error of that
# mean against the mean of the reference setting over seeds 1, 2, 3 (the rows "reference seeds").
awk -F, '
    function abs(x) { return x < 0 ? -x : x }
    BEGIN { split("7 8 9 10 11 14", col, " ") }
    NR > 1 {
        g = ($1 == "seed" || ($1 == "strain_rate" && $4 == "ref")) ? "reference_seeds,0.25/s0.5/N1500" : $1 "," $2
        if (!(g in c)) order[++m] = g
        c[g]++; seeds[g] = seeds[g] (c[g] > 1 ? " " : "") $3
        for (j = 1; j <= 6; ++j) s[g, j] += $(col[j])
    }
    END {
        r = "reference_seeds,0.25/s0.5/N1500"
        print "knob,value,seeds,mean_wall_seconds,peak_q,eps_a_at_peak,residual_q,final_eps_v,broken_fraction," \
              "err_peak_q_pct,err_eps_a_at_peak_pct,err_residual_q_pct,err_final_eps_v_pct,err_broken_fraction_pct"
        for (i = 1; i <= m; ++i) {
            g = order[i]; if (c[g] < 2) continue
            printf "%s,%s,%.2f", g, seeds[g], s[g, 1] / c[g]
            for (j = 2; j <= 6; ++j) printf ",%.6g", s[g, j] / c[g]
            for (j = 2; j <= 6; ++j) printf ",%.2f", 100 * (s[g, j] / c[g] - s[r, j] / c[r]) / abs(s[r, j] / c[r])
            printf "\n"
        }
    }' "$res/table.csv" >"$res/means.csv"

# ---- picture: error against wall time ------------------------------------------------------------
# Two panels: |error in peak q| and the largest |error| of the five. x: wall seconds (log), y: error
# in % (log; the floor row holds anything below 0.1 %). One point per setting of the four knobs
# (seed 1), labelled with its value; the Pareto front as a dashed step line; the grey band is the
# spread of seeds 2 and 3 at the reference settings (a difference inside it is not resolved).
awk -F, -v refwall="$(awk '$1 == "reference" { print $5 }' "$data")" '
    function abs(x) { return x < 0 ? -x : x }
    function X(w) { return L + (log(w) / log(10) - x0) / (x1 - x0) * (R - L) }
    function Y(e) { if (e < ymin) e = ymin; return B - (log(e) / log(10) - y0) / (y1 - y0) * (B - T) }
    function panel(left, c, title, noise,   d, s, v, i, j, k, t, best, path, lab, dx, dy, anchor, yy, kv) {
        L = left; R = left + 520
        printf "<text x=\"%d\" y=\"%d\" text-anchor=\"middle\" font-size=\"15\" font-weight=\"bold\">%s</text>\n", (L + R) / 2, T - 10, title
        if (noise > 0)
            printf "<rect x=\"%d\" y=\"%.1f\" width=\"%d\" height=\"%.1f\" fill=\"#ddd\"/>\n", L, Y(noise), R - L, B - Y(noise)
        for (d = x0; d <= x1; ++d) for (s = 1; s <= 9; ++s) {
            v = s * 10 ^ d; if (log(v) / log(10) > x1 + 1e-9) break
            printf "<line x1=\"%.1f\" y1=\"%d\" x2=\"%.1f\" y2=\"%d\" stroke=\"%s\"/>\n", X(v), T, X(v), B, s == 1 ? "#999" : "#e4e4e4"
            if (s == 1 || s == 3) printf "<text x=\"%.1f\" y=\"%d\" text-anchor=\"middle\">%g</text>\n", X(v), B + 20, v
        }
        for (d = y0; d <= y1; ++d) for (s = 1; s <= 9; ++s) {
            v = s * 10 ^ d; if (log(v) / log(10) > y1 + 1e-9) break
            printf "<line x1=\"%d\" y1=\"%.1f\" x2=\"%d\" y2=\"%.1f\" stroke=\"%s\"/>\n", L, Y(v), R, Y(v), s == 1 ? "#999" : "#e4e4e4"
            if (s == 1 || s == 3) printf "<text x=\"%d\" y=\"%.1f\" text-anchor=\"end\">%s</text>\n", L - 6, Y(v) + 5, d == y0 && s == 1 ? "&lt;0.1" : sprintf("%g", v)
        }
        printf "<rect x=\"%d\" y=\"%d\" width=\"%d\" height=\"%d\" fill=\"none\" stroke=\"black\"/>\n", L, T, R - L, B - T
        if (noise > 0)
            printf "<text x=\"%d\" y=\"%.1f\" font-size=\"13\" fill=\"#333\">grey: seed spread at the reference, %.0f %%</text>\n", L + 8, B - 10, noise
        printf "<text x=\"%d\" y=\"%d\" text-anchor=\"middle\">wall time of the run, s (one core)</text>\n", (L + R) / 2, B + 42
        printf "<text transform=\"translate(%d,%d) rotate(-90)\" text-anchor=\"middle\">error against the reference, %%</text>\n", L - 48, (T + B) / 2
        for (i = 1; i <= n; ++i) idx[i] = i
        for (i = 2; i <= n; ++i) for (j = i; j > 1 && w[idx[j]] < w[idx[j - 1]]; --j) { t = idx[j]; idx[j] = idx[j - 1]; idx[j - 1] = t }
        best = 1e99; path = ""
        for (i = 1; i <= n; ++i) {
            k = idx[i]
            if (e[k, c] >= best) continue
            if (path != "") path = path sprintf(" L%.1f,%.1f", X(w[k]), Y(best))
            path = path sprintf("%s%.1f,%.1f", path == "" ? "M" : " L", X(w[k]), Y(e[k, c])); best = e[k, c]
        }
        path = path sprintf(" L%.1f,%.1f L%.1f,%.1f", X(refwall), Y(best), X(refwall), Y(ymin))
        printf "<path d=\"%s\" fill=\"none\" stroke=\"#ff7f0e\" stroke-width=\"2\" stroke-dasharray=\"6,4\"/>\n", path
        for (i = 1; i <= n; ++i) {
            printf "<circle cx=\"%.1f\" cy=\"%.1f\" r=\"6\" fill=\"%s\" stroke=\"black\"/>\n", X(w[i]), Y(e[i, c]), color[knob[i]]
            if (knob[i] == "strain_rate") { lab = val[i] " 1/s"; dx = 9; dy = -8; anchor = "start" }
            else if (knob[i] == "density_scaling") { lab = "F=" val[i]; dx = -9; dy = 17; anchor = "end" }
            else if (knob[i] == "dt_safety") { lab = "safety " val[i]; dx = 9; dy = 17; anchor = "start" }
            else if (knob[i] == "preset_fast") { lab = "fast preset"; dx = -10; dy = 5; anchor = "end" }
            else { lab = "N=" val[i]; dx = 9; dy = -8; anchor = "start" }
            printf "<text x=\"%.1f\" y=\"%.1f\" font-size=\"13\" text-anchor=\"%s\">%s</text>\n", X(w[i]) + dx, Y(e[i, c]) + dy, anchor, lab
        }
        printf "<polygon points=\"%.1f,%.1f %.1f,%.1f %.1f,%.1f %.1f,%.1f\" fill=\"black\"/>\n", X(refwall), Y(ymin) - 8, X(refwall) + 8, Y(ymin), X(refwall), Y(ymin) + 8, X(refwall) - 8, Y(ymin)
        printf "<text x=\"%.1f\" y=\"%.1f\" font-size=\"13\">reference</text>\n", X(refwall) + 10, Y(ymin) - 8
    }
    NR > 1 && $1 == "seed" { if (abs($17) > noise1) noise1 = abs($17); if ($23 > noise2) noise2 = $23 }
    NR > 1 && ($1 == "strain_rate" || $1 == "dt_safety" || $1 == "density_scaling" || $1 == "particles" || $1 == "preset_fast") &&
        $4 != "ref" && $3 == 1 && !($1 == "particles" && $2 == 1500) {
        ++n; knob[n] = $1; val[n] = $2; w[n] = $7; e[n, 1] = abs($17); e[n, 2] = $23
    }
    END {
        W = 1280; H = 700; T = 90; B = 560; ymin = 0.1
        x0 = 0; x1 = 3; y0 = -1; y1 = 3             # 1 s .. 1000 s, 0.1 % .. 1000 %
        color["strain_rate"] = "#1f77b4"; color["dt_safety"] = "#d62728"
        color["density_scaling"] = "#2ca02c"; color["particles"] = "#9467bd"; color["preset_fast"] = "#ffbf00"
        printf "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"%d\" height=\"%d\" font-family=\"sans-serif\" font-size=\"14\">\n", W, H
        printf "<rect width=\"100%%\" height=\"100%%\" fill=\"white\"/>\n"
        printf "<text x=\"%d\" y=\"28\" text-anchor=\"middle\" font-size=\"18\">Bonded biaxial test, 274 K / 10 MPa / 1 MPa, to 10 %% axial strain: error against cost</text>\n", W / 2
        printf "<text x=\"%d\" y=\"50\" text-anchor=\"middle\" font-size=\"13\">reference: 1,500 discs, 0.25 1/s, dt safety 0.5, F = 1, seed 1; one knob varied at a time (seed 1)</text>\n", W / 2
        panel(100, 1, "|error| in peak q", noise1)
        panel(730, 2, "largest |error| of the five quantities", noise2)
        split("strain_rate:strain rate (dt safety 0.5, F = 1)|dt_safety:dt safety (0.25 1/s)|density_scaling:density scaling F (0.25 1/s)|particles:particle count N (1 1/s)|preset_fast:--preset fast (400 discs, 0.5 1/s, safety 0.95)", lg, "|")
        for (i = 1; i <= 5; ++i) {
            split(lg[i], kv, ":"); xx = i <= 4 ? 100 + 300 * (i - 1) - (i > 2 ? 20 : 0) : 810; yy = i <= 4 ? H - 40 : H - 14
            printf "<circle cx=\"%d\" cy=\"%d\" r=\"6\" fill=\"%s\" stroke=\"black\"/><text x=\"%d\" y=\"%d\">%s</text>\n", xx, yy, color[kv[1]], xx + 12, yy + 5, kv[2]
        }
        printf "<line x1=\"%d\" y1=\"%d\" x2=\"%d\" y2=\"%d\" stroke=\"#ff7f0e\" stroke-width=\"2\" stroke-dasharray=\"6,4\"/><text x=\"%d\" y=\"%d\">Pareto front</text>\n", 100, H - 14, 130, H - 14, 136, H - 9
        printf "<rect x=\"%d\" y=\"%d\" width=\"24\" height=\"12\" fill=\"#ddd\"/><text x=\"%d\" y=\"%d\">spread of seeds 2 and 3 against seed 1 at the reference settings</text>\n", 280, H - 20, 310, H - 9
        print "</svg>"
    }' "$res/table.csv" >"$res/pareto.svg"
command -v rsvg-convert >/dev/null && rsvg-convert -o "$res/pareto.png" "$res/pareto.svg"

# ---- v2 summary (awk) ------------------------------------------------------------------------------
# One line per v2 row from summary.json (top-level keys, and inputs.height / inputs.strain_rate) and
# time.txt. A row whose run failed gets status "failed" and the last line of its run.log as notes.
extract2() {  # extract2 FOLDER-PATH RUN
    local cpu=-1
    [[ -f $1/time.txt ]] && cpu=$(awk 'NF == 3 { printf "%.1f", $2 + $3 }' "$1/time.txt")
    if [[ ! -f $1/summary.json ]]; then
        echo "$2 failed $cpu"
        return
    fi
    awk -v run="$2" -v cpu="$cpu" '
        /^  "[a-zA-Z_]+": / { key = $1; gsub(/[":]/, "", key); val = $2; gsub(/,$/, "", val); v[key] = val }
        /^    "(height|strain_rate)": / { key = $1; gsub(/[":]/, "", key); val = $2; gsub(/,$/, "", val); in_[key] = val }
        END {
            broken = v["broken_tension"] + v["broken_compression"] + v["broken_shear_tension"] + v["broken_shear_compression"]
            rb = ("neighbour_rebuilds" in v) ? v["neighbour_rebuilds"] : -1
            printf "%s ok %s %s %s %s %s %s %s %s %s %s %s %s %s %s %s %s %s\n", run, cpu, v["wall_seconds"], v["peak_q"],
                   v["eps_a_at_peak"], v["residual_q"], v["final_eps_v"], broken, v["bonds_initial"], v["steps"],
                   v["consolidation_steps"], v["consolidation_unbalanced_ratio"], rb, v["particles"], v["dt"],
                   in_["strain_rate"], in_["height"], v["consolidation_error"]
        }' "$1/summary.json"
}
data2=$res/.runs_v2.txt
: >"$data2"
for row in "${rows2[@]}"; do
    read -r knob value seed folder <<<"$row"
    [[ -d $res/$folder ]] || continue
    echo "$knob $value $seed $(extract2 "$res/$folder" "$folder")" >>"$data2"
done
# knobs.csv. Fields of .runs_v2.txt: 1 knob 2 value 3 seed 4 run 5 status 6 cpu_s 7 wall_s 8 peak_q
# 9 eps_a_at_peak 10 residual_q 11 final_eps_v 12 broken 13 bonds_initial 14 steps 15 consolidation_steps
# 16 consolidation_unbalanced 17 rebuilds 18 particles 19 dt_end 20 strain_rate 21 height
# 22 consolidation_error. cpu = user + sys of the process; rebuilds -1 where not counted (biaxial,
# float). Errors in % against ref_v2 as in table.csv (max_abs_err_pct: largest |error| of peak q,
# eps_a at peak, residual q, final eps_v and broken fraction); none for the particle-count rows.
awk -v dir="$res" '
    function err(x, r) { return r == 0 ? 0 : 100 * (x - r) / (r < 0 ? -r : r) }
    function abs(x) { return x < 0 ? -x : x }
    { line[NR] = $0 }
    $1 == "reference_v2" && $5 == "ok" { for (k = 1; k <= NF; ++k) ref[k] = $k; ref[23] = ref[12] / ref[13]; have = 1 }
    END {
        print "knob,value,seed,run,status,particles,steps,consolidation_steps,consolidation_unbalanced_ratio," \
              "consolidation_error,neighbour_rebuilds,cpu_seconds,wall_seconds,peak_q,eps_a_at_peak,residual_q,final_eps_v," \
              "broken_bonds,bonds_initial,broken_fraction,dt_end,platen_speed,err_peak_q_pct,err_eps_a_at_peak_pct," \
              "err_residual_q_pct,err_final_eps_v_pct,err_broken_fraction_pct,max_abs_err_pct,notes"
        for (n = 1; n <= NR; ++n) {
            split(line[n], f, " ")
            if (f[5] != "ok") {
                note = ""; cmd = "tail -n 1 \"" dir "/" f[4] "/run.log\" 2>/dev/null"
                cmd | getline note; close(cmd); gsub(/,/, ";", note)
                printf "%s,%s,%s,%s,failed,,,,,,,%s,,,,,,,,,,,,,,,,,%s\n", f[1], f[2], f[3], f[4], f[6], note
                continue
            }
            f[23] = f[12] / f[13]
            printf "%s,%s,%s,%s,ok,%s,%s,%s,%.3g,%.3g,%s,%s,%.1f,%.6g,%.6g,%.6g,%.6g,%d,%d,%.4f,%.4g,%.3g", f[1], f[2], f[3],
                   f[4], f[18], f[14], f[15], f[16], f[22], f[17], f[6], f[7], f[8], f[9], f[10], f[11], f[12], f[13], f[23],
                   f[19], f[20] * f[21]
            if (f[1] == "particles_v2" || f[1] == "reference_v2" || !have) { printf ",,,,,,,\n"; continue }
            for (k = 8; k <= 11; ++k) e[k] = err(f[k], ref[k])
            e[23] = err(f[23], ref[23])
            m = abs(e[23]); for (k = 8; k <= 11; ++k) if (abs(e[k]) > m) m = abs(e[k])
            printf ",%.2f,%.2f,%.2f,%.2f,%.2f,%.2f,\n", e[8], e[9], e[10], e[11], e[23], m
        }
    }' "$data2" >"$res/knobs.csv"
# sizes_v2.csv: the particle-count rows, mean and sample standard deviation over the seeds.
awk -F, '
    BEGIN {
        split("14 15 16 17 20 12 13", col, " ")
        split("peak_q eps_a_at_peak residual_q final_eps_v broken_fraction cpu_seconds wall_seconds", name, " ")
    }
    NR > 1 && $1 == "particles_v2" && $5 == "ok" {
        n = $2; c[n]++; seeds[n] = seeds[n] (c[n] > 1 ? " " : "") $3; v[n] += $22
        for (j = 1; j <= 7; ++j) { k = col[j]; s[n, j] += $k; s2[n, j] += $k * $k }
        if (!(n in seen)) { seen[n] = 1; order[++m] = n }
    }
    END {
        printf "particles,seeds,platen_speed"
        for (j = 1; j <= 7; ++j) printf ",%s_mean,%s_sd", name[j], name[j]
        printf "\n"
        for (i = 1; i <= m; ++i) {
            n = order[i]; printf "%s,%s,%.3g", n, seeds[n], v[n] / c[n]
            for (j = 1; j <= 7; ++j) {
                mu = s[n, j] / c[n]; var = c[n] > 1 ? (s2[n, j] - c[n] * mu * mu) / (c[n] - 1) : 0
                printf ",%.6g,%.3g", mu, (var > 0 ? sqrt(var) : 0)
            }
            printf "\n"
        }
    }' "$res/knobs.csv" >"$res/sizes_v2.csv"

echo "wrote $res/table.csv, $res/sizes.csv, $res/means.csv, $res/pareto.svg, $res/knobs.csv, $res/sizes_v2.csv"
column -s, -t <"$res/table.csv" 2>/dev/null | cut -c1-220 || cat "$res/table.csv"
column -s, -t <"$res/knobs.csv" 2>/dev/null | cut -c1-260 || cat "$res/knobs.csv"
if [[ -f $check/result.txt ]]; then cat "$check/result.txt"; fi
