#!/usr/bin/env bash
# Scaling of the step cost with the particle count and the coordination number (issue 5, item 3).
#
#   bash benchmarks/scaling/run_scaling.sh              # build, run the sweep, write CSV + pictures
#   SUMMARY_ONLY=1 bash benchmarks/scaling/run_scaling.sh   # only redraw from the CSV
#
# Knobs (environment): BUILD (build), PASSES (3: the whole sweep is run PASSES times, one
# pass after the other, so a burst of load on the shared machine hits one pass, not one policy),
# REPEATS (5 timed repeats per run), TARGET_S (0.25 s per repeat),
# WARMUP (100 steps), TOUCHING (3: static touching contacts per disc of the size sweep),
# TILES ("1 2 5 10 20 50 100"), BRUTE_TILES ("1 2 5 10 20"), COORD_TILES (10),
# COORD_TARGETS ("1.5 2 2.5 3 3.5 4"), SEED (1).
#
# The packings: one 1,000-disc specimen from the library's generator (generate_specimen,
# multi-layer compaction, e_p = 0.27, seed SEED), tiled K times side by side (`scaling tile`), so
# every size has the same structure per disc; each run compresses it affinely to TOUCHING static
# touching contacts per disc (the generated packing itself is unjammed: 0.02 touching per disc).
# Packings are cached in benchmarks/results/packing_scaling_*.txt (ignored by git).
#
# Writes benchmarks/results/scaling_raw.csv (one row per run and pass: the program's row, the
# 1-minute load average when the run started, the pass), benchmarks/results/scaling.csv (one row per
# study, policy and size: the median over passes of the runs' median time per step, its min and max
# over passes, the other columns averaged over passes), docs/scaling.svg and, when rsvg-convert is
# installed, docs/scaling.png, and prints the fitted slopes. awk only.
set -euo pipefail
source "$(dirname "$0")/../common/script_help.sh" "$@"
cd "$(dirname "$0")/../.."
BUILD=${BUILD:-build}
PASSES=${PASSES:-3}
REPEATS=${REPEATS:-5}
TARGET_S=${TARGET_S:-0.25}
WARMUP=${WARMUP:-100}
TOUCHING=${TOUCHING:-3}
TILES=${TILES:-"1 2 5 10 20 50 100"}
BRUTE_TILES=${BRUTE_TILES:-"1 2 5 10 20"}
COORD_TILES=${COORD_TILES:-10}
COORD_TARGETS=${COORD_TARGETS:-"1.5 2 2.5 3 3.5 4"}
SEED=${SEED:-1}
RES=benchmarks/results
CSV=$RES/scaling.csv
RAW=$RES/scaling_raw.csv
BIN=$BUILD/benchmarks/scaling

if [[ -z "${SUMMARY_ONLY:-}" ]]; then
    [[ -d $BUILD ]] || cmake -S . -B "$BUILD" -DCMAKE_BUILD_TYPE=Release >/dev/null
    cmake --build "$BUILD" --target scaling -j2 >/dev/null
    mkdir -p "$RES"
    base=$RES/packing_scaling_1000_seed$SEED.txt
    [[ -f $base ]] || "$BIN" pack 1000 "$SEED" "$base"
    for k in $TILES $COORD_TILES; do
        f=$RES/packing_scaling_tile${k}_seed$SEED.txt
        [[ -f $f ]] || "$BIN" tile "$base" "$k" "$f"
    done
    echo "uptime before: $(uptime)"
    echo "study,policy,discs,scale,touching_target,repeats,steps_per_repeat,median_s_per_step,min_s_per_step,max_s_per_step,rows_per_disc,touching_per_disc,overlap_over_r,rebuilds_per_step,dt,load1,pass" >"$RAW"
    run() {  # pass study tiles policy touching
        local load row
        load=$(cut -d' ' -f1 /proc/loadavg)
        row=$(OMP_NUM_THREADS=1 "$BIN" run "$2" "$RES/packing_scaling_tile${3}_seed$SEED.txt" "$4" "$5" \
              "$REPEATS" "$TARGET_S" "$WARMUP")
        echo "$row,$load,$1" | tee -a "$RAW"
    }
    for pass in $(seq 1 "$PASSES"); do
        for k in $TILES; do
            for policy in verlet cells; do run "$pass" size "$k" "$policy" "$TOUCHING"; done
            for b in $BRUTE_TILES; do [[ $b == "$k" ]] && run "$pass" size "$k" brute "$TOUCHING"; done
        done
        for t in $COORD_TARGETS; do
            for policy in verlet cells; do run "$pass" coord "$COORD_TILES" "$policy" "$t"; done
        done
        echo "uptime after pass $pass: $(uptime)"
    done
