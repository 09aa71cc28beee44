#!/usr/bin/env bash
# Tables of the calibration study from its run folders (docs/calibration.md):
#   <res>/runs.csv       one row per run: strength, softening, dilatancy, breakage curve, failure modes
#   <res>/halving.csv    one row per candidate, pressure and rate r whose r / 2 was run too: the
#                        quasi-static check (peak and residual within the tolerances of
#                        protocol/rate_check.hpp, from `convergence --tolerances`), on the peak q
#                        and on the bond peak (largest q within 1 % axial strain)
#   <res>/envelopes.csv  one row per candidate and rate: Mohr-Coulomb c and phi, peak and residual,
#                        from the confining pressures that were run
# usage: benchmarks/calibration/calibration_table.sh [results-dir]   (default out/calibration)
# environment: CONVERGENCE=path (default build/examples/convergence)
set -euo pipefail
if [[ ${1:-} == --help ]]; then sed -n '2,11p' "$0" | sed 's/^# \{0,1\}//'; exit 0; fi
root=$(cd "$(dirname "$0")/../.." && pwd)
res=${1:-out/calibration}
conv=${CONVERGENCE:-$root/build/examples/convergence}
[[ -x $conv ]] || { echo "calibration_table: $conv not found (cmake --build build --target convergence)" >&2; exit 2; }
read -r _ peak_tol _ residual_tol _ < <("$conv" --tolerances)

json_number() { sed -n "s/.*\"$2\": \([-0-9.eE+]*\).*/\1/p" "$1" | head -1; }
json_string() { sed -n "s/.*\"$2\": \"\([^\"]*\)\".*/\1/p" "$1" | head -1; }
json_array() { sed -n "s/.*\"$2\": \[\([^]]*\)\].*/\1/p" "$1" | head -1 | tr -d ' '; }

runs="$res/runs.csv"
echo "post_failure,thickness,order,particles,seed,confining_mpa,rate,bonds,kn_b_min,kn_b_max,dt,peak_q_kpa,eps_peak_pct,bond_peak_kpa,eps_bond_peak_pct,peak_over_unbonded,q_E_over_peak,residual_q_kpa,eps_v_B_pct,eps_v_E_pct,dilative_after_B,eps_A_pct,broken_A_pct,broken_B_pct,broken_E_pct,eps_max_rate_pct,modes_t_c_st_sc_pct,peak_in_ramp,steps,wall_s" > "$runs.tmp"
for s in "$res"/*/summary.json; do
    [ -f "$s" ] || continue
    dir=$(dirname "$s")
    bonded=$(sed -n 's/.*"bonds": \(true\|false\).*/\1/p' "$s" | head -1)
    [ "$bonded" = true ] || continue
    s3=$(json_number "$s" confining)
    rate=$(json_number "$s" strain_rate)
    seed=$(json_number "$s" seed)
    n=$(json_number "$s" particles)
    unb="$res/n${n}_seed${seed}_unbonded_s$(basename "$dir" | sed -n 's/.*_s\([0-9.e+-]*\)_r.*/\1/p')_r$(basename "$dir" | sed -n 's/.*_r\([0-9.e+-]*\)$/\1/p')/summary.json"
    unb_peak=""
    [ -f "$unb" ] && unb_peak=$(json_number "$unb" peak_q)
    states=$(json_string "$s" states)
    eps_states=$(json_array "$s" states_eps_a)
    eps_A=$(awk -v st="$states" -v e="$eps_states" 'BEGIN { split(e, v, ","); k = index(st, "A"); print k ? v[k] : -1 }')
    awk -F, -v post="$(json_string "$s" post_failure)" -v thick="$(json_string "$s" thickness)" \
        -v order="$(json_string "$s" bond_order)" -v n="$n" -v seed="$seed" -v s3="$s3" -v rate="$rate" \
        -v bonds="$(json_number "$s" bonds_initial)" -v knmin="$(json_number "$s" bond_stiffness_min)" \
        -v knmax="$(json_number "$s" bond_stiffness_max)" -v dt="$(json_number "$s" dt)" \
        -v peak="$(json_number "$s" peak_q)" -v epk="$(json_number "$s" eps_a_at_peak)" \
        -v resid="$(json_number "$s" residual_q)" -v unb="$unb_peak" -v epsA="$eps_A" \
        -v ramp="$(sed -n 's/.*"peak_in_ramp": \(true\|false\).*/\1/p' "$s" | head -1)" \
        -v steps="$(json_number "$s" steps)" -v wall="$(json_number "$s" wall_seconds)" '
        NR == 1 { next }
        {
            k = NR - 1; e[k] = $3; q[k] = $6; ev[k] = $7; intact[k] = $8; r[k] = $13
            if ($3 <= 0.01 && $6 > early) { early = $6; e_early = $3 }
            mt = $9; mc = $10; mst = $11; msc = $12
        }
        function at(x,    i) { for (i = 1; i <= k; ++i) if (e[i] + 1e-9 >= x) return i; return k }
        END {
            iB = at(epk); iE = at(0.1); iA = epsA >= 0 ? at(epsA) : 0
            # largest breakage rate, smoothed over 5 rows (5e-4 axial strain at the default interval)
            best = -1; ebest = 0
            for (i = 3; i <= k - 2; ++i) { m = (r[i-2] + r[i-1] + r[i] + r[i+1] + r[i+2]) / 5; if (m > best) { best = m; ebest = e[i] } }
            tot = mt + mc + mst + msc; if (tot == 0) tot = 1
            printf "%s,%s,%s,%d,%d,%.2f,%g,%d,%.3g,%.3g,%.3g,%.1f,%.3f,%.1f,%.3f,%s,%.3f,%.1f,%.3f,%.3f,%s,%s,%s,%.1f,%.1f,%.3f,%.0f/%.0f/%.0f/%.0f,%s,%d,%.0f\n",
                post, thick, order, n, seed, s3 / 1e6, rate, bonds, knmin, knmax, dt, peak / 1e3, 100 * epk, early / 1e3, 100 * e_early,
                unb != "" ? sprintf("%.2f", peak / unb) : "", q[iE] / peak, resid / 1e3, 100 * ev[iB], 100 * ev[iE],
                ev[iE] < ev[iB] ? "yes" : "no", iA ? sprintf("%.3f", 100 * e[iA]) : "", iA ? sprintf("%.1f", 100 * (bonds - intact[iA]) / bonds) : "",
                100 * (bonds - intact[iB]) / bonds, 100 * (bonds - intact[iE]) / bonds, 100 * ebest,
                100 * mt / tot, 100 * mc / tot, 100 * mst / tot, 100 * msc / tot, ramp, steps, wall
        }' "$dir/history.csv" >> "$runs.tmp"
