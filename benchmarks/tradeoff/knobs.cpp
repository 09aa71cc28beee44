// knobs: the bonded biaxial test of examples/biaxial.cpp on the compile-time knobs `biaxial` has no
// option for (docs/speed-accuracy.md, "Knobs not re-measured on today's model"):
//
//   --scalar float            mhbs::mh_biaxial<float> (Verlet list, skin 1e-3 m)
//   --neighbour cells         linked cells rebuilt every step (neighbour::linked_cells, skin 0), double
//   --skin m                  the Verlet list of mh_biaxial<double> with this skin (default 1e-3 m)
//
// Three scenes, not a product of policies: the float scene, the linked-cell scene, and a Verlet
// scene whose skin is a runtime value. The protocol (mhbs::protocol::basic_biaxial_test), the result
// folder (biaxial_output: history.csv, timing.csv, summary.json, particle files) and the pictures are
// the same as those of `biaxial`. summary.json gets four more top-level keys: scalar, neighbour,
// skin and neighbour_rebuilds (the number of neighbour searches; -1 for the float scene, which uses
// the library's linked_cells_with_skin unchanged).
//
// The protocol builds the simulation's settings itself and does not take a skin. The skin scene's
// policy is therefore neighbour::linked_cells_with_skin with a parameters struct whose default skin is read from
// `runtime_skin`, set from --skin before the test runs. At --skin 1e-3 it computes what
// mh_biaxial<double> computes (the same search, the same trigger, the same skin); the study's
// knob rows compare it with `biaxial` itself.
#include <atomic>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <string>
#include <variant>

#include <fmt/format.h>

#include "../../examples/common/arguments.hpp"
#include "../../examples/common/biaxial_options.hpp"
#include "mhbs/neighbour/linked_cells.hpp"
#include "mhbs/protocol/biaxial_output.hpp"
#include "mhbs/protocol/biaxial_pictures.hpp"
#include "mhbs/protocol/biaxial_protocol.hpp"

namespace {

using mhbs_examples::arguments;
using mhbs_examples::usage_error;

// Neighbour searches since the start (one per rebuild, plus the simulation's overlap check).
std::atomic<long long> searches{0};

double runtime_skin = 1.0e-3;

/// neighbour::linked_cells_with_skin with its skin taken from `runtime_skin` when the settings are made.
struct runtime_skin_verlet {
    struct parameters {
        double skin = runtime_skin;
        void validate() const { mhbs::require_positive("neighbour.skin", skin); }
    };
    template <class S, class Boundary>
    static void candidates(const mhbs::particle_store<S>& p, const Boundary& box, double margin,
                           std::vector<mhbs::particle_pair>& out) {
        ++searches;
        mhbs::neighbour::linked_cells_with_skin::candidates(p, box, margin, out);
    }
};

/// neighbour::linked_cells (skin 0: a search every step), counted.
struct counted_linked_cells {
    using parameters = mhbs::neighbour::linked_cells::parameters;
    template <class S, class Boundary>
    static void candidates(const mhbs::particle_store<S>& p, const Boundary& box, double margin,
                           std::vector<mhbs::particle_pair>& out) {
        ++searches;
        mhbs::neighbour::linked_cells::candidates(p, box, margin, out);
    }
};

template <class Neighbour, class S = double>
using bonded_membrane_scene =
    mhbs::simulation<mhbs::scene_config<S, mhbs::contact::mh_bonded_law, mhbs::integrate::damped_leapfrog, Neighbour,
                                        mhbs::boundary::flexible_membrane>>;

using skin_test = mhbs::protocol::basic_biaxial_test<bonded_membrane_scene<runtime_skin_verlet>>;
using float_test = mhbs::protocol::basic_biaxial_test<mhbs::mh_biaxial<float>>;
using cells_test = mhbs::protocol::basic_biaxial_test<bonded_membrane_scene<counted_linked_cells>>;

arguments make_arguments() {
    return arguments(
        "knobs",
        "The bonded biaxial test of `biaxial` (membranes, automatic dt) on a compile-time knob `biaxial` has no\n"
        "option for: float scalars, linked cells rebuilt every step, or a Verlet skin. Writes the same result\n"
        "folder as `biaxial` (docs/speed-accuracy.md).",
        {
            {"scalar", "double|float", "scalar type (float: mh_biaxial<float>, Verlet skin 1e-3 m; default double)", false},
            {"neighbour", "verlet|cells", "Verlet list (default) or linked cells rebuilt every step (double only)", false},
            {"skin", "m", "Verlet skin (double and verlet only; 1e-5 to 5e-3 m; default 1e-3)", false},
            {"temperature", "K", "temperature T (default 274)", false},
            {"water-pressure", "Pa", "pore water pressure sigma_w (default 10e6)", false},
            {"confining", "Pa", "effective confining pressure sigma_3 (default 1e6)", false},
            {"particles", "N", "number of discs (default 1500)", false},
            {"void-ratio", "e", "target planar void ratio (default 0.27)", false},
            {"strain-rate", "1/s", "axial strain rate of the shear stage (default 0.0625)", false},
            {"max-strain", "eps", "axial strain at which shearing stops (default 0.15)", false},
            {"sample-strain", "eps", "axial strain between history rows (default 1e-4)", false},
            {"dt-safety", "f", "automatic time step as this fraction of dt_crit (default 0.8)", false},
            {"density-scaling", "F", "multiply masses and inertias by F (default 1)", false},
            {"seed", "n", "random seed of specimen generation (default 1)", false},
            {"out", "DIR", "results folder (default out/knobs)", false},
            {"threads", "N", "OpenMP threads (default: all cores)", false},
            {"quiet", "", "no progress output", true},
        });
}

// The options shared with examples/biaxial.cpp (examples/common/biaxial_options.hpp; without presets,
// packing files, rigid side walls, fixed dt and the l_cr / l_min / phase options, which the knob rows
// do not vary).
mhbs::protocol::biaxial_settings settings_from(const arguments& a) { return mhbs_examples::common_biaxial_settings(a); }

}  // namespace