fi

# ---- summary over passes -------------------------------------------------------------------------
awk -F, 'NR == 1 { next }
    {
        key = $1 "," $2 "," $3 "," $5
        if (!(key in n)) order[++keys] = key
        k = ++n[key]; t[key, k] = $8
        for (c = 11; c <= 16; c++) sum[key, c] += $c
        scale[key] = $4
    }
    END {
        print "study,policy,discs,touching_target,scale,passes,median_s_per_step,min_pass_s_per_step,max_pass_s_per_step,rows_per_disc,touching_per_disc,overlap_over_r,rebuilds_per_step,dt,load1"
        for (q = 1; q <= keys; q++) {
            key = order[q]; m = n[key]
            for (i = 1; i <= m; i++) v[i] = t[key, i]
            for (i = 2; i <= m; i++) { x = v[i]; j = i - 1; while (j >= 1 && v[j] > x) { v[j + 1] = v[j]; j-- } v[j + 1] = x }
            med = m % 2 ? v[(m + 1) / 2] : 0.5 * (v[m / 2] + v[m / 2 + 1])
            split(key, f, ",")
            printf "%s,%s,%s,%s,%s,%d,%.6e,%.6e,%.6e", f[1], f[2], f[3], f[4], scale[key], m, med, v[1], v[m]
            for (c = 11; c <= 16; c++) printf ",%.4g", sum[key, c] / m
            printf "\n"
        }
    }' "$RAW" >"$CSV"

# ---- fitted slopes: least squares of log10(time per step) on log10(N), per policy --------------
fit_sizes() {  # smallest N included
    awk -F, -v nmin="$1" 'NR > 1 && $1 == "size" && $3 >= nmin {
            p = $2; x = log($3) / log(10); y = log($7) / log(10)
            n[p]++; sx[p] += x; sy[p] += y; sxx[p] += x * x; sxy[p] += x * y
            if (!(p in lo) || $3 < lo[p]) lo[p] = $3
            if (!(p in hi) || $3 > hi[p]) hi[p] = $3
        }
        END {
            for (p in n) if (n[p] > 1) {
                b = (n[p] * sxy[p] - sx[p] * sy[p]) / (n[p] * sxx[p] - sx[p] * sx[p])
                printf "slope %s: %.3f (log-log least squares, %d sizes, N = %d to %d)\n", p, b, n[p], lo[p], hi[p]
            }
        }' "$CSV" | sort
}
fit_sizes 0
fit_sizes 10000
# Linear fit of time per step on touching contacts per disc (coordination sweep).
awk -F, 'NR > 1 && $1 == "coord" {
        p = $2; x = $11; y = $7
        n[p]++; sx[p] += x; sy[p] += y; sxx[p] += x * x; sxy[p] += x * y
    }
    END {
        for (p in n) {
            b = (n[p] * sxy[p] - sx[p] * sy[p]) / (n[p] * sxx[p] - sx[p] * sx[p]); a = (sy[p] - b * sx[p]) / n[p]
            printf "coordination %s: time per step = %.4g s + %.4g s per touching contact per disc (%.1f %% of the intercept per unit)\n", p, a, b, 100 * b / a
        }
    }' "$CSV" | sort

