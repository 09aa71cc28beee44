// calibration: what the calibration of the bond law's open choices reads its runs by
// (docs/calibration.md). `calibration score DIR...` reads every biaxial result folder at or below
// the DIRs (summary.json, history.csv, localization/bands.json) and prints the scorecard of the
// source's findings (spec section 10; measure/scorecard.hpp): each finding with its measure and
// threshold, the values with the seed scatter, and the verdict.
#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <tuple>
#include <string>
#include <utility>
#include <vector>

#include <fmt/format.h>

#include "common/arguments.hpp"
#include "common/run_main.hpp"
#include "mhbs/io/svg_canvas.hpp"  // write_file_atomically
#include "mhbs/measure/scorecard.hpp"

namespace {

namespace m = mhbs::measure;

/// A test: (T, sigma_w, sigma_3'); its runs are its seeds.
using test_key = std::tuple<double, double, double>;

[[nodiscard]] std::map<test_key, std::vector<const m::scored_run*>> runs_by_test(const std::vector<m::scored_run>& runs) {
    std::map<test_key, std::vector<const m::scored_run*>> groups;
    for (const auto& r : runs) groups[{r.temperature, r.water_pressure, r.confining}].push_back(&r);
    return groups;
}

void add_seed(std::string& seeds, int seed) { seeds += (seeds.empty() ? "" : ", ") + std::to_string(seed); }

/// The first cells of a test's row: the condition, sigma_3' (kPa) and the seeds.
[[nodiscard]] std::string test_cells(const test_key& key, const std::string& seeds) {
    return fmt::format("| {} | {:g} | {} |", m::detail::condition_name(std::get<0>(key), std::get<1>(key)),
                       std::get<2>(key) / 1e3, seeds);
}

std::string envelope_table(const std::vector<m::condition_envelope>& envs) {
    std::string t =
        "| condition | seeds | peak c (kPa) | peak phi (deg) | residual c (kPa) | residual phi (deg) |\n"
        "|---|---|---|---|---|---|\n";
    for (const auto& e : envs) {
        std::string seeds;
        for (int s : e.seeds) add_seed(seeds, s);
        t += fmt::format("| {} | {} | {} | {} | {} | {} |\n", m::detail::condition_name(e.temperature, e.water_pressure),
                         seeds, m::detail::with_scatter(m::spread(e.c_peak), 1e-3, 0),
                         m::detail::with_scatter(m::spread(e.phi_peak), 1, 1),
                         m::detail::with_scatter(m::spread(e.c_residual), 1e-3, 0),
                         m::detail::with_scatter(m::spread(e.phi_residual), 1, 1));
    }
    return t;
}

/// Per condition and sigma_3': the seeds' peak q and where it came (the bonded cascade: at most 0.1 %
/// of strain after the largest breakage rate; else a later maximum), the residual, and the share of
/// the bonds broken before shear (by the consolidation, where bonds formed first) and by the end.
std::string points_table(const std::vector<m::scored_run>& runs) {
    const auto groups = runs_by_test(runs);
    std::string t =
        "| condition | sigma_3' (kPa) | seeds | peak q (kPa) | peak at (%) | the peak is | residual q (kPa) | "
        "broken before shear (%) | broken at the end (%) |\n|---|---|---|---|---|---|---|---|---|\n";
    for (const auto& [key, g] : groups) {
        std::vector<double> peak, at, residual, before, end;
        std::string seeds;
        int cascade = 0;
        for (const auto* r : g) {
            add_seed(seeds, r->seed);
            peak.push_back(r->peak_q);
            at.push_back(100 * r->eps_a_at_peak);
            residual.push_back(r->residual_q);
            const double b0 = double(r->bonds_initial);
            if (b0 > 0 && !r->intact.empty()) {
                before.push_back(100 * (1 - r->intact.front() / b0));
                end.push_back(100 * (1 - r->intact.back() / b0));
            }
            const auto mr = m::measure_run(*r);
            cascade += std::isfinite(mr.rate_peak_eps) && r->eps_a_at_peak <= mr.rate_peak_eps + 0.001;
        }
        const auto range = [](const std::vector<double>& v) {
            if (v.empty()) return std::string("-");
            const auto [lo, hi] = std::minmax_element(v.begin(), v.end());
            return *lo == *hi ? fmt::format("{:.2f}", *lo) : fmt::format("{:.2f}-{:.2f}", *lo, *hi);
        };
        const std::string kind = before.empty()       ? "unbonded"
                                 : cascade == int(g.size()) ? "the bonded cascade"
                                 : cascade == 0             ? "a later maximum"
                                                            : fmt::format("the cascade in {} of {}", cascade, g.size());
        t += test_cells(key, seeds) + fmt::format(" {} | {} | {} | {} | {} | {} |\n",
                         m::detail::with_scatter(m::spread(peak), 1e-3, 0), range(at), kind,
                         m::detail::with_scatter(m::spread(residual), 1e-3, 0),
                         m::detail::with_scatter(m::spread(before), 1, 1), m::detail::with_scatter(m::spread(end), 1, 0));
    }
    return t;
}

/// Per condition and sigma_3': the bonds the shear broke up to the peak and after it (% of those
/// formed), and the mix of failure modes in each part (%, t / c / st / sc, seed mean +- half range).
std::string modes_table(const std::vector<m::scored_run>& runs) {
    const auto groups = runs_by_test(runs);
    std::string t =
        "| condition | sigma_3' (kPa) | seeds | broken in shear to the peak (%) | their modes t / c / st / sc (%) | "
        "broken after the peak (%) | their modes t / c / st / sc (%) |\n|---|---|---|---|---|---|---|\n";
    const auto mix = [](const std::vector<std::array<double, 4>>& v) {
        std::string out;
        for (std::size_t k = 0; k < 4; ++k) {
            std::vector<double> col;
            for (const auto& a : v) col.push_back(100 * a[k]);
            out += (k ? " / " : "") + m::detail::with_scatter(m::spread(col), 1, 0);
        }
        return out;
    };
    for (const auto& [key, g] : groups) {
        std::vector<double> to_peak, after;
        std::vector<std::array<double, 4>> to_peak_mix, after_mix;
        std::string seeds;
        for (const auto* r : g) {
            const auto sp = m::split_modes_at_peak(*r);
            if (!std::isfinite(sp.to_peak)) continue;
            add_seed(seeds, r->seed);
            to_peak.push_back(100 * sp.to_peak);
            after.push_back(100 * sp.after_peak);
            to_peak_mix.push_back(sp.to_peak_mix);
            after_mix.push_back(sp.after_peak_mix);
        }
        if (seeds.empty()) continue;  // unbonded, or a history without per-mode counts
        t += test_cells(key, seeds) + fmt::format(" {} | {} | {} | {} |\n",
                         m::detail::with_scatter(m::spread(to_peak), 1, 1), mix(to_peak_mix),
                         m::detail::with_scatter(m::spread(after), 1, 1), mix(after_mix));
    }
    return t;
}

/// Per condition and sigma_3': what the bonds carry beyond their host sand, seed by seed on the same
/// specimen (the unbonded run of that seed, size and sigma_3', any T and sigma_w): the bonded peak q,
/// the host's q at the same axial strain, their difference; the residuals and theirs.
std::string host_table(const std::vector<m::scored_run>& runs, const std::vector<m::scored_run>& host) {
    const auto groups = runs_by_test(runs);
    std::string t =
        "| condition | sigma_3' (kPa) | seeds | peak q (kPa) | the host's q there (kPa) | the bonds' share (kPa) | "
        "residual q (kPa) | the host's residual (kPa) | residual beyond the host's (kPa) |\n"
        "|---|---|---|---|---|---|---|---|---|\n";
    for (const auto& [key, g] : groups) {
        std::vector<double> peak, there, share, residual, host_residual, beyond;
        std::string seeds;
        for (const auto* r : g) {
            const auto h = std::find_if(host.begin(), host.end(), [&](const m::scored_run& u) {
                return u.seed == r->seed && u.particles == r->particles && u.confining == r->confining;
            });
            if (h == host.end() || h->rows.size() < 2) continue;
            std::vector<double> eps, q;
            for (const auto& row : h->rows) eps.push_back(row.eps_a), q.push_back(row.q);
            add_seed(seeds, r->seed);
            peak.push_back(r->peak_q);
            there.push_back(m::detail::interpolate(eps, q, r->eps_a_at_peak));
            share.push_back(peak.back() - there.back());
            residual.push_back(r->residual_q);
            host_residual.push_back(h->residual_q);
            beyond.push_back(r->residual_q - h->residual_q);
        }
        if (seeds.empty()) continue;  // no host run of these seeds and this sigma_3'
        const auto kpa = [](const std::vector<double>& v) { return m::detail::with_scatter(m::spread(v), 1e-3, 0); };
        t += test_cells(key, seeds) + fmt::format(" {} | {} | {} | {} | {} | {} |\n", kpa(peak), kpa(there), kpa(share),
                                                  kpa(residual), kpa(host_residual), kpa(beyond));
    }
    return t;
}

/// One Markdown row of verdicts (a candidate beside others), and the header it goes under.
std::string verdict_row(const std::string& label, const std::vector<m::finding>& findings) {
    std::string row = "| " + label + " |";
    for (const auto& f : findings) row += fmt::format(" {}{} |", m::verdict_name(f.result), f.count.empty() ? "" : " (" + f.count + ")");
    return row + "\n";
}

std::string verdict_header(const std::vector<m::finding>& findings) {
    std::string h = "| candidate |", rule = "|---|";
    for (const auto& f : findings) h += " " + f.source + " |", rule += "---|";
    return h + "\n" + rule + "\n";
}

/// The runs of every folder at or below `dirs`, all of one candidate (else a usage error naming two).
std::vector<m::scored_run> read_candidate(const std::vector<std::string>& dirs) {
    std::vector<m::scored_run> runs;
    for (const auto& d : m::find_run_folders(dirs)) runs.push_back(m::read_scored_run(d));
    if (runs.empty()) throw mhbs::invalid_parameter("result folder", fmt::format("no summary.json at or below '{}'", dirs.front()));
    // One candidate at a time: its fits would mix another's runs of the same seed and condition.
    for (const auto& r : runs)
        if (r.settings != runs.front().settings)
            throw mhbs_examples::usage_error(fmt::format(
                "the folders hold runs of two candidates, score them apart:\n  {}: {}\n  {}: {}", runs.front().dir,
                runs.front().settings, r.dir, r.settings));
    return runs;
}

/// "NAME=DIR,DIR,...": a candidate's label and its folders.
std::pair<std::string, std::vector<std::string>> labelled_folders(const std::string& word) {
    const auto eq = word.find('=');
    if (eq == std::string::npos || eq == 0 || eq + 1 == word.size())
        throw mhbs_examples::usage_error(fmt::format("compare takes NAME=DIR[,DIR...], got '{}'", word));
    std::vector<std::string> dirs;
    std::size_t at = eq + 1;
    while (at <= word.size()) {
        const auto comma = std::min(word.find(',', at), word.size());
        if (comma > at) dirs.push_back(word.substr(at, comma - at));
        at = comma + 1;
    }
    return {word.substr(0, eq), dirs};
}

}  // namespace

