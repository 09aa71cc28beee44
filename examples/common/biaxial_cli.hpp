// The command line of examples/biaxial: its options, presets and how they make biaxial_settings.
// A header so that the fuzz harness (tests/fuzz) feeds hostile command lines through the same code.
#pragma once

#include <algorithm>
#include <optional>
#include <string>

#include <fmt/format.h>

#include "arguments.hpp"
#include "biaxial_options.hpp"
#include "mhbs/contact/bond_policies.hpp"
#include "mhbs/protocol/biaxial_settings.hpp"

namespace mhbs_examples::biaxial_cli {

inline arguments make_arguments() {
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
            {"loading", "constant_rate|equilibrium",
             "shear driver: the platen at a constant --strain-rate (default), or by --strain-increment steps, each "
             "held until the specimen is in equilibrium (docs/biaxial.md, 'Loading')", false},
            {"strain-increment", "eps",
             "equilibrium loading: axial strain per increment (0 < eps <= --sample-strain; default 1e-4)", false},
            {"max-increment", "eps",
             "equilibrium loading: increments double after each quiet one (fewer bonds broke than 1e-4 of "
             "those formed) up to eps, and fall back to --strain-increment after any other (default: fixed)", false},
            {"tolerance", "r",
             "equilibrium loading: unbalanced force ratio that ends a relaxation (0 < r < 0.1; default 1e-4)", false},
            {"side-tolerance", "f",
             "equilibrium loading: largest unbalance of the side boundary (net force on the membrane "
             "chains over their confining force; a servo wall's load error) "
             "that ends a relaxation (0 < f < 0.5; default 0.005)", false},
            {"platen-rate", "1/s",
             "equilibrium loading: mean axial strain rate of the platen during a move (0 < r <= 100; default 0.0625)",
             false},
            {"move", "platen|affine",
             "equilibrium loading: a move drives the top platen alone (default), or the platen and an affine "
             "vertical velocity field through the specimen", false},
            {"quiet-share", "f",
             "equilibrium loading: an increment is quiet (the next may double) when fewer bonds broke in it than "
             "this share of those formed, and at most none when that is below one bond (0 <= f < 1; default 1e-4)",
             false},
            {"max-relax-steps", "N",
             "equilibrium loading: step cap of one relaxation, reported when reached (1 to 1e9; default 200000)", false},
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
            {"preset", "fast|reference|full-size|paper",
             "defaults of --particles, --strain-rate, --dt-safety, --density-scaling, --max-strain, --sample-strain, "
             "--loading and the driver's knobs (given options win; docs/speed-accuracy.md, 'Presets')", false},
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
            {"check-convergence", "tolerance|increment",
             "quasi-static check of the equilibrium loading: run again with half the tolerance (out/half_tolerance) "
             "or half the increment (out/half_increment) on the same specimen and compare (convergence.json)",
             false},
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
struct preset {
    mhbs_examples::biaxial_defaults common;
    const char* loading = "constant_rate";
    std::optional<double> tolerance{}, side_tolerance{};  // empty: the equilibrium driver's own defaults
    const char* move = "platen";
    std::optional<double> increment{}, max_increment{};
};

inline preset preset_from(const arguments& a) {
    const std::string name = a.text("preset", "");
    if (name.empty()) return {};
    if (name == "fast") return {{400, 0.5, 0.95, 1.0}};
    // The converged run of docs/speed-accuracy.md: the driver's default with its tolerances halved.
    if (name == "reference") return {{1500, 0.0625, 0.8, 1.0}, "equilibrium", 5.0e-5, 2.5e-3};
    if (name == "paper") return {{24000, 8.33e-4, 0.8, 300.0}};  // dt ~1e-5 s after bonding: F = (1e-5 / 5.8e-7)^2
    // The full-size test of docs/biaxial.md: small increments, the setting whose peak cascade
    // breaks what the source's 5 %/min breaks (docs/calibration.md section 4).
    if (name == "full-size")
        return {{24000, 0.0625, 0.8, 1.0, 0.10, 2.0e-4}, "equilibrium", {}, {}, "affine", 2.5e-5, 2.0e-4};
    throw usage_error(fmt::format("--preset must be 'fast', 'reference', 'full-size' or 'paper', got '{}'", name));
}

inline mhbs::protocol::biaxial_settings settings_from(const arguments& a) {
    const preset chosen = preset_from(a);
    mhbs::protocol::biaxial_settings s = mhbs_examples::common_biaxial_settings(a, chosen.common);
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
    s.loading = mhbs::protocol::loading_from(a.text("loading", chosen.loading), "--loading");
    auto& e = s.equilibrium;
    e.increment = a.number("strain-increment", std::min(chosen.increment.value_or(e.increment), s.sample_strain));
    // A preset's largest increment shrinks with a short --max-strain, as --sample-strain does.
    e.max_increment = a.number("max-increment", std::min(chosen.max_increment.value_or(0.0), 0.1 * s.max_strain));
    e.tolerance = a.number("tolerance", chosen.tolerance.value_or(e.tolerance));
    e.side_tolerance = a.number("side-tolerance", chosen.side_tolerance.value_or(e.side_tolerance));
    e.platen_rate = a.number("platen-rate", e.platen_rate);
    e.quiet_share = a.number("quiet-share", e.quiet_share);
    e.max_relax_steps = a.integer("max-relax-steps", e.max_relax_steps);
    const std::string move = a.text("move", chosen.move);
    if (move == "platen") e.move = mhbs::protocol::move_choice::platen;
    else if (move == "affine") e.move = mhbs::protocol::move_choice::affine;
    else throw usage_error(fmt::format("--move must be 'platen' or 'affine', got '{}'", move));
    if (s.loading != mhbs::protocol::loading_choice::equilibrium)
        for (const char* knob : {"strain-increment", "max-increment", "move", "tolerance", "side-tolerance", "platen-rate", "quiet-share",
                                 "max-relax-steps"})
            if (a.has(knob)) throw usage_error(fmt::format("--{} needs --loading equilibrium", knob));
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

}  // namespace mhbs_examples::biaxial_cli
