// The source's findings (spec section 10) as one scorecard over a set of biaxial result folders:
// each finding with its measure, its threshold, met or not, and the seed scatter where there are
// seeds. What calibrates the bond law's open choices (docs/calibration.md) and what the study report
// judges its runs by (docs/study.md); thresholds are ours and are printed beside each verdict.
//
// Cold path: plain functions over values read from the folders (result_folder.hpp).
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <initializer_list>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <tuple>
#include <vector>

#include <fmt/format.h>

#include "mhbs/measure/mohr_coulomb.hpp"
#include "mhbs/measure/residual_strength.hpp"
#include "mhbs/measure/result_folder.hpp"

namespace mhbs::measure {

inline constexpr double scorecard_nan = std::numeric_limits<double>::quiet_NaN();

/// One biaxial run as the scorecard reads it.
struct scored_run {
    std::string dir;
    std::string settings;  // the bond law's choices and phase policy: one candidate's runs share it
    int seed = 0;
    long long particles = 0;
    double temperature = 0, water_pressure = 0, confining = 0;
    double peak_q = 0, eps_a_at_peak = 0, residual_q = scorecard_nan, final_eps_v = scorecard_nan;
    std::int64_t bonds_initial = 0;
    std::array<double, 4> broken{};  // tension, compression, shear-tension, shear-compression
    std::vector<strain_and_q> rows;  // history: eps_a, q
    std::vector<double> eps_v, intact;  // history, beside rows
    std::vector<std::array<double, 4>> broken_rows;  // history's broken counts per mode, beside rows (empty: not in the file)
    std::string states;
    std::vector<double> states_eps_a;
    // From localization/bands.json (absent: type -1, NaN).
    int band_type = -1;
    int band_criteria = -1;  // how many of the four criteria found the band that the most found
    double in_band = scorecard_nan, void_in = scorecard_nan, void_out = scorecard_nan;
    double omega_in = scorecard_nan, omega_out = scorecard_nan;
};

inline constexpr std::array<const char*, 4> failure_mode_names{"tension", "compression", "shear-tension",
                                                               "shear-compression"};

/// What one run shows of the single-test findings.
struct run_measures {
    double softening = scorecard_nan;            // 1 - residual q / peak q
    double dilation_after_peak = scorecard_nan;  // eps_v(peak) - eps_v(end): > 0 dilated after the peak
    double broken_at_a = scorecard_nan, eps_a_at_a = scorecard_nan;  // share of the bonds broken by A
    bool a_after_peak = false;                   // A was found only after B: not resolved
    double rate_peak_eps = scorecard_nan;        // where dN/d eps_a is largest
    double rate_q_correlation = scorecard_nan;   // of dN/d eps_a with q
    int dominant_mode = -1;                      // index into failure_mode_names; -1 no bond broke
    double dominant_share = scorecard_nan;
};

namespace detail {

/// A whole number read from JSON (null, NaN or beyond range: `fallback`), cast without UB.
[[nodiscard]] inline long long whole_number(std::optional<double> v, long long fallback) {
    return v && std::isfinite(*v) && std::abs(*v) < 9.0e18 ? (long long)*v : fallback;
}

[[nodiscard]] inline double interpolate(const std::vector<double>& xs, const std::vector<double>& ys, double x) {
    for (std::size_t k = 1; k < xs.size(); ++k)
        if (xs[k] >= x) {
            const double t = xs[k] > xs[k - 1] ? (x - xs[k - 1]) / (xs[k] - xs[k - 1]) : 1.0;
            return ys[k - 1] + t * (ys[k] - ys[k - 1]);
        }
    return ys.empty() ? scorecard_nan : ys.back();
}

[[nodiscard]] inline double correlation(const std::vector<double>& x, const std::vector<double>& y) {
    const std::size_t n = x.size();
    if (n < 3) return scorecard_nan;
    double mx = 0, my = 0;
    for (std::size_t k = 0; k < n; ++k) mx += x[k] / double(n), my += y[k] / double(n);
    double sxy = 0, sxx = 0, syy = 0;
    for (std::size_t k = 0; k < n; ++k) {
        sxy += (x[k] - mx) * (y[k] - my);
        sxx += (x[k] - mx) * (x[k] - mx);
        syy += (y[k] - my) * (y[k] - my);
    }
    return sxx > 0 && syy > 0 ? sxy / std::sqrt(sxx * syy) : scorecard_nan;
}

}  // namespace detail

[[nodiscard]] inline run_measures measure_run(const scored_run& r) {
    run_measures m;
    if (r.peak_q > 0 && std::isfinite(r.residual_q)) m.softening = 1 - r.residual_q / r.peak_q;
    std::vector<double> eps, q;
    for (const auto& row : r.rows) eps.push_back(row.eps_a), q.push_back(row.q);
    if (eps.size() > 2 && r.eps_v.size() == eps.size() && std::isfinite(r.final_eps_v))
        m.dilation_after_peak = detail::interpolate(eps, r.eps_v, r.eps_a_at_peak) - r.final_eps_v;
    const double b0 = r.intact.empty() ? 0.0 : r.intact.front();
    if (b0 > 0 && r.intact.size() == eps.size()) {
        const auto a = r.states.find('A');
        if (a != std::string::npos && a < r.states_eps_a.size()) {
            m.eps_a_at_a = r.states_eps_a[a];
            m.broken_at_a = 1 - detail::interpolate(eps, r.intact, m.eps_a_at_a) / b0;
            m.a_after_peak = m.eps_a_at_a > r.eps_a_at_peak;
        }
        // dN/d eps_a between rows (share of the bonds per unit strain), q at the same midpoints.
        std::vector<double> mids, rates, q_mid;
        for (std::size_t k = 1; k < eps.size(); ++k)
            if (eps[k] > eps[k - 1]) {
                mids.push_back(0.5 * (eps[k] + eps[k - 1]));
                rates.push_back((r.intact[k - 1] - r.intact[k]) / b0 / (eps[k] - eps[k - 1]));
                q_mid.push_back(detail::interpolate(eps, q, mids.back()));
            }
        if (!rates.empty()) {
            m.rate_peak_eps = mids[std::size_t(std::max_element(rates.begin(), rates.end()) - rates.begin())];
            m.rate_q_correlation = detail::correlation(rates, q_mid);
        }
    }
    double total = 0;
    for (double b : r.broken) total += b;
    if (total > 0) {
        m.dominant_mode = int(std::max_element(r.broken.begin(), r.broken.end()) - r.broken.begin());
        m.dominant_share = r.broken[std::size_t(m.dominant_mode)] / total;
    }
    return m;
}

/// Which modes the shear broke bonds in, before and after the peak: the bonded cascade against
/// what follows it (the source's mode finding is about the whole test; this says which part of the
/// test sets the mix).
struct mode_split {
    double to_peak = scorecard_nan, after_peak = scorecard_nan;  // bonds broken in shear, as shares of those formed
    std::array<double, 4> to_peak_mix{}, after_peak_mix{};      // shares of those broken in each mode (NaN: none broke)
};

/// From the history's per-mode counts: the first row (the end of the consolidation) to the peak's
/// row, and the peak's row to the last. No per-mode history or no bonds: all NaN.
[[nodiscard]] inline mode_split split_modes_at_peak(const scored_run& r) {
    mode_split m;
    m.to_peak_mix.fill(scorecard_nan);
    m.after_peak_mix.fill(scorecard_nan);
    if (r.bonds_initial <= 0 || r.broken_rows.size() != r.rows.size() || r.rows.empty()) return m;
    std::size_t peak = 0;
    while (peak + 1 < r.rows.size() && r.rows[peak].eps_a < r.eps_a_at_peak - 1e-12) ++peak;
    const auto part = [&](std::size_t from, std::size_t to, double& share, std::array<double, 4>& mix) {
        double total = 0;
        for (std::size_t k = 0; k < 4; ++k) total += r.broken_rows[to][k] - r.broken_rows[from][k];
        share = total / double(r.bonds_initial);
        if (total > 0)
            for (std::size_t k = 0; k < 4; ++k) mix[k] = (r.broken_rows[to][k] - r.broken_rows[from][k]) / total;
    };
    part(0, peak, m.to_peak, m.to_peak_mix);
    part(peak, r.rows.size() - 1, m.after_peak, m.after_peak_mix);
    return m;
}

/// The run in `dir`: summary.json and history.csv, and localization/bands.json where present.
[[nodiscard]] inline scored_run read_scored_run(const std::string& dir) {
    scored_run r;
    r.dir = dir;
    const std::string text = detail::read_text(dir + "/summary.json");
    const biaxial_summary s = read_biaxial_summary(dir);  // the decided residual, also of old folders
    r.temperature = s.temperature;
    r.water_pressure = s.water_pressure;
    r.confining = s.confining;
    r.peak_q = s.peak_q;
    r.eps_a_at_peak = s.eps_a_at_peak;
    r.residual_q = s.residual_q;
    r.states = s.states;
    r.states_eps_a = s.states_eps_a;
    r.seed = int(detail::whole_number(json_number(text, "inputs.seed"), 0));
    r.particles = detail::whole_number(json_number(text, "particles"), 0);
    // `"bonds": false` marks an unbonded run (--no-bonds); older summaries without the key had bonds.
    const std::size_t at = json_value_position(text, "inputs.bonds");
    const bool bonds = at == std::string::npos || text.find_first_not_of(" \t\r\n", at) == text.find("true", at);
    r.settings = bonds ? fmt::format("phase {}, post-failure {}, thickness {}, l_min {:g} m, bond order {}",
                                     json_string(text, "inputs.phase").value_or("?"),
                                     json_string(text, "inputs.post_failure").value_or("?"),
                                     json_string(text, "inputs.thickness").value_or("?"),
                                     json_number(text, "inputs.l_min").value_or(scorecard_nan),
                                     json_string(text, "inputs.bond_order").value_or("?"))
                       : std::string("no bonds");
    r.bonds_initial = detail::whole_number(json_number(text, "bonds_initial"), 0);
    r.final_eps_v = json_number(text, "final_eps_v").value_or(scorecard_nan);
    static constexpr std::array<const char*, 4> keys{"broken_tension", "broken_compression", "broken_shear_tension",
                                                     "broken_shear_compression"};
    for (std::size_t k = 0; k < keys.size(); ++k) r.broken[k] = json_number(text, keys[k]).value_or(0);
    std::vector<std::string> columns{"step", "time", "eps_a", "sigma_1", "sigma_3", "q", "eps_v", "bonds_intact"};
    // The per-mode counts follow in every history mhbs writes; a hand-made one may stop before them.
    const std::string history = dir + "/history.csv";
    std::vector<std::string> with_modes = columns;
    with_modes.insert(with_modes.end(), keys.begin(), keys.end());
    if (detail::has_header(history, with_modes)) columns = with_modes;
    for (const auto& row : detail::read_numeric_csv(history, columns)) {
        r.rows.push_back({row[2], row[5]});
        r.eps_v.push_back(row[6]);
        r.intact.push_back(row[7]);
        if (row.size() == 12) r.broken_rows.push_back({row[8], row[9], row[10], row[11]});
    }
    const std::string bands_file = dir + "/localization/bands.json";
    if (std::filesystem::exists(bands_file)) {
        const std::string b = detail::read_text(bands_file);
        // The band at E, or at the latest state analysed before it (a screen to 6 % ends at D).
        for (const char* state : {"E", "D", "C"})
            if (const auto t = json_number(b, fmt::format("results.{}.since_O.average.type", state)); t && std::isfinite(*t)) {
                r.band_type = int(detail::whole_number(t, -1));
                for (int k = 1; k <= 9; ++k)
                    r.band_criteria = std::max(r.band_criteria, int(detail::whole_number(json_number(
                        b, fmt::format("results.{}.since_O.average.band_{}.criteria", state, k)), -1)));
                r.in_band = json_number(b, fmt::format("breakage_since_B_in_band.{}.fraction_inside", state))
                                .value_or(scorecard_nan);
                break;
            }
        const auto vi0 = json_number(b, "evolution.inside.void_ratio_start"), vi1 = json_number(b, "evolution.inside.void_ratio_end");
        const auto vo0 = json_number(b, "evolution.outside.void_ratio_start"), vo1 = json_number(b, "evolution.outside.void_ratio_end");
        if (vi0 && vi1) r.void_in = *vi1 - *vi0;
        if (vo0 && vo1) r.void_out = *vo1 - *vo0;
        r.omega_in = json_number(b, "evolution.inside.omega_end").value_or(scorecard_nan);
        r.omega_out = json_number(b, "evolution.outside.omega_end").value_or(scorecard_nan);
    }
    return r;
}

/// Every folder holding summary.json at or below each of `roots`, sorted; a root that does not
/// exist is an error naming it.
[[nodiscard]] inline std::vector<std::string> find_run_folders(const std::vector<std::string>& roots) {
    std::vector<std::string> out;
    for (const auto& root : roots) {
        if (!std::filesystem::is_directory(root))
            throw invalid_parameter("result folder", fmt::format("'{}' is not a folder", root));
        if (std::filesystem::exists(root + "/summary.json")) out.push_back(root);
        for (const auto& e : std::filesystem::recursive_directory_iterator(root))
            if (e.is_regular_file() && e.path().filename() == "summary.json" && e.path().parent_path() != root &&
                e.path().parent_path().filename() != "localization")
                out.push_back(e.path().parent_path().string());
    }
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
    return out;
}

/// A (T, sigma_w) condition's Mohr-Coulomb fits, one per seed.
struct condition_envelope {
    double temperature = 0, water_pressure = 0;
    std::vector<int> seeds;
    std::vector<double> c_peak, phi_peak, c_residual, phi_residual;  // per seed
};

/// Mean and half the range over seeds (half range 0 with one seed; NaN with none).
struct seed_spread {
    double mean = scorecard_nan, half_range = 0;
    std::size_t n = 0;
};

[[nodiscard]] inline seed_spread spread(const std::vector<double>& v) {
    seed_spread s;
    double lo = INFINITY, hi = -INFINITY, sum = 0;
    for (double x : v)
        if (std::isfinite(x)) sum += x, ++s.n, lo = std::min(lo, x), hi = std::max(hi, x);
    if (s.n) s.mean = sum / double(s.n), s.half_range = 0.5 * (hi - lo);
    return s;
}

/// The fits per (T, sigma_w) and seed over the confining pressures of that seed's runs (at least two
/// distinct ones; a seed with fewer is left out).
[[nodiscard]] inline std::vector<condition_envelope> fit_envelopes(const std::vector<scored_run>& runs) {
    // A specimen is a seed at a size: the same seed at another size is another specimen.
    std::map<std::tuple<double, double, int, long long>, std::vector<const scored_run*>> groups;
    for (const auto& r : runs) groups[{r.temperature, r.water_pressure, r.seed, r.particles}].push_back(&r);
    std::map<std::pair<double, double>, condition_envelope> by_condition;
    for (const auto& [key, g] : groups) {
        std::vector<double> s3, s1p, s1r;
        for (const auto* r : g)
            if (std::isfinite(r->residual_q)) {
                s3.push_back(r->confining);
                s1p.push_back(r->confining + r->peak_q);
                s1r.push_back(r->confining + r->residual_q);
            }
        std::vector<double> distinct = s3;
        std::sort(distinct.begin(), distinct.end());
        if (std::unique(distinct.begin(), distinct.end()) - distinct.begin() < 2) continue;
        auto& e = by_condition[{std::get<0>(key), std::get<1>(key)}];
        e.temperature = std::get<0>(key);
        e.water_pressure = std::get<1>(key);
        e.seeds.push_back(std::get<2>(key));
        auto fit = [&](const std::vector<double>& s1, std::vector<double>& c, std::vector<double>& phi) {
            try {
                const auto f = fit_mohr_coulomb(s1, s3);
                c.push_back(f.cohesion);
                phi.push_back(f.phi_deg);
            } catch (const invalid_parameter&) {
                c.push_back(scorecard_nan);
                phi.push_back(scorecard_nan);
            }
        };
        fit(s1p, e.c_peak, e.phi_peak);
        fit(s1r, e.c_residual, e.phi_residual);
    }
    std::vector<condition_envelope> out;
    for (auto& [k, e] : by_condition) out.push_back(std::move(e));
    return out;
}

enum class verdict { met, partly, not_met, within_scatter, not_measured };

[[nodiscard]] inline const char* verdict_name(verdict v) {
    switch (v) {
        case verdict::met: return "met";
        case verdict::partly: return "partly";
        case verdict::not_met: return "not met";
        case verdict::within_scatter: return "within the seed scatter";
        case verdict::not_measured: return "not measured";
    }
    return "?";
}

/// One row of the scorecard.
struct finding {
    std::string source;     // what the source reports (spec section 10)
    std::string measure;    // how it is measured, with the threshold
    std::string measured;   // the values, with the seed scatter
    verdict result = verdict::not_measured;
    std::string count;      // "n of m" where the verdict counts cases
};

namespace detail {

/// met when all cases meet it, partly when some, not met when none.
[[nodiscard]] inline verdict over_cases(std::size_t met, std::size_t cases) {
    if (cases == 0) return verdict::not_measured;
    return met == cases ? verdict::met : met == 0 ? verdict::not_met : verdict::partly;
}

[[nodiscard]] inline std::string with_scatter(const seed_spread& s, double scale, int digits) {
    if (!s.n) return "-";
    if (s.n == 1) return fmt::format("{:.{}f}", s.mean * scale, digits);
    return fmt::format("{:.{}f} +- {:.{}f}", s.mean * scale, digits, s.half_range * scale, digits);
}

[[nodiscard]] inline std::string condition_name(double t, double w) { return fmt::format("{:g} K / {:g} MPa", t, w / 1e6); }

/// Lines of seed spreads against x (each line one fixed setting, named by `at`): met where every step
/// along x has the sign `sign` and the change end to end exceeds twice the largest half range of the
/// seeds on that line, "within the seed scatter" where the steps agree but the change does not.
template <class Key, class AtName, class XName>
void judge_lines(finding& f, std::map<Key, std::vector<std::pair<double, seed_spread>>>& lines, int sign, AtName at_name,
                 XName x_name, double scale, int digits) {
    std::size_t met = 0, cases = 0, scatter = 0;
    for (auto& [at, pts] : lines) {
        if (pts.size() < 2) continue;
        std::sort(pts.begin(), pts.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
        bool monotone = true;
        double half = 0;
        for (std::size_t k = 0; k < pts.size(); ++k) {
            half = std::max(half, pts[k].second.half_range);
            if (k && !(sign * (pts[k].second.mean - pts[k - 1].second.mean) > 0)) monotone = false;
        }
        const bool resolved = sign * (pts.back().second.mean - pts.front().second.mean) > 2 * half;
        ++cases;
        met += monotone && resolved;
        scatter += monotone && !resolved;
        std::string line = at_name(at) + ":";
        for (const auto& [x, s] : pts) line += fmt::format(" {} {},", x_name(x), with_scatter(s, scale, digits));
        line.back() = ';';
        f.measured += (f.measured.empty() ? "" : " ") + line;
    }
    if (!f.measured.empty()) f.measured.pop_back();
    f.result = cases && met == cases                        ? verdict::met
               : cases && met + scatter == cases && scatter ? verdict::within_scatter
                                                            : over_cases(met, cases);
    f.count = cases ? fmt::format("{} of {}", met, cases) : "";
}

[[nodiscard]] inline std::string kelvin(double t) { return fmt::format("{:g} K", t); }
[[nodiscard]] inline std::string megapascal(double p) { return fmt::format("{:g} MPa", p / 1e6); }

/// A trend of an envelope value along T (at each sigma_w) or along sigma_w (at each T).
[[nodiscard]] inline finding trend(const std::vector<condition_envelope>& envs, bool along_temperature, int sign,
                                   std::vector<double> condition_envelope::*field, double scale, int digits,
                                   std::string source, std::string what) {
    finding f{std::move(source), std::move(what), "", verdict::not_measured, ""};
    std::map<double, std::vector<std::pair<double, seed_spread>>> lines;
    for (const auto& e : envs)
        lines[along_temperature ? e.water_pressure : e.temperature].push_back(
            {along_temperature ? e.temperature : e.water_pressure, spread(e.*field)});
    auto at = [&](double v) { return "at " + (along_temperature ? megapascal(v) : kelvin(v)); };
    auto x = [&](double v) { return along_temperature ? kelvin(v) : megapascal(v); };
    judge_lines(f, lines, sign, at, x, scale, digits);
    return f;
}

}  // namespace detail

/// The scorecard of a set of runs: envelope findings over the (T, sigma_w) conditions with at least
/// two confining pressures, single-test findings over the bonded runs at `single_test_confining`.
[[nodiscard]] inline std::vector<finding> score(const std::vector<scored_run>& runs, double single_test_confining = 1.0e6) {
    using detail::over_cases;
    using detail::with_scatter;
    std::vector<finding> out;
    const auto envs = fit_envelopes(runs);

    // Envelopes.
    {
        finding c{"a significant peak cohesion, of the order of 1 MPa",
                  "peak c per condition (kPa, seed mean +- half range): 300-3,000 kPa, and at least 700 at 274 K / 10 MPa",
                  "", verdict::not_measured, ""};
        finding r{"no cohesion at the residual state", "residual c per condition (kPa): magnitude below 100", "",
                  verdict::not_measured, ""};
        finding p{"a peak friction angle below the residual one",
                  "phi peak against phi residual per condition (deg, seed means)", "", verdict::not_measured, ""};
        std::size_t cm = 0, rm = 0, pm = 0;
        for (const auto& e : envs) {
            const auto cp = spread(e.c_peak), cr = spread(e.c_residual), pp = spread(e.phi_peak), pr = spread(e.phi_residual);
            const std::string name = detail::condition_name(e.temperature, e.water_pressure);
            const bool reference = e.temperature == 274 && e.water_pressure == 1.0e7;
            cm += cp.mean >= 3e5 && cp.mean <= 3e6 && (!reference || cp.mean >= 7e5);
            rm += std::abs(cr.mean) < 1e5;
            pm += pp.mean < pr.mean;
            c.measured += fmt::format("{}{}: {}", c.measured.empty() ? "" : "; ", name, with_scatter(cp, 1e-3, 0));
            r.measured += fmt::format("{}{}: {}", r.measured.empty() ? "" : "; ", name, with_scatter(cr, 1e-3, 0));
            p.measured += fmt::format("{}{}: {} / {}", p.measured.empty() ? "" : "; ", name, with_scatter(pp, 1, 1),
                                      with_scatter(pr, 1, 1));
        }
        for (auto [f, n] : std::initializer_list<std::pair<finding*, std::size_t>>{{&c, cm}, {&r, rm}, {&p, pm}}) {
            f->result = over_cases(n, envs.size());
            f->count = envs.empty() ? "" : fmt::format("{} of {}", n, envs.size());
            out.push_back(*f);
        }
    }
    out.push_back(detail::trend(envs, true, -1, &condition_envelope::c_peak, 1e-3, 0,
                                "the cohesion decreases as the temperature rises",
                                "peak c (kPa) against T at each sigma_w: every step down, the change beyond twice the seed half range"));
    out.push_back(detail::trend(envs, true, -1, &condition_envelope::phi_peak, 1, 1,
                                "the peak friction angle decreases as the temperature rises",
                                "peak phi (deg) against T at each sigma_w, as above"));
    out.push_back(detail::trend(envs, false, +1, &condition_envelope::c_peak, 1e-3, 0,
                                "the cohesion decreases as the water pressure falls",
                                "peak c (kPa) against sigma_w at each T: every step up with sigma_w, beyond the scatter"));
    out.push_back(detail::trend(envs, false, +1, &condition_envelope::phi_peak, 1, 1,
                                "the peak friction angle decreases as the water pressure falls",
                                "peak phi (deg) against sigma_w at each T, as above"));
    out.push_back(detail::trend(envs, false, +1, &condition_envelope::phi_residual, 1, 1,
                                "the residual friction angle rises with the water pressure",
                                "residual phi (deg) against sigma_w at each T, as above"));

    // Peak and residual q against T at each (sigma_w, sigma_3): the seed means of the runs.
    for (const bool peak : {true, false}) {
        std::map<std::tuple<double, double, double>, std::vector<double>> values;
        for (const auto& r : runs) values[{r.confining, r.water_pressure, r.temperature}].push_back(peak ? r.peak_q : r.residual_q);
        std::map<std::pair<double, double>, std::vector<std::pair<double, seed_spread>>> lines;
        for (const auto& [k, v] : values) lines[{std::get<0>(k), std::get<1>(k)}].push_back({std::get<2>(k), spread(v)});
        finding f{peak ? "peak strength falls as the temperature rises" : "residual strength falls as the temperature rises",
                  std::string(peak ? "peak" : "residual") +
                      " q (kPa) against T at each (sigma_w, sigma_3'): every step down, beyond twice the seed half range",
                  "", verdict::not_measured, ""};
        auto at = [](const std::pair<double, double>& k) {
            return fmt::format("{}, {:g} kPa", detail::megapascal(k.second), k.first / 1e3);
        };
        detail::judge_lines(f, lines, -1, at, detail::kelvin, 1e-3, 0);
        out.push_back(f);
    }

    // Single tests: the bonded runs at the given confining pressure.
    std::vector<std::pair<const scored_run*, run_measures>> singles;
    for (const auto& r : runs)
        if (r.bonds_initial > 0 && std::abs(r.confining - single_test_confining) < 1.0) singles.push_back({&r, measure_run(r)});
    auto count_runs = [&](std::string source, std::string measure, auto value, auto ok) {
        finding f{std::move(source), std::move(measure), "", verdict::not_measured, ""};
        std::vector<double> vals;
        std::size_t met = 0, cases = 0;
        for (const auto& [r, m] : singles) {
            const double v = value(*r, m);
            const std::optional<bool> pass = ok(*r, m);
            if (!pass) continue;
            ++cases;
            met += *pass;
            if (std::isfinite(v)) vals.push_back(v);
        }
        if (!vals.empty())
            f.measured = fmt::format("{:.3g} to {:.3g} over {} runs", *std::min_element(vals.begin(), vals.end()),
                                     *std::max_element(vals.begin(), vals.end()), vals.size());
        f.result = over_cases(met, cases);
        f.count = cases ? fmt::format("{} of {}", met, cases) : "";
        out.push_back(f);
    };
    auto known = [](double x) { return std::isfinite(x); };
    count_runs("a peak followed by strain softening", "1 - residual q / peak q: above 0.10",
               [](const scored_run&, const run_measures& m) { return m.softening; },
               [&](const scored_run&, const run_measures& m) -> std::optional<bool> {
                   if (!known(m.softening)) return std::nullopt;
                   return m.softening > 0.10;
               });
    count_runs("with dilatancy after the peak", "eps_v at the peak minus at the end: above 0",
               [](const scored_run&, const run_measures& m) { return m.dilation_after_peak; },
               [&](const scored_run&, const run_measures& m) -> std::optional<bool> {
                   if (!known(m.dilation_after_peak)) return std::nullopt;
                   return m.dilation_after_peak > 0;
               });
    count_runs("little bond breakage before initial yield (A)",
               "share of the bonds broken by A: below 0.05, with A before the peak (an A after B is not resolved)",
               [](const scored_run&, const run_measures& m) { return m.broken_at_a; },
               [&](const scored_run&, const run_measures& m) -> std::optional<bool> {
                   if (!known(m.broken_at_a)) return std::nullopt;
                   return m.broken_at_a < 0.05 && !m.a_after_peak;
               });
    count_runs("the breakage rate dN/d eps_a is largest just before the peak",
               "strain of the largest rate minus strain of the peak: from -0.002 to +0.0002",
               [](const scored_run& r, const run_measures& m) { return m.rate_peak_eps - r.eps_a_at_peak; },
               [&](const scored_run& r, const run_measures& m) -> std::optional<bool> {
                   if (!known(m.rate_peak_eps)) return std::nullopt;
                   const double d = m.rate_peak_eps - r.eps_a_at_peak;
                   return d >= -0.002 && d <= 0.0002;
               });
    count_runs("and the rate follows the shape of the stress-strain curve", "correlation of dN/d eps_a with q: above 0.5",
               [](const scored_run&, const run_measures& m) { return m.rate_q_correlation; },
               [&](const scored_run&, const run_measures& m) -> std::optional<bool> {
                   if (!known(m.rate_q_correlation)) return std::nullopt;
                   return m.rate_q_correlation > 0.5;
               });
    count_runs("the great majority of the later breakage in the band",
               "share of the bonds broken since B inside the bands of E (else the latest state): above 0.5",
               [](const scored_run& r, const run_measures&) { return r.in_band; },
               [&](const scored_run& r, const run_measures&) -> std::optional<bool> {
                   if (!known(r.in_band)) return std::nullopt;
                   return r.in_band > 0.5;
               });
    count_runs("force chains, stress rotation, velocity and APR localise in the same band",
               "criteria (deformation, stress, bond breakage, APR) that found the band of E (else the latest state): at least 3",
               [](const scored_run& r, const run_measures&) { return double(r.band_criteria); },
               [&](const scored_run& r, const run_measures&) -> std::optional<bool> {
                   if (r.band_criteria < 0) return std::nullopt;
                   return r.band_criteria >= 3;
               });
    count_runs("inside the band the void ratio jumps, outside it stays nearly flat",
               "void-ratio change inside the band from O (outside: its magnitude); inside above twice outside",
               [](const scored_run& r, const run_measures&) { return r.void_in; },
               [&](const scored_run& r, const run_measures&) -> std::optional<bool> {
                   if (!known(r.void_in) || !known(r.void_out)) return std::nullopt;
                   return r.void_in > 2 * std::abs(r.void_out);
               });
    count_runs("the pure rotation value keeps growing in the band, outside nearly flat",
               "magnitude of Omega at E inside the band (rad); inside above twice outside",
               [](const scored_run& r, const run_measures&) { return std::abs(r.omega_in); },
               [&](const scored_run& r, const run_measures&) -> std::optional<bool> {
                   if (!known(r.omega_in) || !known(r.omega_out)) return std::nullopt;
                   return std::abs(r.omega_in) > 2 * std::abs(r.omega_out);
               });

    // Failure modes by condition: 274 K / 5 and 10 MPa shear-tension, 283 K / 10 MPa compression.
    {
        finding f{"bonds fail mostly in shear-moment under tension at 274 K / 5 and 10 MPa, in simple compression at 283 K / 10 MPa",
                  "share of the broken bonds in each mode at the end (%, t / c / st / sc, seed mean +- half range); met where "
                  "the named mode is the largest",
                  "", verdict::not_measured, ""};
        std::size_t met = 0, cases = 0;
        for (const auto& [t, w, mode] : {std::tuple{274.0, 5.0e6, 2}, std::tuple{274.0, 1.0e7, 2}, std::tuple{283.0, 1.0e7, 1}}) {
            std::array<std::vector<double>, 4> shares;
            for (const auto& [r, m] : singles)
                if (r->temperature == t && r->water_pressure == w) {
                    double total = 0;
                    for (double b : r->broken) total += b;
                    if (total > 0)
                        for (std::size_t k = 0; k < 4; ++k) shares[k].push_back(r->broken[k] / total);
                }
            if (shares[0].empty()) continue;
            std::array<seed_spread, 4> s;
            for (std::size_t k = 0; k < 4; ++k) s[k] = spread(shares[k]);
            std::size_t largest = 0;
            for (std::size_t k = 1; k < 4; ++k)
                if (s[k].mean > s[largest].mean) largest = k;
            ++cases;
            met += int(largest) == mode;
            f.measured += fmt::format("{}{} ({} runs): {} / {} / {} / {}, largest {}", f.measured.empty() ? "" : "; ",
                                      detail::condition_name(t, w), shares[0].size(), with_scatter(s[0], 100, 0),
                                      with_scatter(s[1], 100, 0), with_scatter(s[2], 100, 0), with_scatter(s[3], 100, 0),
                                      failure_mode_names[largest]);
        }
        f.result = over_cases(met, cases);
        f.count = cases ? fmt::format("{} of {}", met, cases) : "";
        out.push_back(f);
    }
    // Band type against the dominant mode.
    {
        finding f{"shear-tension-dominated specimens form band types 1 and 2, compression-dominated ones type 3",
                  "band type at E (else the latest state) against the run's largest failure mode", "", verdict::not_measured, ""};
        std::size_t met = 0, cases = 0;
        std::map<std::pair<int, int>, int> seen;  // (mode, type) -> runs
        for (const auto& [r, m] : singles) {
            if (r->band_type < 0 || m.dominant_mode < 0) continue;
            ++seen[{m.dominant_mode, r->band_type}];
            if (m.dominant_mode == 2) ++cases, met += r->band_type == 1 || r->band_type == 2;
            if (m.dominant_mode == 1) ++cases, met += r->band_type == 3;
        }
        for (const auto& [k, n] : seen)
            f.measured += fmt::format("{}{} runs {}-dominated, type {}", f.measured.empty() ? "" : "; ", n,
                                      failure_mode_names[std::size_t(k.first)], k.second);
        f.result = over_cases(met, cases);
        f.count = cases ? fmt::format("{} of {}", met, cases) : "";
        out.push_back(f);
    }
    return out;
}

/// The scorecard as a Markdown table.
[[nodiscard]] inline std::string scorecard_markdown(const std::vector<finding>& findings) {
    std::string t = "| the source (spec section 10) | measured as (threshold) | measured | verdict |\n|---|---|---|---|\n";
    for (const auto& f : findings)
        t += fmt::format("| {} | {} | {} | {}{} |\n", f.source, f.measure, f.measured.empty() ? "-" : f.measured,
                         verdict_name(f.result), f.count.empty() ? "" : " (" + f.count + ")");
    return t;
}

}  // namespace mhbs::measure