# ---- picture: two panels, awk-written SVG --------------------------------------------------------
awk -F, '
    function lx(v) { return L + (log(v) / log(10) - x0) / (x1 - x0) * PW }
    function ly(v) { return T + PH - (log(v) / log(10) - y0) / (y1 - y0) * PH }
    function cx(v) { return L2 + (v - c0) / (c1 - c0) * PW }
    function cy(v) { return T + PH - (log(v) / log(10) - d0) / (d1 - d0) * PH }
    NR > 1 && $1 == "size"  { ns++; sp[ns] = $2; sn[ns] = $3; st[ns] = $7; slo[ns] = $8; shi[ns] = $9; passes = $6; load += $15; nl++ }
    NR > 1 && $1 == "coord" { nc++; cp[nc] = $2; cz[nc] = $11; ct[nc] = $7; clo[nc] = $8; chi[nc] = $9; cN = $3; load += $15; nl++ }
    END {
        W = 1200; H = 520; L = 90; T = 50; PW = 440; PH = 380; L2 = L + PW + 150
        colour["brute"] = "#d62728"; colour["cells"] = "#1f77b4"; colour["verlet"] = "#2ca02c"
        name["brute"] = "brute force O(N^2), skin 0"; name["cells"] = "linked cells, skin 0"; name["verlet"] = "Verlet list, skin 1 mm"
        x0 = 2.5; x1 = 5.5; y0 = -5; y1 = 0
        printf "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"%d\" height=\"%d\" font-family=\"sans-serif\" font-size=\"14\">\n", W, H
        print "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>"
        # left panel frame, decades
        printf "<rect x=\"%d\" y=\"%d\" width=\"%d\" height=\"%d\" fill=\"none\" stroke=\"black\"/>\n", L, T, PW, PH
        for (e = 3; e <= 5; e++) {
            printf "<line x1=\"%.1f\" y1=\"%d\" x2=\"%.1f\" y2=\"%d\" stroke=\"#ddd\"/>\n", lx(10^e), T, lx(10^e), T + PH
            printf "<text x=\"%.1f\" y=\"%d\" text-anchor=\"middle\">1e%d</text>\n", lx(10^e), T + PH + 20, e
        }
        for (e = -5; e <= 0; e++) {
            printf "<line x1=\"%d\" y1=\"%.1f\" x2=\"%d\" y2=\"%.1f\" stroke=\"#ddd\"/>\n", L, ly(10^e), L + PW, ly(10^e)
            printf "<text x=\"%d\" y=\"%.1f\" text-anchor=\"end\">1e%d</text>\n", L - 6, ly(10^e) + 5, e
        }
        printf "<text x=\"%d\" y=\"%d\" text-anchor=\"middle\">particles N</text>\n", L + PW / 2, T + PH + 42
        printf "<text transform=\"translate(%d,%d) rotate(-90)\" text-anchor=\"middle\">time per step (s), median, 1 thread</text>\n", L - 55, T + PH / 2
        printf "<text x=\"%d\" y=\"%d\" text-anchor=\"middle\" font-weight=\"bold\">frictional scene: cost against N</text>\n", L + PW / 2, T - 15
        # reference slopes 1 and 2 through the first point of the Verlet and brute-force series
        for (k = 1; k <= ns; k++) {
            if (sp[k] == "verlet" && !(v1)) { v1 = 1; vn = sn[k]; vt = st[k] }
            if (sp[k] == "brute" && !(b1)) { b1 = 1; bn = sn[k]; bt = st[k] }
        }
        if (v1) printf "<line x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\" stroke=\"grey\" stroke-dasharray=\"6,4\"/><text x=\"%.1f\" y=\"%.1f\" fill=\"grey\">slope 1</text>\n", lx(vn), ly(vt / 2), lx(1.2e5), ly(vt / 2 * 1.2e5 / vn), lx(1.2e5) - 50, ly(vt / 2 * 1.2e5 / vn) + 22
        if (b1) printf "<line x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\" stroke=\"grey\" stroke-dasharray=\"2,3\"/><text x=\"%.1f\" y=\"%.1f\" fill=\"grey\">slope 2</text>\n", lx(bn), ly(bt * 2), lx(bn * sqrt(0.5 / bt)), ly(1), lx(bn * sqrt(0.5 / bt)) + 4, ly(1) + 16
        split("brute cells verlet", order, " ")
        for (o = 1; o <= 3; o++) {
            p = order[o]; path = ""
            for (k = 1; k <= ns; k++) if (sp[k] == p) {
                path = path sprintf("%s%.1f,%.1f", path == "" ? "M" : " L", lx(sn[k]), ly(st[k]))
                printf "<line x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\" stroke=\"%s\"/>\n", lx(sn[k]), ly(slo[k]), lx(sn[k]), ly(shi[k]), colour[p]
                printf "<circle cx=\"%.1f\" cy=\"%.1f\" r=\"4\" fill=\"%s\"/>\n", lx(sn[k]), ly(st[k]), colour[p]
            }
            if (path != "") printf "<path d=\"%s\" fill=\"none\" stroke=\"%s\" stroke-width=\"2\"/>\n", path, colour[p]
            printf "<rect x=\"%d\" y=\"%d\" width=\"14\" height=\"4\" fill=\"%s\"/><text x=\"%d\" y=\"%d\">%s</text>\n", L + 12, T + 14 + 20 * o, colour[p], L + 32, T + 20 + 20 * o, name[p]
        }
        # right panel: time per step against touching contacts per disc at fixed N (linear axes)
        c0 = 0; c1 = 5; d0 = -5; d1 = -1  # log10 of seconds: 10 us to 100 ms
        printf "<rect x=\"%d\" y=\"%d\" width=\"%d\" height=\"%d\" fill=\"none\" stroke=\"black\"/>\n", L2, T, PW, PH
        for (z = 0; z <= 5; z++) printf "<line x1=\"%.1f\" y1=\"%d\" x2=\"%.1f\" y2=\"%d\" stroke=\"#ddd\"/><text x=\"%.1f\" y=\"%d\" text-anchor=\"middle\">%d</text>\n", cx(z), T, cx(z), T + PH, cx(z), T + PH + 20, z
        for (e = -5; e <= -1; e++) printf "<line x1=\"%d\" y1=\"%.1f\" x2=\"%d\" y2=\"%.1f\" stroke=\"#ddd\"/><text x=\"%d\" y=\"%.1f\" text-anchor=\"end\">1e%d</text>\n", L2, cy(10^e), L2 + PW, cy(10^e), L2 - 6, cy(10^e) + 5, e
        printf "<text x=\"%d\" y=\"%d\" text-anchor=\"middle\">touching contacts per disc (mean during the timed steps)</text>\n", L2 + PW / 2, T + PH + 42
        printf "<text transform=\"translate(%d,%d) rotate(-90)\" text-anchor=\"middle\">time per step (s), median, 1 thread</text>\n", L2 - 55, T + PH / 2
        printf "<text x=\"%d\" y=\"%d\" text-anchor=\"middle\" font-weight=\"bold\">cost against coordination, N = %d</text>\n", L2 + PW / 2, T - 15, cN
        split("cells verlet", order2, " ")
        for (o = 1; o <= 2; o++) {
            p = order2[o]; path = ""
            for (k = 1; k <= nc; k++) if (cp[k] == p) {
                path = path sprintf("%s%.1f,%.1f", path == "" ? "M" : " L", cx(cz[k]), cy(ct[k]))
                printf "<line x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\" stroke=\"%s\"/>\n", cx(cz[k]), cy(clo[k]), cx(cz[k]), cy(chi[k]), colour[p]
                printf "<circle cx=\"%.1f\" cy=\"%.1f\" r=\"4\" fill=\"%s\"/>\n", cx(cz[k]), cy(ct[k]), colour[p]
            }
            if (path != "") printf "<path d=\"%s\" fill=\"none\" stroke=\"%s\" stroke-width=\"2\"/>\n", path, colour[p]
            printf "<rect x=\"%d\" y=\"%d\" width=\"14\" height=\"4\" fill=\"%s\"/><text x=\"%d\" y=\"%d\">%s</text>\n", L2 + 12, T + 14 + 20 * o, colour[p], L2 + 32, T + 20 + 20 * o, name[p]
        }
        printf "<text x=\"%d\" y=\"%d\" font-size=\"12\" fill=\"#555\">Points: median over %d passes of the median of 5 timed repeats; bars: lowest and highest pass. Mean 1-minute load average %.1f on 2 cores.</text>\n", L, H - 12, passes, load / nl
        print "</svg>"
    }' "$CSV" >docs/scaling.svg
command -v rsvg-convert >/dev/null && rsvg-convert -o docs/scaling.png docs/scaling.svg
echo "wrote $CSV, docs/scaling.svg$(command -v rsvg-convert >/dev/null && echo ', docs/scaling.png')"
