// biaxial: the researcher's main job. Builds a specimen, consolidates it under a confining
// pressure, bonds it with hydrate for (T, sigma_w), shears it, and writes the results folder
// (history.csv, summary.json, pictures) as it goes.
#include <algorithm>
#include <cstdio>
#include <exception>
#include <stdexcept>
#include <filesystem>
#include <string>
#include <variant>

#include <fmt/format.h>

#include "common/arguments.hpp"
#include "common/biaxial_options.hpp"
#include "common/run_main.hpp"
#include "mhbs/protocol/biaxial_pictures.hpp"
#include "mhbs/protocol/rate_check.hpp"
#include "mhbs/protocol/biaxial_output.hpp"
#include "mhbs/protocol/biaxial_protocol.hpp"
#include "mhbs/protocol/checkpoint.hpp"

namespace {

using mhbs_examples::arguments;
using mhbs_examples::usage_error;

arguments make_arguments() {
    return arguments(
        "biaxial",
        "Biaxial test of a methane-hydrate-bonded DEM specimen (mhbs). Defaults: 1,500 discs (about 205 x 410 mm),\n"
        "274 K, 10 MPa water pressure, 1 MPa confining, strain rate 0.0625 1/s, sheared to 15 % axial strain; bond law\n"
        "stiff_debris + bridge (docs/calibration.md). Halving the default rate lowers the 1,500-disc peak by about 5 %\n"
        "(--check-rate measures it); a specimen twice as high needs half the rate.",
        {
            {"temperature", "K", "temperature T (200-330 K; default 274)", false},
            {"water-pressure", "Pa", "pore water pressure sigma_w (0-100e6 Pa; default 10e6)", false},
            {"confining", "Pa", "effective confining pressure sigma_3 (default 1e6)", false},
            {"particles", "N", "number of discs; sets the specimen size at aspect 1:2 (default 1500)", false},
            {"void-ratio", "e", "target planar void ratio (0.19-1; default 0.27)", false},
            {"strain-rate", "1/s", "axial strain rate of the shear stage (default 0.0625; the source used 8.33e-4)", false},
            {"max-strain", "eps", "axial strain at which shearing stops (default 0.15)", false},
            {"consolidation-rate", "1/s",
             "largest platen strain rate while consolidating (default twice --strain-rate; fix it to keep one "
             "specimen across a rate study)", false},
            {"sample-strain", "eps", "axial strain between history rows (default 1e-4, at most a tenth of --max-strain)", false},
            {"frame-strain", "eps",
             "axial strain between frames of vtk/particles.pvd and frames/ (default 0.005, at most --max-strain; 0: none)", false},
            {"dt", "s|auto", "time step: a fixed value (refused above the stability bound) or auto (default)", false},
            {"dt-safety", "f", "automatic time step as this fraction of dt_crit (default 0.8)", false},
            {"density-scaling", "F", "multiply masses and inertias by F (quasi-static runs; default 1)", false},
            {"preset", "fast|reference|paper",
             "defaults of --particles, --strain-rate, --dt-safety and --density-scaling (given options win)", false},
            {"seed", "n", "random seed of specimen generation (default 1)", false},
            {"no-bonds", "", "the same specimen, unbonded", true},
            {"lcr", "m", "critical bonding distance l_cr (0.6e-3 to 1.5e-3 m; default 6e-4)", false},
            {"lmin", "m", "bond thickness floor l_min of --thickness constant (0 < l_min <= l_cr; default 0.1 l_cr)", false},
            {"post-failure", "eq5a|residual_caps|stiff_debris",
             "what a failed bond carries (spec section 4; default stiff_debris, chosen by docs/calibration.md)", false},
            {"thickness", "bridge|constant|gap_plus_bridge",
             "bond thickness l_b at formation (spec section 3; default bridge: max(gap, Eq. 7 bridge thickness))", false},
            {"bond-order", "consolidate_then_bond|bond_then_consolidate",
             "bond after consolidation (default) or on the generated specimen", false},
            {"check-rate", "",
             "quasi-static check: run again at half the strain rate on the same specimen (out/half_rate) and "
             "compare peak and residual q (rate_check.json)", true},
            {"side-walls", "membrane|rigid", "side boundary: flexible membranes (default) or rigid walls held at sigma_3", false},
            {"phase", "paper|signed", "phase-distance policy of the hydrate properties (default paper)", false},
            {"packing", "FILE", "read the specimen from a packing file instead of generating it", false},
            {"out", "DIR", "results folder (default out/biaxial)", false},
            {"checkpoint-every", "eps",
             "write a checkpoint into OUT/checkpoints each time the axial strain grows by eps while shearing "
             "(and every --checkpoint-steps steps while consolidating); the newest two are kept", false},
            {"checkpoint-steps", "N", "steps between checkpoints while consolidating (default 50000 with --checkpoint-every)",
             false},
            {"resume", "DIR", "continue the run in DIR from its newest valid checkpoint (its options come from the "
             "checkpoint; only --threads and --quiet may be given)", false},
            {"threads", "N", "OpenMP threads, 1 to the hardware threads of this machine (default: all)", false},
            {"quiet", "", "no progress output", true},
        });
}

// Defaults that --preset changes (docs/speed-accuracy.md gives the measured error and cost of each).
using preset = mhbs_examples::biaxial_defaults;

preset preset_from(const arguments& a) {
    const std::string name = a.text("preset", "");
    if (name.empty()) return {};
    if (name == "fast") return {400, 0.5, 0.95, 1.0};
    if (name == "reference") return {1500, 0.25, 0.5, 1.0};
    if (name == "paper") return {24000, 8.33e-4, 0.8, 300.0};  // dt ~1e-5 s after bonding: F = (1e-5 / 5.8e-7)^2
    throw usage_error(fmt::format("--preset must be 'fast', 'reference' or 'paper', got '{}'", name));
}

mhbs::protocol::biaxial_settings settings_from(const arguments& a) {
    mhbs::protocol::biaxial_settings s = mhbs_examples::common_biaxial_settings(a, preset_from(a));
    s.consolidation_rate = a.number("consolidation-rate", 0.0);  // 0: twice the shear rate
    s.bonds = !a.has("no-bonds");
    s.l_cr = a.number("lcr", 6.0e-4);
    s.l_min = a.number("lmin", 0.1 * s.l_cr);
    const std::string sides = a.text("side-walls", "membrane");
    if (sides == "membrane") s.sides = mhbs::protocol::side_choice::membrane;
    else if (sides == "rigid") s.sides = mhbs::protocol::side_choice::rigid_walls;
    else throw usage_error(fmt::format("--side-walls must be 'membrane' or 'rigid', got '{}'", sides));
    const std::string phase = a.text("phase", "paper");
    if (phase == "paper") s.phase = mhbs::protocol::phase_choice::paper;
    else if (phase == "signed") s.phase = mhbs::protocol::phase_choice::signed_;
    else throw usage_error(fmt::format("--phase must be 'paper' or 'signed', got '{}'", phase));
    const std::string dt = a.text("dt", "auto");
    if (dt != "auto") {
        s.time_step.mode = mhbs::time_step_mode::fixed;
        s.time_step.dt = a.number("dt", 0.0);
    }
    s.packing_file = a.text("packing", "");
    s.post_failure = mhbs::contact::post_failure_from(a.text("post-failure", "stiff_debris"), "--post-failure");
    s.thickness = mhbs::contact::bond_thickness_from(a.text("thickness", "bridge"), "--thickness");
    const std::string order = a.text("bond-order", "consolidate_then_bond");
    if (order == "consolidate_then_bond") s.order = mhbs::protocol::bond_order::consolidate_then_bond;
    else if (order == "bond_then_consolidate") s.order = mhbs::protocol::bond_order::bond_then_consolidate;
    else
        throw usage_error(fmt::format(
            "--bond-order must be 'consolidate_then_bond' or 'bond_then_consolidate', got '{}'", order));
    return s;
}


/// One test into `out`, from its start or (from != nullptr) from a checkpoint of it.
mhbs::protocol::biaxial_result run_one(const mhbs::protocol::biaxial_settings& settings, const std::string& out,
                                       double frame_strain, bool quiet, const mhbs::protocol::checkpoint_settings& ck,
                                       const mhbs::protocol::checkpoint_file* from = nullptr) {
    // Constructing the test checks the hydrate state before any work or file.
    using any_test = std::variant<mhbs::protocol::biaxial_test, mhbs::protocol::rigid_biaxial_test>;
    any_test test = settings.sides == mhbs::protocol::side_choice::membrane ? any_test(std::in_place_index<0>, settings)
                                                                             : any_test(std::in_place_index<1>, settings);
    mhbs::protocol::biaxial_output output(out, settings, from != nullptr);
    mhbs::protocol::attach_pictures(output);
    if (!from) output.set_frame_strain(frame_strain);
    mhbs::protocol::biaxial_observer terminal;
    if (!quiet) {
        terminal.log = [](const std::string& stage, const std::string& msg) { fmt::print(stderr, "[{}] {}\n", stage, msg); };
        terminal.progress = [](const std::string& stage, double fraction, const mhbs::protocol::biaxial_sample& m,
                               double steps_per_second, double seconds_left) {
            if (stage == "shear")
                fmt::print(stderr, "[shear] eps_a {:6.2f} %  q {:8.1f} kPa  eps_v {:6.2f} %  broken {:6d}  {:8.0f} steps/s  "
                                   "{:5.0f} s left ({:3.0f} %)\n",
                           100 * m.eps_a, m.q / 1e3, 100 * m.eps_v, m.broken[0] + m.broken[1] + m.broken[2] + m.broken[3],
                           steps_per_second, seconds_left, 100 * fraction);
            else
                fmt::print(stderr, "[{}] step {:8d}  platen {:8.1f} kPa  unbalanced {:8.2e}  {:8.0f} steps/s\n", stage,
                           m.step, m.sigma_1 / 1e3, m.unbalanced_ratio, steps_per_second);
        };
    }
    const auto res = std::visit(
        [&](auto& t) { return from ? t.resume(*from, output.observer(terminal), ck) : t.run(output.observer(terminal), ck); },
        test);
    output.finish(res);
    const auto& last = res.history.back();
    fmt::print("peak q {:.1f} kPa at eps_a {:.2f} %, residual q {:.1f} kPa, bonds {} initial / {} broken "
               "(tension {}, compression {}, shear-tension {}, shear-compression {}), {} steps in {:.1f} s "
               "({:.0f} steps/s)\n",
               res.peak_q / 1e3, 100 * res.eps_a_at_peak, res.residual_q / 1e3, res.bonds_initial,
               last.broken[0] + last.broken[1] + last.broken[2] + last.broken[3], last.broken[0], last.broken[1],
               last.broken[2], last.broken[3], res.steps, res.wall_seconds, double(res.steps) / res.wall_seconds);
    std::string pictures;
    for (const char* name : {"stress_strain.png", "specimen_O.png", "specimen_B.png", "specimen_E.png"})
        if (std::filesystem::exists(out + "/" + name)) pictures += fmt::format(", {}", name);
    fmt::print("results in {}/ (history.csv, summary.json{}; ParaView: vtk/states.pvd{})\n", out, pictures,
               output.frames_written() ? fmt::format(", vtk/particles.pvd with {} frames", output.frames_written()) : "");
    return res;
}

}  // namespace