done
mv "$runs.tmp" "$runs"

# Mohr-Coulomb (spec section 9): t = q / 2 against s = sigma_3 + q / 2, sin(phi) = slope,
# c = intercept / cos(phi); peak from peak q, residual from residual q. A fit needs two confining
# pressures or more: runs of one pressure (seeds, knobs) give no envelope.
env="$res/envelopes.csv"
echo "post_failure,thickness,order,particles,rate,pressures,c_peak_kpa,phi_peak_deg,c_residual_kpa,phi_residual_deg,c_residual_over_peak" > "$env"
awk -F, 'NR > 1 { key = $1 "," $2 "," $3 "," $4 "," $7; n[key]++; s3[key, n[key]] = $6 * 1e3; qp[key, n[key]] = $12; qr[key, n[key]] = $18
                  if (!((key, $6) in seen)) { seen[key, $6] = 1; distinct[key]++ } }
    function fit(key, which,    i, x, y, sx, sy, sxx, sxy, m, b, sn, phi) {
        sx = sy = sxx = sxy = 0
        for (i = 1; i <= n[key]; ++i) {
            y = (which == "p" ? qp[key, i] : qr[key, i]) / 2; x = s3[key, i] + y
            sx += x; sy += y; sxx += x * x; sxy += x * y
        }
        m = (n[key] * sxy - sx * sy) / (n[key] * sxx - sx * sx); b = (sy - m * sx) / n[key]
        sn = m; if (sn > 1) sn = 1; if (sn < -1) sn = -1
        phi = atan2(sn, sqrt(1 - sn * sn))
        fit_c = b / cos(phi); fit_phi = phi * 180 / 3.141592653589793
    }
    END {
        for (key in n) {
            if (distinct[key] < 2) continue
            fit(key, "p"); cp = fit_c; pp = fit_phi
            fit(key, "r"); printf "%s,%d,%.0f,%.1f,%.0f,%.1f,%.2f\n", key, n[key], cp, pp, fit_c, fit_phi, cp != 0 ? fit_c / cp : 0
        }
    }' "$runs" | sort >> "$env"
halv="$res/halving.csv"
echo "post_failure,thickness,order,particles,confining_mpa,rate,peak_kpa,peak_half_kpa,peak_change_pct,bond_peak_kpa,bond_peak_half_kpa,bond_peak_change_pct,residual_kpa,residual_half_kpa,residual_change_pct,passes" > "$halv"
awk -F, -v tp="$peak_tol" -v tr="$residual_tol" 'NR > 1 { key = $1 "," $2 "," $3 "," $4 "," $6; peak[key, $7] = $12; early[key, $7] = $14; resid[key, $7] = $18; rates[key] = rates[key] " " $7 }
    function ch(a, b) { return 100 * (a > b ? a - b : b - a) / b }
    END {
        for (key in rates) {
            n = split(rates[key], rs, " ")
            for (i = 1; i <= n; ++i) for (j = 1; j <= n; ++j) {
                if (rs[j] * 2 != rs[i]) continue
                r = rs[i]; h = rs[j]
                pc = ch(peak[key, r], peak[key, h]); bc = ch(early[key, r], early[key, h]); rc = ch(resid[key, r], resid[key, h])
                printf "%s,%g,%.1f,%.1f,%.1f,%.1f,%.1f,%.1f,%.1f,%.1f,%.1f,%s\n", key, r, peak[key, r], peak[key, h], pc,
                    early[key, r], early[key, h], bc, resid[key, r], resid[key, h], rc, (pc < 100 * tp && rc < 100 * tr) ? "yes" : "no"
            }
        }
    }' "$runs" | sort >> "$halv"
column -s, -t < "$runs"
echo
column -s, -t < "$halv"
echo
column -s, -t < "$env"
