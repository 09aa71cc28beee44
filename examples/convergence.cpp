// convergence: the quasi-static check across result folders of one specimen run at different
// settings (a constant-rate ladder, or the equilibrium driver's tolerance or increment halved).
// Each folder after the first is compared with the one before it, as the next halving of a knob,
// over the strain range both reached, with the tolerances of protocol/rate_check.hpp; with --pairs,
// the folders are one halving per specimen and the seed means are judged (protocol/seed_check.hpp).
// Folders of runs still going are read as far as their history goes.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "common/arguments.hpp"
#include "common/run_main.hpp"
#include "mhbs/io/json_object.hpp"
#include "mhbs/io/svg_canvas.hpp"  // write_file_atomically
#include "mhbs/measure/result_folder.hpp"
#include "mhbs/protocol/rate_check.hpp"
#include "mhbs/measure/residual_strength.hpp"
#include "mhbs/protocol/seed_check.hpp"

namespace {

namespace m = mhbs::measure;
namespace p = mhbs::protocol;

const std::vector<std::string> history_columns{"step", "time", "eps_a", "sigma_1", "sigma_3", "q", "eps_v", "bonds_intact"};

/// One folder as the check needs it: its rows, and from summary.json (when the run has finished)
/// its settings, steps and wall time.
struct run_folder {
    std::string dir, label;
    p::biaxial_result rows;  // history (eps_a, q, eps_v, bonds_intact, step), bonds_initial
    bool finished = false;
    double wall_seconds = NAN, shear_steps = NAN, relax_steps = NAN, capped = NAN, particles = NAN;
    // From timing.csv: wall time before the shear stage and in it (a resumed run's pieces summed).
    double wall_before_shear = NAN, wall_shear = NAN, timed_shear_steps = NAN;
};

/// Wall time before and during shear from timing.csv (step, eps_a, wall_seconds; its first row is
/// the start of shear). A resumed run restarts its clock: its pieces are summed where it drops.
void read_timing(run_folder& r) {
    const std::string file = r.dir + "/timing.csv";
    if (!std::filesystem::exists(file)) return;
    const auto rows = m::detail::read_numeric_csv(file, {"step", "eps_a", "wall_seconds"});
    if (rows.empty()) return;
    double total = 0, last = 0;
    for (const auto& row : rows) {
        if (row[2] < last) total += last;
        last = row[2];
    }
    total += last;
    r.wall_before_shear = rows.front()[2];
    r.wall_shear = total - r.wall_before_shear;
    r.timed_shear_steps = rows.back()[0] - rows.front()[0];
}

/// The value of `--option VALUE` in a run's command.txt ("" when absent): summaries of programs
/// older than an option lack its key, the command they ran has it.
std::string command_option(const std::string& dir, const std::string& option) {
    const std::string file = dir + "/command.txt";
    if (!std::filesystem::exists(file)) return "";
    const std::string text = m::detail::read_text(file), key = " " + option + " ";
    const auto at = text.rfind(key);
    if (at == std::string::npos) return "";
    const auto begin = at + key.size(), end = text.find_first_of(" \n", begin);
    return text.substr(begin, end == std::string::npos ? std::string::npos : end - begin);
}

std::string describe_settings(const std::string& dir, const std::string& text) {
    const auto loading = m::json_string(text, "inputs.loading").value_or("constant_rate");
    if (loading == "equilibrium")
    {
        const std::string given_max = command_option(dir, "--max-increment");
        const double max_increment =
            m::json_number(text, "inputs.max_increment").value_or(given_max.empty() ? 0.0 : std::stod(given_max));
        const std::string move = m::json_string(text, "inputs.move").value_or(command_option(dir, "--move"));
        // The move's speed is named where it is not the default (0.0625 1/s).
        const double platen_rate = m::json_number(text, "inputs.platen_rate").value_or(0.0625);
        const double quiet_share = m::json_number(text, "inputs.quiet_share").value_or(1.0e-4);
        return fmt::format("equilibrium, tolerance {:g}, increment {:g}{}{}{}{}",
                           m::json_number(text, "inputs.tolerance").value_or(NAN),
                           m::json_number(text, "inputs.strain_increment").value_or(NAN),
                           max_increment > 0 ? fmt::format(" to {:g}", max_increment) : "",
                           move == "affine" ? ", affine" : "",
                           platen_rate != 0.0625 ? fmt::format(", moves at {:g} 1/s", platen_rate) : "",
                           quiet_share != 1.0e-4 ? fmt::format(", quiet share {:g}", quiet_share) : "");
    }
    return fmt::format("constant rate {:g} 1/s", m::json_number(text, "inputs.strain_rate").value_or(NAN));
}

run_folder read_run(const std::string& dir) {
    run_folder r;
    r.dir = dir;
    r.label = std::filesystem::path(dir).filename().string();
    for (const auto& row : m::detail::read_numeric_csv(dir + "/history.csv", history_columns)) {
        p::biaxial_sample s;
        s.step = std::int64_t(row[0]);
        s.eps_a = row[2];
        s.q = row[5];
        s.eps_v = row[6];
        s.bonds_intact = std::int64_t(row[7]);
        r.rows.history.push_back(s);
    }
    if (r.rows.history.empty()) throw mhbs::invalid_parameter("result folder", fmt::format("'{}' has no history row", dir));
    // Bonds formed: intact plus broken at O (bonds broken while consolidating count as broken).
    r.rows.bonds_initial = r.rows.history.front().bonds_intact;
    const std::string summary = dir + "/summary.json";
    if (std::filesystem::exists(summary)) {
        const auto text = m::detail::read_text(summary);
        r.finished = true;
        r.label += fmt::format(" ({})", describe_settings(dir, text));
        r.rows.bonds_initial = std::int64_t(m::json_number(text, "bonds_initial").value_or(double(r.rows.bonds_initial)));
        r.wall_seconds = m::json_number(text, "wall_seconds").value_or(NAN);
        r.shear_steps = m::json_number(text, "steps").value_or(NAN) - m::json_number(text, "consolidation_steps").value_or(NAN);
        r.relax_steps = m::json_number(text, "relax_steps").value_or(0);
        r.capped = m::json_number(text, "capped_increments").value_or(0);
        r.particles = m::json_number(text, "particles").value_or(NAN);
        r.rows.peak_in_ramp = m::json_string(text, "peak_in_ramp").value_or("") == "true";
    }
    read_timing(r);
    return r;
}

constexpr double residual_from = 0.05;

/// The rows up to `end` of axial strain, with peak and residual (spec section 9: the mean q over
/// the second half of that range) over that range.
p::biaxial_result up_to(const p::biaxial_result& full, double end) {
    p::biaxial_result r;
    r.bonds_initial = full.bonds_initial;
    r.peak_in_ramp = full.peak_in_ramp;
    for (const auto& s : full.history)
        if (s.eps_a <= end + 1e-9) r.history.push_back(s);
    for (const auto& s : r.history)
        if (s.q > r.peak_q) r.peak_q = s.q, r.eps_a_at_peak = s.eps_a;
    // A residual is the end of a test's softening: none before 5 % of axial strain.
    r.residual_q = end >= residual_from - 1e-9 ? m::residual_of(r.history, end).mean : NAN;
    return r;
}

/// The check without the residual where neither run reached residual_from.
bool passes(const p::halving_result& h) {
    const bool residual = !std::isfinite(h.residual_fast) || h.residual_passes();
    return h.peak_passes() && h.broken_passes() && residual && !h.peak_in_ramp;
}

double value_at(const p::biaxial_result& r, double eps, double p::biaxial_sample::*field) {
    if (r.history.empty() || r.history.back().eps_a + 1e-9 < eps) return NAN;
    for (std::size_t k = 1; k < r.history.size(); ++k)
        if (r.history[k].eps_a + 1e-9 >= eps) {
            const auto &a = r.history[k - 1], &b = r.history[k];
            const double w = b.eps_a > a.eps_a ? std::clamp((eps - a.eps_a) / (b.eps_a - a.eps_a), 0.0, 1.0) : 1.0;
            return (1 - w) * a.*field + w * b.*field;
        }
    return r.history.back().*field;
}

std::string pct(double v, int digits = 1) { return std::isfinite(v) ? fmt::format("{:.{}f}", 100 * v, digits) : "-"; }
/// A whole number, or "-" where a running folder has none yet.
std::string whole(double v) { return std::isfinite(v) ? fmt::format("{:.0f}", v) : "-"; }
std::string signed_pct(double v) { return std::isfinite(v) ? fmt::format("{:+.1f}", 100 * v) : "-"; }

/// A mean change against its limit; "unresolved" where the seeds' noise hides a change at the limit.
std::string verdict(const p::seed_mean_change& c) {
    if (!std::isfinite(c.change)) return "-";
    return std::string(c.passes() ? "passes" : "FAILS") + (c.resolved() ? "" : ", unresolved");
}

/// The check over seeds as a table: one row per quantity, then the verdict.
std::string seed_table(const p::seed_check_result& r) {
    std::string t = fmt::format(
        "| quantity | at the knob (mean of {0}) | at half the knob (mean of {0}) | change of the means | standard "
        "error | each specimen (knob minus half) | limit | verdict |\n|---|---|---|---|---|---|---|---|\n",
        r.seeds);
    auto row = [&](const std::string& name, const p::seed_mean_change& c, bool q) {
        std::string each;
        for (double v : c.per_seed) each += (each.empty() ? "" : ", ") + signed_pct(v);
        const std::string unit = q ? " %" : " points";
        auto value = [&](double v) { return q ? whole(v / 1e3) : pct(v) + " %"; };
        t += fmt::format("| {} | {} | {} | {}{} | {}{} | {}{} | {:.0f}{} | {} |\n", name, value(c.mean), value(c.mean_half),
                         pct(c.change), unit, pct(c.standard_error), unit, each, unit, 100 * c.tolerance, unit,
                         verdict(c));
    };
    row("peak q (kPa)", r.peak, true);
    row("residual q (kPa)", r.residual, true);
    for (std::size_t k = 0; k < r.broken.size(); ++k)
        row(fmt::format("broken at {:g} % (share of the bonds)", 100 * p::broken_share_strains[k]), r.broken[k], false);
    return t;
}

}  // namespace