/// --resume DIR: the checkpoint's run, with --threads and --quiet the only options allowed.
int resume_run(const arguments& args) {
    for (const auto& name : args.given())
        if (name != "resume" && name != "threads" && name != "quiet")
            throw usage_error(fmt::format("--{} cannot be given with --resume: the run's options come from its checkpoint", name));
    const std::string dir = args.text("resume", "");
    std::vector<std::string> report;
    const auto file = mhbs::protocol::newest_valid_checkpoint(dir + "/checkpoints", "", report);
    for (const auto& line : report) fmt::print(stderr, "[resume] {}\n", line);
    auto settings = mhbs::protocol::biaxial_test::settings_of(file);
    if (args.has("threads")) {
        settings.threads = mhbs_examples::common_biaxial_settings(args).threads;  // checked like a fresh run's
        settings.specimen.threads = settings.threads;
    }
    mhbs::protocol::checkpoint_settings ck;
    ck.directory = dir + "/checkpoints";
    run_one(settings, dir, 0.0, args.has("quiet"), ck, &file);
    return 0;
}

int main(int argc, char** argv) {
    return mhbs_examples::run_main("biaxial", [&] {
        arguments args = make_arguments();
        args.parse(argc, argv);
        if (args.help()) {
            fmt::print("{}", args.usage());
            return 0;
        }
        if (args.has("resume")) return resume_run(args);
        auto settings = settings_from(args);
        const std::string out = args.text("out", "out/biaxial");
        settings.validate();
        const double frame_strain = args.number("frame-strain", std::min(0.005, settings.max_strain));
        mhbs::require_in_closed("--frame-strain", frame_strain, 0.0, settings.max_strain);
        const bool quiet = args.has("quiet");
        const bool check_rate = args.has("check-rate");
        mhbs::protocol::checkpoint_settings ck;
        if (args.has("checkpoint-every")) {
            if (check_rate) throw usage_error("--checkpoint-every cannot be combined with --check-rate (two runs in one)");
            ck.directory = out + "/checkpoints";
            ck.every_strain = args.number("checkpoint-every", 0.0);
            mhbs::require_in_open_closed("--checkpoint-every", ck.every_strain, 0.0, settings.max_strain);
            ck.every_steps = args.integer("checkpoint-steps", 50000);
            mhbs::require_in_closed("--checkpoint-steps", double(ck.every_steps), 0.0, 1e12);
        } else if (args.has("checkpoint-steps")) {
            throw usage_error("--checkpoint-steps needs --checkpoint-every");
        }
        // The halving check shears the same specimen twice: fix the consolidation rate for both runs.
        if (check_rate && settings.consolidation_rate == 0) settings.consolidation_rate = 2 * settings.strain_rate;
        try {
            const auto first = run_one(settings, out, frame_strain, quiet, ck);
            if (check_rate) {
                auto half = settings;
                half.strain_rate = 0.5 * settings.strain_rate;
                const std::string half_out = out + "/half_rate";
                if (!quiet)
                    fmt::print(stderr, "[check-rate] the same specimen at {:.4g} 1/s into {}\n", half.strain_rate, half_out);
                const auto second = run_one(half, half_out, frame_strain, quiet, {});
                const auto check = mhbs::protocol::halving_check(first, second, settings.strain_rate);
                check.to_json().save(out + "/rate_check.json");
                fmt::print("{}\n", check.describe());
            }
        } catch (const mhbs::invalid_parameter&) {
            throw;
        } catch (const std::exception& e) {
            throw std::runtime_error(fmt::format("run stopped: {}", e.what()));
        }
        return 0;
    });
}