int main(int argc, char** argv) {
    return mhbs_examples::run_main("calibration", [&] {
        mhbs_examples::arguments args(
            "calibration score",
            "The scorecard of the source's findings (spec section 10) over biaxial result folders: every folder\n"
            "holding summary.json at or below the DIRs is read (history.csv, and localization/bands.json where\n"
            "there). Envelope findings come from a Mohr-Coulomb fit per (T, sigma_w) and seed over its confining\n"
            "pressures (peak: the largest q; residual: the mean q over the second half of the strain, spec\n"
            "section 9), then the seed means and half ranges; single-test findings from the bonded runs at\n"
            "--confining. Each row: the finding, how it is measured with its threshold, the values, the verdict\n"
            "(met, partly, not met, within the seed scatter, not measured) with the cases that meet it. All runs\n"
            "must be of one candidate (the bond law's choices and the phase policy); a seed at another size is\n"
            "another specimen. `compare NAME=DIR,DIR... NAME=...` scores each candidate and prints one row of\n"
            "verdicts per candidate under one header.",
            {{"table", "findings|envelopes|points|modes|host|verdicts|header",
              "findings: the scorecard (default); envelopes: c and phi per condition; points: per condition and "
              "sigma_3', the peak (the bonded cascade or a later maximum), residual and bonds broken before shear "
              "and by the end; modes: per condition and sigma_3', the bonds the shear broke up to the peak and after "
              "it, with their failure modes; host: per condition and sigma_3', the peak against the host sand's q at "
              "the same strain and the residual against the host's (--host); verdicts: one row of verdicts "
              "(--label) to set beside other candidates; header: the header of those rows",
              false},
             {"label", "NAME", "the first cell of --table verdicts (default: the first DIR)", false},
             {"host", "DIR[,DIR...]", "--table host: the unbonded runs (--no-bonds) of the same specimens", false},
             {"confining", "Pa", "sigma_3' of the single-test findings (default 1e6)", false},
             {"out", "FILE", "also write the table to FILE", false}},
            "score DIR [DIR...] | compare NAME=DIR[,DIR...] [NAME=...]");
        args.parse(argc, argv);
        if (args.help()) {
            fmt::print("{}", args.usage());
            return 0;
        }
        std::vector<std::string> dirs = args.operands();
        if (dirs.empty() || (dirs.front() != "score" && dirs.front() != "compare"))
            throw mhbs_examples::usage_error("the first word must be 'score' or 'compare' (see --help)");
        const bool compare = dirs.front() == "compare";
        dirs.erase(dirs.begin());
        if (dirs.empty()) throw mhbs_examples::usage_error(compare ? "give NAME=DIR[,DIR...] after 'compare'"
                                                                   : "give one result folder or more after 'score'");
        const double confining = args.number("confining", 1.0e6);
        mhbs::require_in_closed("--confining", confining, 1.0e4, 1.0e8, " (Pa)");
        std::string text;
        if (compare) {
            for (const auto& word : dirs) {
                const auto [label, folders] = labelled_folders(word);
                const auto findings = m::score(read_candidate(folders), confining);
                if (text.empty()) text = verdict_header(findings);
                text += verdict_row(label, findings);
            }
            fmt::print("{}", text);
            if (args.has("out")) mhbs::io::write_file_atomically(args.text("out", ""), text);
            return 0;
        }
        const std::string table = args.choice("table", {"findings", "envelopes", "points", "modes", "host", "verdicts", "header"});
        const auto runs = read_candidate(dirs);
        const auto findings = m::score(runs, confining);
        if (table == "findings") text = m::scorecard_markdown(findings);
        if (table == "envelopes") text = envelope_table(m::fit_envelopes(runs));
        if (table == "points") text = points_table(runs);
        if (table == "modes") text = modes_table(runs);
        if (table == "host") {
            if (!args.has("host")) throw mhbs_examples::usage_error("--table host needs --host DIR[,DIR...]");
            const auto [label, folders] = labelled_folders("host=" + args.text("host", ""));
            const auto host = read_candidate(folders);
            if (host.front().settings != "no bonds")
                throw mhbs_examples::usage_error(fmt::format("--host: '{}' holds bonded runs ({})", host.front().dir,
                                                             host.front().settings));
            text = host_table(runs, host);
        }
        if (table == "verdicts") text = verdict_row(args.text("label", dirs.front()), findings);
        if (table == "header") text = verdict_header(findings);
        fmt::print("{}", text);
        if (args.has("out")) mhbs::io::write_file_atomically(args.text("out", ""), text);
        return 0;
    });
}