int main(int argc, char** argv) {
    return mhbs_examples::run_main("convergence", [&] {
        mhbs_examples::arguments args(
            "convergence",
            fmt::format(
                "The quasi-static check across biaxial result folders of one specimen: each folder after the\n"
                "first is the next halving of a knob (strain rate, tolerance or increment) and is compared\n"
                "with the one before it (--against first: with the first folder, e.g. several knobs against\n"
                "one reference) over the strain range both reached: peak q (limit {:.0f} %), residual q (spec\n"
                "section 9: the mean over the second half of that range, where it ends at 5 % or beyond;\n"
                "limit {:.0f} %), broken share at 1 % and 5 % (limit {:.0f} points). Prints a table per run (peak,\n"
                "residual, eps_v at 5 and 10 %, broken share at 1 and 5 %, steps, wall time), then the cost\n"
                "before and during shear (timing.csv) and where the equilibrium driver's holds went\n"
                "(increments.csv). Folders of runs still going are read as far as their history goes.",
                100 * p::peak_tolerance, 100 * p::residual_tolerance, 100 * p::broken_share_tolerance),
            {{"against", "previous|first", "compare each folder with the one before it (previous) or with the first", false},
             {"pairs", "",
              "the folders are pairs, a knob's value then its half, each pair on its own specimen (seed); each pair "
              "is compared, then the seed means are (--table seeds): the change of the means against the same "
              "limits, the standard error of the paired differences beside it (\"unresolved\" where twice that "
              "error exceeds the limit), and each specimen's own change",
              true},
             {"table", "runs|cost|holds|seeds",
              "print that table alone, without its heading (what docs/ embeds and scripts/docs_tables.sh checks)", false},
             {"csv", "FILE", "write the first table as CSV", false},
             {"json", "FILE", "write each comparison as JSON", false},
             {"tolerances", "", "print the three limits (as fractions) and exit", true}},
            "DIR DIR [DIR...]");
        args.parse(argc, argv);
        if (args.help()) {
            fmt::print("{}", args.usage());
            return 0;
        }
        if (args.has("tolerances")) {
            // For scripts that judge a halving themselves: the bounds, from their one definition.
            fmt::print("peak {:g} residual {:g} broken_share {:g}\n", p::peak_tolerance, p::residual_tolerance,
                       p::broken_share_tolerance);
            return 0;
        }
        const std::vector<std::string>& dirs = args.operands();
        const bool against_first = args.choice("against", {"previous", "first"}) == "first";
        const bool pairs = args.has("pairs");
        const std::string table = args.choice("table", {"all", "runs", "cost", "holds", "seeds"});
        const std::string csv_path = args.text("csv", ""), json_path = args.text("json", "");
        if (dirs.size() < 2) throw mhbs_examples::usage_error("give two result folders or more (see --help)");
        if (pairs && (dirs.size() % 2 != 0 || against_first))
            throw mhbs_examples::usage_error(fmt::format(
                "--pairs reads the folders two by two (a knob's value, then its half, per specimen): got {} folders{}",
                dirs.size(), against_first ? " and --against first" : ""));
        if (table == "seeds" && !pairs) throw mhbs_examples::usage_error("--table seeds needs --pairs");
        std::vector<run_folder> runs;
        for (const auto& d : dirs) runs.push_back(read_run(d));
        const bool all = table == "all";
        auto print_if = [&](const char* which, const std::string& text) {
            if (all || table == which) fmt::print("{}", text);
        };

        std::string csv =
            "run,finished,eps_end,peak_q,eps_a_at_peak,residual_q,eps_v_5,eps_v_10,broken_1,broken_5,shear_steps,"
            "relax_steps,capped,wall_seconds,change_peak,change_residual,change_broken_1,change_broken_5,passes\n";
        print_if("runs", fmt::format("| run | reached | peak q (kPa) at | residual q (kPa) | eps_v 5 % / 10 % | broken 1 % / 5 % | "
                                     "shear steps (holding) | wall (s) | against the {} |\n|---|---|---|---|---|---|---|---|---|\n",
                                     against_first ? "first run" : pairs ? "run above, its pair" : "run above"));
        std::vector<mhbs::io::json_object> checks;
        std::vector<p::halving_result> halvings;
        for (std::size_t k = 0; k < runs.size(); ++k) {
            const auto& r = runs[k];
            // Each run's own numbers over its whole range; the comparison over the range both reached.
            const auto own = up_to(r.rows, r.rows.history.back().eps_a);
            const double ev5 = value_at(own, 0.05, &p::biaxial_sample::eps_v);
            const double ev10 = value_at(own, 0.10, &p::biaxial_sample::eps_v);
            const double b1 = p::broken_share_at(own, 0.01), b5 = p::broken_share_at(own, 0.05);
            std::string against = "-";
            p::halving_result h;
            if (k > 0 && (!pairs || k % 2 == 1)) {
                const auto& base = runs[against_first ? 0 : k - 1];
                const double end = std::min(base.rows.history.back().eps_a, r.rows.history.back().eps_a);
                // "setting": the pair differs in any knob; 1 and 0.5 stand for "this run" and "the next".
                h = p::halving_check(up_to(base.rows, end), up_to(r.rows, end), 1.0,
                                     "setting");
                against = fmt::format("to {:.2g} %: peak {} %, residual {} %, broken {} / {} points: {}", 100 * end,
                                      pct(h.peak_change), pct(h.residual_change), pct(h.broken_change[0]),
                                      pct(h.broken_change[1]), passes(h) ? "passes" : "FAILS");
                auto j = h.to_json();
                j.string("coarser", base.dir).string("finer", r.dir).number("strain_range_end", end);
                checks.push_back(j);
                halvings.push_back(h);
            }
            print_if("runs", fmt::format("| {} | {:.2f} %{} | {:.0f} at {:.2f} % | {} | {} / {} % | {} / {} % | {} ({}) | {} | {} |\n",
                       r.label, 100 * r.rows.history.back().eps_a, r.finished ? "" : " (unfinished)", own.peak_q / 1e3,
                       100 * own.eps_a_at_peak,
                       std::isfinite(own.residual_q) ? fmt::format("{:.0f}", own.residual_q / 1e3) : "-", pct(ev5, 2),
                       pct(ev10, 2), pct(b1), pct(b5),
                       whole(r.shear_steps), whole(r.relax_steps), whole(r.wall_seconds), against));
            csv += fmt::format("{},{},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g},{:.0f},{:.0f},{:.0f},{:.1f},{},{},{},{},{}\n",
                               r.dir, r.finished ? 1 : 0, own.history.back().eps_a, own.peak_q, own.eps_a_at_peak,
                               own.residual_q, ev5, ev10, b1, b5, r.shear_steps, r.relax_steps, r.capped,
                               r.wall_seconds, k ? fmt::format("{:.6g}", h.peak_change) : "",
                               k ? fmt::format("{:.6g}", h.residual_change) : "",
                               k ? fmt::format("{:.6g}", h.broken_change[0]) : "",
                               k ? fmt::format("{:.6g}", h.broken_change[1]) : "", k ? (passes(h) ? "1" : "0") : "");
        }
        if (pairs) {
            if (all) fmt::print("\nThe check over the {} specimens (seed means):\n\n", halvings.size());
            print_if("seeds", seed_table(p::seed_check(halvings)));
        }
        // What each run cost: before shear (generation, consolidation) and in it.
        if (all) fmt::print("\nCost (timing.csv; a resumed run's pieces summed):\n\n");
        print_if("cost", "| run | before shear (s) | shear (s) | shear steps | shear steps/s |\n|---|---|---|---|---|\n");
        for (const auto& r : runs)
            print_if("cost", fmt::format("| {} | {} | {} | {} | {} |\n", std::filesystem::path(r.dir).filename().string(),
                                         whole(r.wall_before_shear), whole(r.wall_shear), whole(r.timed_shear_steps),
                                         whole(r.timed_shear_steps / std::max(r.wall_shear, 1e-9))));
        // Where the equilibrium driver's holds go: median and mean holding steps per increment by
        // strain band (elastic, peak cascade, softening), from increments.csv.
        const std::vector<double> bands{0, 5e-4, 2e-3, 0.01, 0.03, 0.06, 0.10, 0.15, 1.0};
        std::string holds_text;
        bool header = false;
        for (const auto& r : runs) {
            const std::string file = r.dir + "/increments.csv";
            if (!std::filesystem::exists(file)) continue;
            const auto rows = m::detail::read_numeric_csv(
                file, {"eps_begin", "eps_end", "step_begin", "move_steps", "relax_steps", "broken"});
            if (!header) {
                if (all) holds_text += "\nHolding steps per increment (median / mean; bonds broken) by axial strain band:\n\n";
                holds_text += "| run |";
                for (std::size_t b = 0; b + 2 < bands.size(); ++b) holds_text += fmt::format(" {:g}-{:g} % |", 100 * bands[b], 100 * bands[b + 1]);
                holds_text += " moves (steps) |\n|---|";
                for (std::size_t b = 0; b + 2 < bands.size(); ++b) holds_text += "---|";
                holds_text += "---|\n";
                header = true;
            }
            holds_text += fmt::format("| {} |", std::filesystem::path(r.dir).filename().string());
            std::vector<double> moves;
            for (std::size_t b = 0; b + 2 < bands.size(); ++b) {
                std::vector<double> holds;
                double broken = 0;
                for (const auto& row : rows)
                    if (row[0] + 1e-12 >= bands[b] && row[0] + 1e-12 < bands[b + 1]) {
                        holds.push_back(row[4]);
                        broken += row[5];
                        moves.push_back(row[3]);
                    }
                if (holds.empty()) {
                    holds_text += " - |";
                    continue;
                }
                double mean = 0;
                for (double h : holds) mean += h / double(holds.size());
                std::nth_element(holds.begin(), holds.begin() + std::ptrdiff_t(holds.size() / 2), holds.end());
                holds_text += fmt::format(" {:.0f} / {:.0f}; {:.0f} |", holds[holds.size() / 2], mean, broken);
            }
            std::nth_element(moves.begin(), moves.begin() + std::ptrdiff_t(moves.size() / 2), moves.end());
            holds_text += fmt::format(" {:.0f} |\n", moves.empty() ? 0.0 : moves[moves.size() / 2]);
        }
        print_if("holds", holds_text);
        if (!csv_path.empty()) mhbs::io::write_file_atomically(csv_path, csv);
        if (!json_path.empty()) {
            std::string text = "[\n";
            for (std::size_t k = 0; k < checks.size(); ++k) text += checks[k].text(1) + (k + 1 < checks.size() ? ",\n" : "\n");
            mhbs::io::write_file_atomically(json_path, text + "]\n");
        }
        return 0;
    });
}