int main(int argc, char** argv) {
    arguments args = make_arguments();
    mhbs::protocol::biaxial_settings settings;
    std::string out, scalar, neighbour;
    try {
        args.parse(argc, argv);
        if (args.help()) {
            fmt::print("{}", args.usage());
            return 0;
        }
        settings = settings_from(args);
        out = args.text("out", "out/knobs");
        scalar = args.text("scalar", "double");
        neighbour = args.text("neighbour", "verlet");
        if (scalar != "double" && scalar != "float")
            throw usage_error(fmt::format("--scalar must be 'double' or 'float', got '{}'", scalar));
        if (neighbour != "verlet" && neighbour != "cells")
            throw usage_error(fmt::format("--neighbour must be 'verlet' or 'cells', got '{}'", neighbour));
        if (scalar == "float" && neighbour != "verlet")
            throw usage_error("--scalar float runs mh_biaxial<float> (Verlet list) only");
        if (args.has("skin") && (scalar != "double" || neighbour != "verlet"))
            throw usage_error("--skin applies to the double Verlet scene only");
        runtime_skin = args.number("skin", 1.0e-3);
        mhbs::require_in_closed("--skin", runtime_skin, 1.0e-5, 5.0e-3);
        settings.validate();
    } catch (const usage_error& e) {
        fmt::print(stderr, "knobs: {}\n", e.what());
        return 2;
    } catch (const mhbs::invalid_parameter& e) {
        fmt::print(stderr, "knobs: {}\n", e.what());
        return 2;
    }
    const bool quiet = args.has("quiet");
    const double skin = neighbour == "cells" ? 0.0 : (scalar == "float" ? 1.0e-3 : runtime_skin);
    try {
        using any_test = std::variant<skin_test, float_test, cells_test>;
        any_test test = scalar == "float"      ? any_test(std::in_place_index<1>, settings)
                        : neighbour == "cells" ? any_test(std::in_place_index<2>, settings)
                                               : any_test(std::in_place_index<0>, settings);
        mhbs::protocol::biaxial_output output(out, settings);
        mhbs::protocol::attach_pictures(output);
        mhbs::protocol::biaxial_observer terminal;
        if (!quiet) {
            terminal.log = [](const std::string& stage, const std::string& msg) {
                fmt::print(stderr, "[{}] {}\n", stage, msg);
            };
            terminal.progress = [](const std::string& stage, double fraction, const mhbs::protocol::biaxial_sample& m,
                                   double steps_per_second, double) {
                fmt::print(stderr, "[{}] step {:8d}  eps_a {:6.3f} %  q {:8.1f} kPa  {:8.0f} steps/s ({:3.0f} %)\n", stage,
                           m.step, 100 * m.eps_a, m.q / 1e3, steps_per_second, 100 * fraction);
            };
        }
        fmt::print(stderr, "knobs: scalar {}, neighbour {}, skin {:g} m\n", scalar, neighbour, skin);
        const auto res = std::visit([&](auto& t) { return t.run(output.observer(terminal)); }, test);
        output.finish(res);
        const long long rebuilds = scalar == "float" ? -1 : searches.load() - 1;  // minus the overlap check
        output.summary(res)
            .string("scalar", scalar)
            .string("neighbour", neighbour)
            .number("skin", skin)
            .integer("neighbour_rebuilds", rebuilds)
            .save(out + "/summary.json");
        fmt::print("peak q {:.1f} kPa at eps_a {:.3f} %, residual q {:.1f} kPa, bonds {} initial, {} steps "
                   "({} consolidation), {} neighbour rebuilds, {:.1f} s\n",
                   res.peak_q / 1e3, 100 * res.eps_a_at_peak, res.residual_q / 1e3, res.bonds_initial, res.steps,
                   res.consolidation_steps, rebuilds, res.wall_seconds);
        fmt::print("results in {}/ (history.csv, summary.json)\n", out);
    } catch (const mhbs::invalid_parameter& e) {
        fmt::print(stderr, "knobs: {}\n", e.what());
        return 2;
    } catch (const std::exception& e) {
        fmt::print(stderr, "knobs: run stopped: {}\n", e.what());
        return 1;
    }
    return 0;
}
