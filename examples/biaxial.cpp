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
#include "common/biaxial_cli.hpp"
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
using mhbs_examples::biaxial_cli::make_arguments;
using mhbs_examples::biaxial_cli::settings_from;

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
        const std::string check_knob = args.text("check-convergence", "");
        const bool equilibrium = settings.loading == mhbs::protocol::loading_choice::equilibrium;
        if (check_rate && equilibrium)
            throw usage_error("--check-rate halves the constant strain rate; with --loading equilibrium use "
                              "--check-convergence tolerance|increment");
        if (!check_knob.empty() && !equilibrium)
            throw usage_error("--check-convergence needs --loading equilibrium (a constant rate is checked by --check-rate)");
        if (!check_knob.empty() && check_knob != "tolerance" && check_knob != "increment")
            throw usage_error(fmt::format("--check-convergence must be 'tolerance' or 'increment', got '{}'", check_knob));
        mhbs::protocol::checkpoint_settings ck;
        if (args.has("checkpoint-every")) {
            if (check_rate || !check_knob.empty())
                throw usage_error("--checkpoint-every cannot be combined with --check-rate or --check-convergence "
                                  "(two runs in one)");
            ck.directory = out + "/checkpoints";
            ck.every_strain = args.number("checkpoint-every", 0.0);
            mhbs::require_in_open_closed("--checkpoint-every", ck.every_strain, 0.0, settings.max_strain);
            ck.every_steps = args.integer("checkpoint-steps", 50000);
            mhbs::require_in_closed("--checkpoint-steps", double(ck.every_steps), 0.0, 1e12);
        } else if (args.has("checkpoint-steps")) {
            throw usage_error("--checkpoint-steps needs --checkpoint-every");
        }
        // The halving check shears the same specimen twice: fix the consolidation rate for both runs.
        if ((check_rate || !check_knob.empty()) && settings.consolidation_rate == 0)
            settings.consolidation_rate = 2 * settings.strain_rate;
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
            if (!check_knob.empty()) {
                auto half = settings;
                // "tolerance" halves both parts of it: the unbalanced force ratio and the stress error.
                double& knob = check_knob == "tolerance" ? half.equilibrium.tolerance : half.equilibrium.increment;
                const double value = knob;
                knob *= 0.5;
                if (check_knob == "tolerance") half.equilibrium.side_tolerance *= 0.5;
                if (check_knob == "increment") half.equilibrium.max_increment *= 0.5;  // the whole ladder
                const std::string half_out = out + "/half_" + check_knob;
                if (!quiet)
                    fmt::print(stderr, "[check-convergence] the same specimen at {} {:.4g} into {}\n", check_knob, knob,
                               half_out);
                const auto second = run_one(half, half_out, frame_strain, quiet, {});
                const auto check = mhbs::protocol::halving_check(first, second, value, check_knob);
                check.to_json().save(out + "/convergence.json");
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
