// The biaxial test protocol (spec section 8) on the one MH-biaxial simulation type.
//
//   (1) generate the unbonded specimen between rigid walls (or read a packing file);
//   (2) replace the side walls by flexible membranes;
//   (3) consolidate: membranes apply sigma_3, a stress-controlled top platen brings each platen's
//       stress to sigma_3 (within tolerance) and the unbalanced force ratio below its bound;
//   (4) form MH bonds with the properties at (T, sigma_w) (none with bonds off, or where L <= 0);
//   (5) shear: the top platen moves down at eps_dot H0; the membranes keep holding sigma_3.
//
// The runner reports through an observer so that files, pictures and terminal progress stay out of
// the physics; `biaxial_output` (biaxial_output.hpp) is the observer that writes a result folder.
#pragma once

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <functional>
#include <numbers>
#include <string>
#include <type_traits>
#include <vector>

#include <fmt/format.h>

#include "mhbs/boundary/concepts.hpp"
#include "mhbs/boundary/damped_servo.hpp"
#include "mhbs/core/archive.hpp"
#include "mhbs/core/packing.hpp"
#include "mhbs/core/warning.hpp"
#include "mhbs/hydrate/properties.hpp"
#include "mhbs/hydrate/saturation.hpp"
#include "mhbs/io/packing_file.hpp"
#include "mhbs/protocol/biaxial_result.hpp"
#include "mhbs/protocol/biaxial_settings.hpp"
#include "mhbs/protocol/checkpoint.hpp"
#include "mhbs/protocol/consolidation.hpp"
#include "mhbs/protocol/initial_yield.hpp"
#include "mhbs/protocol/loading.hpp"
#include "mhbs/measure/residual_strength.hpp"
#include "mhbs/protocol/specimen_snapshot.hpp"
#include "mhbs/scene/mh_biaxial.hpp"
#include "mhbs/specimen/layered_compaction.hpp"

namespace mhbs::protocol {

namespace detail {

inline mh_properties hydrate_for(const biaxial_settings& s) {
    return s.phase == phase_choice::paper ? hydrate_properties<paper_phase>(s.temperature, s.water_pressure, s.rho_star)
                                          : hydrate_properties<signed_phase>(s.temperature, s.water_pressure, s.rho_star);
}

/// Largest |eps_v| a biaxial specimen can reach while its boundary holds it: a dense granular
/// specimen changes volume by a few per cent over a test; 50 % means the boundary let go.
inline constexpr double contained_volume_strain = 0.5;

/// Stops a run whose specimen is no longer held by its boundary (a specimen that left through its
/// membrane took eps_v from 0.024 to 0.64 within 0.05 % of axial strain, and to 2.6e25 by 12 %), instead
/// of finishing with numbers nobody should read. The rows so far are kept by the caller.
inline void check_contained(const biaxial_sample& m, double confining) {
    if (std::isfinite(m.q) && std::isfinite(m.eps_v) && std::abs(m.eps_v) <= contained_volume_strain) return;
    throw simulation_error(m.step, fmt::format("the specimen left its boundary at eps_a = {:.4g} %: volume strain "
                                               "{:.3g} (a held specimen stays within +-{:g}), q = {:.4g} Pa, "
                                               "measured sigma_3 = {:.4g} Pa against {:.4g} Pa; the rows before "
                                               "this one are kept",
                                               100 * m.eps_a, m.eps_v, contained_volume_strain, m.q, m.sigma_3,
                                               confining));
}

}  // namespace detail

/// The protocol on one simulation type: `biaxial_test` (membranes) or `rigid_biaxial_test`.
template <class Simulation>
class basic_biaxial_test {
public:
    using biaxial_simulation = Simulation;
    using boundary_type = typename Simulation::boundary_type;
    static constexpr bool membranes = std::is_same_v<boundary_type, boundary::flexible_membrane>;
    static_assert(boundary::BiaxialBoundary<boundary_type>,
                  "mhbs: the biaxial protocol needs a boundary that satisfies mhbs::boundary::BiaxialBoundary "
                  "(platens plus side boundaries held at sigma_3: flexible_membrane or servo_walls)");

    explicit basic_biaxial_test(biaxial_settings s) : s_(std::move(s)) {
        s_.validate();
        hydrate_ = detail::hydrate_for(s_);  // validates T, sigma_w, rho* and may warn (paper policy)
        if (s_.bonds)
            bond_ = contact::hydrate_bond::parameters::from(hydrate_, s_.l_cr, s_.beta_b, s_.l_min, s_.mu_b,
                                                            s_.post_failure, s_.thickness);
    }

    [[nodiscard]] const biaxial_settings& settings() const noexcept { return s_; }

    /// The scene type's name, as checkpoints record it.
    [[nodiscard]] static std::string scene_name() {
        return fmt::format("{}<{}>", membranes ? "mh_biaxial" : "mh_biaxial_rigid",
                           std::is_same_v<typename Simulation::scalar, float> ? "float" : "double");
    }

    /// Runs the whole test; with `ck.directory` set, writes checkpoints on the way (checkpoint.hpp).
    biaxial_result run(const biaxial_observer& obs = {}, const checkpoint_settings& ck = {}) {
        ck.validate();
        const double t_start = detail::clock_seconds();
        run_state st;
        st.res.hydrate = hydrate_;
        auto log = logger(obs);

        // (1) specimen
        auto& res = st.res;
        if (!s_.packing_file.empty()) {
            st.discs = io::read_packing(s_.packing_file);
            log("specimen", fmt::format("read {} discs from {}", st.discs.size(), s_.packing_file));
        } else {
            const auto g = specimen::generate_specimen(s_.specimen, [&](int layer, int layers, std::int64_t steps) {
                log("specimen", fmt::format("layer {}/{} compacted ({} steps)", layer, layers, steps));
            });
            st.discs = g.discs;
            res.layer_void_ratios = g.layer_void_ratios;
            res.generation_void_ratio = g.void_ratio;
            res.generation_steps = g.steps;
            std::string layers;
            for (double e : g.layer_void_ratios) layers += fmt::format(" {:.4f}", e);
            log("specimen", fmt::format("{} discs, void ratio {:.4f}, layer void ratios{}, largest overlap {:.2f} % "
                                        "of the mean radius",
                                        st.discs.size(), g.void_ratio, layers, 100 * g.max_overlap));
        }
        const auto& discs = st.discs;
        res.particles = discs.size();
        st.r_min = 1e9;
        std::vector<double> diameters;
        for (std::size_t k = 0; k < discs.size(); ++k) {
            st.r_min = std::min(st.r_min, discs.r[k]);
            st.solid += std::numbers::pi * discs.r[k] * discs.r[k];
            diameters.push_back(2 * discs.r[k]);
        }
        std::nth_element(diameters.begin(), diameters.begin() + std::ptrdiff_t(diameters.size() / 2), diameters.end());
        st.d50 = diameters[diameters.size() / 2];

        // (2) membranes (or servo-controlled rigid walls) replace the side walls
        biaxial_simulation sim = make_simulation(st);
        log("boundary", fmt::format("{}, dt = {:.4g} s ({})", sim.boundary().describe(), sim.dt(),
                                    sim.critical().describe()));
        // A platen that covers a history row's strain in one step gives rows of nothing but start-up
        // (density scaling 1e12 sheared 200 discs by 2 % per step). Bonds only shorten dt later.
        const bool equilibrium = s_.loading == loading_choice::equilibrium;
        // A smooth move needs a few steps to be smooth: ten at least (the driver lands any shorter
        // one on its target, and that is a jump).
        const double move_rate = equilibrium ? s_.equilibrium.platen_rate : s_.strain_rate;
        const double row_strain = equilibrium ? s_.equilibrium.increment : s_.sample_strain;
        const double steps_needed = equilibrium ? 10.0 : 1.0;
        if (steps_needed * move_rate * sim.dt() > row_strain)
            throw invalid_parameter(
                equilibrium ? "equilibrium.platen_rate" : "density_scaling",
                equilibrium ? s_.equilibrium.platen_rate : s_.time_step.density_scaling,
                fmt::format("a value that leaves at least {:g} step(s) per {}: at dt = {:.3g} s the platen covers {:.3g} "
                            "of axial strain a step at {:.4g} 1/s, against {} = {:.3g}; lower the {}",
                            steps_needed, equilibrium ? "move" : "history row", sim.dt(), move_rate * sim.dt(),
                            move_rate, equilibrium ? "the strain increment" : "sample_strain", row_strain,
                            equilibrium ? "platen rate or the density scaling" : "density scaling or the strain rate"));
        return proceed(sim, st, obs, ck, t_start);
    }

    /// The settings a checkpoint's run was started with (its first field).
    [[nodiscard]] static biaxial_settings settings_of(const checkpoint_file& f) {
        archive_reader ar(f.body, fmt::format("checkpoint '{}'", f.path));
        biaxial_settings s;
        ar(s);
        return s;
    }

    /// Continues the run saved in `f` (read_checkpoint, newest_valid_checkpoint) to its end, bit for
    /// bit as if it had never stopped. This test's settings must be those of the checkpoint (the
    /// thread count may differ); `ck.directory` says where the next checkpoints go, the intervals
    /// are the checkpoint's. The observer's restore() gets its saved state and the rows so far.
    biaxial_result resume(const checkpoint_file& f, const biaxial_observer& obs, checkpoint_settings ck) {
        const double t_start = detail::clock_seconds();
        auto [st, sim, observer_state] = load(f, ck);
        if (obs.restore) obs.restore(observer_state, st.res);
        logger(obs)("resume", fmt::format("continuing at step {} ({}, axial strain {:.4g} %)", sim.step_count(),
                                         st.phase == run_phase::shearing ? "shear" : "consolidation",
                                         st.phase == run_phase::shearing && !st.res.history.empty()
                                             ? 100 * st.res.history.back().eps_a
                                             : 0.0));
        return proceed(sim, st, obs, ck, t_start);
    }

    /// Reads and checks the whole of a checkpoint without running anything (what resume() does
    /// before it continues); throws invalid_parameter naming the cause.
    void check(const checkpoint_file& f) const {
        checkpoint_settings ck;
        (void)load(f, ck);
    }

private:
    enum class run_phase : std::uint8_t { start, consolidating, shearing };
    struct run_state;
    struct loaded;

    /// The state a checkpoint holds; `ck` takes its intervals (its directory is kept).
    loaded load(const checkpoint_file& f, checkpoint_settings& ck) const {
        const std::string what = fmt::format("checkpoint '{}'", f.path);
        if (f.scene != scene_name())
            throw invalid_parameter(what, fmt::format("is of scene type '{}', this test is '{}'", f.scene, scene_name()));
        archive_reader ar(f.body, what);
        biaxial_settings saved;
        ar(saved);
        if (comparable(saved) != comparable(s_))
            throw invalid_parameter(what, "holds a run with other settings than this test's (only the thread count may differ)");
        checkpoint_settings saved_ck;
        ar(saved_ck);
        saved_ck.directory = ck.directory;
        ck = saved_ck;
        run_state st;
        ar(st);
        st.res.hydrate = hydrate_;
        if (st.discs.size() != st.res.particles || st.discs.size() == 0)
            ar.fail(fmt::format("its specimen has {} discs, its result {}", st.discs.size(), st.res.particles));
        biaxial_simulation sim = make_simulation(st);
        ar(sim);
        if (sim.particles().size() != st.discs.size()) ar.fail("its simulation holds another number of discs");
        std::string observer_state;
        ar(observer_state);
        if (!ar.done()) ar.fail("bytes are left after its last field");
        return {std::move(st), std::move(sim), std::move(observer_state)};
    }

    /// Where the shear stage stands: what its loop carries from one history row to the next.
    struct shear_progress {
        bool started = false;
        std::int64_t step0 = 0;
        double v_target = 0, ramp_time = 0, t_shear = 0;
        std::size_t next_fixed = 0;
        double next_sample = 0, next_frame = 0, next_checkpoint = 0;
        double frame_strain = 0;  // the observer's, fixed at the start of shear
        initial_yield yield{};
        // The equilibrium driver's increment in progress (loading.hpp).
        equilibrium_increment increment{};
        double increment_size = 0;  // of the next increment
        std::int64_t increment_step0 = 0, increment_broken0 = 0;
        template <class Ar>
        void serialize(Ar& ar) {
            ar(started)(step0)(v_target)(ramp_time)(t_shear)(next_fixed)(next_sample)(next_frame)(next_checkpoint)(frame_strain)(yield);
            ar(increment)(increment_size)(increment_step0)(increment_broken0);
        }
    };

    /// Everything of a run but the simulation: its specimen, phase, result so far and loop state.
    struct run_state {
        run_phase phase = run_phase::start;
        packing discs;  // the specimen the simulation was built on
        double d50 = 0, solid = 0, r_min = 0, h0 = 0, a0 = 0;
        biaxial_result res;
        consolidation_progress consolidation;
        shear_progress shear;
        std::uint64_t checkpoints = 0;
        template <class Ar>
        void serialize(Ar& ar) {
            ar(phase)(discs)(d50)(solid)(r_min)(h0)(a0)(res)(consolidation)(shear)(checkpoints);
            if constexpr (Ar::reading)
                if (int(phase) > int(run_phase::shearing)) ar.fail(fmt::format("its phase {} is unknown", int(phase)));
        }
    };

    struct loaded {
        run_state st;
        biaxial_simulation sim;
        std::string observer_state;
    };

    static auto logger(const biaxial_observer& obs) {
        return [&obs](const std::string& stage, const std::string& msg) {
            if (obs.log) obs.log(stage, msg);
        };
    }

    /// The settings as a checkpoint compares them: all but the thread counts.
    static std::string comparable(biaxial_settings s) {
        s.threads = 0;
        s.specimen.threads = 0;
        archive_writer w;
        w(s);
        return w.bytes();
    }

    biaxial_simulation make_simulation(const run_state& st) const {
        typename biaxial_simulation::settings ss;
        ss.contact.particle = s_.particle;
        ss.contact.rolling.beta = s_.rolling_beta;
        ss.contact.bond = bond_;  // no hydrate (E = 0) when bonds are off: no bond forms
        ss.density = s_.specimen.density;
        ss.time_step = s_.time_step;
        ss.threads = s_.threads;
        return biaxial_simulation(ss, make_boundary(st.discs, st.r_min), st.discs);
    }

    void save_checkpoint(biaxial_simulation& sim, run_state& st, const biaxial_observer& obs,
                         const checkpoint_settings& ck) const {
        ++st.checkpoints;
        archive_writer w;
        w(s_)(ck)(st)(sim)(obs.save ? obs.save() : std::string());
        const auto path = write_checkpoint(ck.directory, st.checkpoints, scene_name(), w.bytes(), ck.keep);
        logger(obs)("checkpoint", fmt::format("{} at step {}", path, sim.step_count()));
    }

    /// Stages (3) to (5) from wherever `st` stands.
    biaxial_result proceed(biaxial_simulation& sim, run_state& st, const biaxial_observer& obs,
                           const checkpoint_settings& ck, double t_start) {
        auto log = logger(obs);
        auto& res = st.res;
        const bool writes = !ck.directory.empty();
        auto checkpoint = [&] { save_checkpoint(sim, st, obs, ck); };
        // (3) consolidation and (4) bonds, in the order the settings name
        const bool bond_first = s_.bonds && s_.order == bond_order::bond_then_consolidate;
        if (st.phase == run_phase::start) {
            if (bond_first) form_bonds(sim, res, st.solid, log);
            st.phase = run_phase::consolidating;
        }
        if (st.phase == run_phase::consolidating) {
            consolidate(sim, s_, st.d50, res, obs, log, st.consolidation, writes ? ck.every_steps : 0, checkpoint);
            st.h0 = sim.boundary().height();
            st.a0 = sim.boundary().specimen_area();
            res.void_ratio = st.a0 / st.solid - 1.0;
            if (s_.bonds && !bond_first) form_bonds(sim, res, st.solid, log);
            if (bond_first)
                log("bonds", fmt::format("{} of {} bonds broke during consolidation", sim.bonds().broken_total(),
                                         res.bonds_initial));
            // (5) shear
            const double d50 = st.d50;
            const double rho = s_.specimen.density * s_.time_step.density_scaling;
            res.inertial_number = s_.strain_rate * d50 * std::sqrt(rho / s_.confining);
            const double m50 = rho * std::numbers::pi * d50 * d50 / 4;
            res.inertial_number_source = s_.strain_rate * std::sqrt(m50 / s_.confining);
            if (s_.loading == loading_choice::equilibrium) {
                const auto& e = s_.equilibrium;
                log("shear", fmt::format("equilibrium loading: increments of {:.3g} axial strain at a mean {:.4g} 1/s, "
                                         "each held until the unbalanced force ratio < {:.3g} and the "
                                         "side boundary's unbalance below {:.3g} % (at most {} steps), to {:.1f} % axial strain",
                                         e.increment, e.platen_rate, e.tolerance, 100 * e.side_tolerance,
                                         e.max_relax_steps, 100 * s_.max_strain));
            } else {
                log("shear", fmt::format("strain rate {:.4g} 1/s (platen {:.3g} m/s), inertial number {:.3g}{}, to {:.1f} % "
                                         "axial strain",
                                         s_.strain_rate, s_.strain_rate * st.h0, res.inertial_number,
                                         res.inertial_number < 1e-3 ? "" : " (>= 1e-3: not quasi-static)",
                                         100 * s_.max_strain));
            }
            st.phase = run_phase::shearing;
        }
        // I < 1e-3 is necessary, not sufficient, for bonded specimens: their peak depends on the
        // platen speed well below it (the halving check of docs/calibration.md decides).
        shear(sim, st, obs, writes ? ck.every_strain : 0.0, checkpoint, t_start);
        res.peak_in_ramp = s_.loading == loading_choice::constant_rate && res.peak_q > 0 &&
                           res.eps_a_at_peak <= s_.ramp_strain;
        if (s_.loading == loading_choice::equilibrium) {
            const std::int64_t holding = res.relax_steps(), capped = res.capped_increments();
            log("shear", fmt::format("{} increments, {} shear steps of which {} held the platen still ({:.0f} per "
                                     "increment); {} relaxations stopped at the cap of {} steps",
                                     res.increments.size(), sim.step_count() - st.shear.step0, holding,
                                     res.increments.empty() ? 0.0 : double(holding) / double(res.increments.size()),
                                     capped, s_.equilibrium.max_relax_steps));
            if (capped > 0)
                warn_once("biaxial.relaxation_capped",
                          fmt::format("{} of {} increments did not reach equilibrium within {} steps (increments.csv "
                                      "lists them, capped = 1): raise --max-relax-steps or the tolerance",
                                      capped, res.increments.size(), s_.equilibrium.max_relax_steps));
        }
        if (res.peak_in_ramp) {
            const auto message = fmt::format(
                "the peak q ({:.4g} kPa at {:.3g} % axial strain) lies inside the platen's start ramp (the first "
                "{:.3g} %): it measures the start-up, not the specimen; load more slowly or shorten the ramp",
                res.peak_q / 1e3, 100 * res.eps_a_at_peak, 100 * s_.ramp_strain);
            warn_once("biaxial.peak_in_ramp", message);
        }
        res.steps = sim.step_count();
        res.dt = sim.dt();
        res.dt_crit = sim.critical().dt;
        res.wall_seconds = detail::clock_seconds() - t_start;
        return res;
    }

    template <class Log>
    void form_bonds(biaxial_simulation& sim, biaxial_result& res, double solid, Log& log) const {
        res.bonds_initial = std::int64_t(sim.form_bonds());
        bond_statistics(sim, res, sim.boundary().specimen_area() - solid);
        log("bonds", fmt::format("{} bonds formed (L = {:.5g}, E = {:.4g} MPa, sigma_c = {:.4g} MPa, sigma_t = {:.4g} "
                                 "MPa), kn_b from {:.3g} to {:.3g} N/m, S_MH = {:.3f}; dt = {:.4g} s",
                                 res.bonds_initial, hydrate_.L, hydrate_.E / 1e6, hydrate_.sigma_c / 1e6,
                                 hydrate_.sigma_t / 1e6, res.bond_stiffness_min, res.bond_stiffness_max,
                                 res.saturation, sim.dt()));
    }

    boundary_type make_boundary(const packing& discs, double r_min) const {
        if constexpr (membranes) {
            boundary::membrane_settings ms;
            ms.confining = s_.confining;
            ms.disc_radius = r_min;
            ms.spring_stiffness = s_.membrane_spring;
            ms.contact_stiffness = s_.particle.kn;
            ms.density = s_.specimen.density;
            ms.density_scaling = s_.time_step.density_scaling;
            return boundary::flexible_membrane(ms, discs.box_x0, discs.box_y0, discs.box_x1, discs.box_y1);
        } else {
            boundary::servo_wall_settings ws;
            ws.confining = s_.confining;
            return boundary_type(ws, discs.box_x0, discs.box_y0, discs.box_x1, discs.box_y1);
        }
    }

    /// Hands the observer a snapshot; named states are pushed to res.states before.
    static void snapshot(char state, const biaxial_simulation& sim, const biaxial_result& res,
                         const biaxial_observer& obs) {
        if (!obs.snapshot) return;
        const double eps = state == 'B' ? res.history.back().eps_a : (state == 'O' ? 0.0 : res.states.back().eps_a);
        obs.snapshot(take_snapshot(state, sim, eps), res);
    }

    biaxial_settings s_;
    mh_properties hydrate_{};
    contact::hydrate_bond::parameters bond_{};

    static double platen_stress(const biaxial_simulation& sim, bool top) { return protocol::platen_stress(sim, top); }

    void bond_statistics(const biaxial_simulation& sim, biaxial_result& res, double void_area) const {
        std::vector<double> radii;
        res.bond_stiffness_min = 1e300;
        res.bond_stiffness_max = 0;
        for (std::size_t k = 0; k < sim.contacts().size(); ++k) {
            const auto bond = sim.bond_at(k);
            if (bond.state != contact::bond_state::intact) continue;
            radii.push_back(bond.width / s_.beta_b);
            res.bond_stiffness_min = std::min(res.bond_stiffness_min, bond.kn);
            res.bond_stiffness_max = std::max(res.bond_stiffness_max, bond.kn);
        }
        if (radii.empty()) res.bond_stiffness_min = 0;
        res.saturation = radii.empty() ? 0.0 : hydrate_saturation(radii, s_.beta_b, void_area);
    }

    static biaxial_sample measure(const biaxial_simulation& sim, double h0, double a0) {
        const auto& b = sim.boundary();
        biaxial_sample m;
        m.step = sim.step_count();
        m.time = sim.time();
        m.eps_a = (h0 - b.height()) / h0;
        m.sigma_1 = platen_stress(sim, true);
        m.sigma_3 = 0.5 * (b.lateral_load(0) + b.lateral_load(1)) / b.height();
        m.q = m.sigma_1 - m.sigma_3;
        m.eps_v = -(b.specimen_area() - a0) / a0;
        const auto& log = sim.bonds();
        m.bonds_intact = std::int64_t(sim.intact_bonds());
        for (int k = 0; k < 4; ++k) m.broken[std::size_t(k)] = log.broken[std::size_t(k + 1)];
        m.unbalanced_ratio = sim.unbalanced_force_ratio();
        m.kinetic_energy = sim.kinetic_energy();
        m.dt = sim.dt();
        return m;
    }

    /// How far the held specimen is from equilibrium (loading.hpp).
    equilibrium_error equilibrium_now(const biaxial_simulation& sim) const {
        const auto& b = sim.boundary();
        equilibrium_error e;
        e.unbalanced = sim.unbalanced_force_ratio();
        e.sides = b.side_unbalance();
        return e;
    }

    /// The shear stage from wherever st.shear stands; a checkpoint each time the axial strain grows
    /// by `checkpoint_strain` (0: none), taken at the top of the loop, between two steps.
    template <class Checkpoint>
    void shear(biaxial_simulation& sim, run_state& st, const biaxial_observer& obs, double checkpoint_strain,
               Checkpoint&& checkpoint, double t_start) {
        auto& res = st.res;
        auto& sh = st.shear;
        const double h0 = st.h0, a0 = st.a0;
        const double t0 = detail::clock_seconds();
        const bool equilibrium = s_.loading == loading_choice::equilibrium;
        if (!sh.started) {
            sh.started = true;
            sh.step0 = sim.step_count();
            // The platen speeds up linearly over the first ramp_strain of the test: a sudden start sends
            // a stress wave through the stiff bonded specimen that breaks bonds no quasi-static test would.
            // The equilibrium driver needs no ramp: each of its moves starts and ends at rest.
            sh.v_target = -s_.strain_rate * h0;
            sh.ramp_time = 2.0 * s_.ramp_strain / s_.strain_rate;
            sh.t_shear = sim.time();
            biaxial_sample start = measure(sim, h0, a0);
            start.wall_seconds = t0 - t_start;
            res.history.push_back(start);
            res.states.push_back({'O', 0.0, start.q});
            if (obs.sample) obs.sample(start, res);
            sh.next_sample = s_.sample_strain;
            sh.frame_strain = obs.frame_strain;
            sh.next_frame = obs.frame_strain;
            sh.yield = initial_yield(std::max(5 * s_.sample_strain, equilibrium ? 0.0 : s_.ramp_strain));
            sh.next_checkpoint = checkpoint_strain;
            sh.increment_size = s_.equilibrium.increment;
            if (equilibrium) start_increment(sim, st, 0.0);
        }
        const std::int64_t piece_step0 = sim.step_count();  // the rate of this piece of the run
        const double piece_fraction0 = (h0 - sim.boundary().height()) / h0 / s_.max_strain;

        const double slack = equilibrium ? strain_slack : 0.0;  // rows and marks: see strain_slack
        double last_report = t0;
        auto report = [&](const biaxial_sample& m) {
            const double now = detail::clock_seconds();
            if (!obs.progress || now - last_report <= 1.0) return;
            last_report = now;
            const double fraction = m.eps_a / s_.max_strain;
            const double rate = double(sim.step_count() - piece_step0) / std::max(now - t0, 1e-9);
            const double done = fraction - piece_fraction0;  // of this piece, so a resumed run estimates right
            const double left = done > 0 ? (now - t0) * (1 - fraction) / done : -1.0;
            obs.progress("shear", fraction, m, rate, left);
        };
        while (true) {
            const double eps = (h0 - sim.boundary().height()) / h0;
            // The equilibrium driver ends on a held specimen, after its last increment.
            if (eps + slack >= s_.max_strain && (!equilibrium || sh.increment.done)) break;
            if (checkpoint_strain > 0 && eps + slack >= sh.next_checkpoint && (!equilibrium || sh.increment.done)) {
                while (sh.next_checkpoint <= eps + slack) sh.next_checkpoint += checkpoint_strain;
                checkpoint();
            }
            if (equilibrium) {
                if (sh.increment.done) start_increment(sim, st, eps);
                if (equilibrium_step(sim, st, obs)) {
                    const bool at_row = sh.increment.x_end / h0 + strain_slack >= sh.next_sample;
                    fixed_states(sim, st, obs, eps_of(sim, h0));
                    if (at_row) report(take_row(sim, st, obs, t_start));
                }
                continue;
            }
            sim.set_bond_tag(eps);
            sim.boundary().set_top_velocity(sh.v_target * std::min(1.0, (sim.time() - sh.t_shear) / sh.ramp_time));
            sim.step();
            // O is drawn after the first step of shear (the platen has barely moved): forming bonds
            // rebuilt the contact list, whose force columns are filled again only by a step.
            if (sim.step_count() == sh.step0 + 1) snapshot('O', sim, res, obs);
            const double eps_now = eps_of(sim, h0);
            fixed_states(sim, st, obs, eps_now);
            if (eps_now + 1e-12 < sh.next_sample) continue;
            report(take_row(sim, st, obs, t_start));
        }
        res.states.push_back({'B', res.eps_a_at_peak, res.peak_q});
        std::stable_sort(res.states.begin(), res.states.end(),
                         [](const state_marker& a, const state_marker& b) { return a.eps_a < b.eps_a; });
        const measure::residual_strength residual = measure::residual_of(res.history);
        res.residual_q = residual.mean;
        res.residual_q_std = residual.standard_deviation;
        res.residual_from = residual.from;
    }

    /// The equilibrium driver lands each move on its target strain to rounding; rows, states and the
    /// end of the test accept a strain this close below their mark.
    static constexpr double strain_slack = 1e-9;

    static double eps_of(const biaxial_simulation& sim, double h0) { return (h0 - sim.boundary().height()) / h0; }

    /// Named states C, D, E once the strain has passed theirs.
    void fixed_states(const biaxial_simulation& sim, run_state& st, const biaxial_observer& obs, double eps_now) const {
        static constexpr std::array<std::pair<char, double>, 3> fixed{{{'C', 0.02}, {'D', 0.06}, {'E', 0.10}}};
        auto& sh = st.shear;
        while (sh.next_fixed < fixed.size() && eps_now + strain_slack >= fixed[sh.next_fixed].second &&
               fixed[sh.next_fixed].second <= s_.max_strain + 1e-12) {
            const biaxial_sample m = measure(sim, st.h0, st.a0);
            st.res.states.push_back({fixed[sh.next_fixed].first, m.eps_a, m.q});
            snapshot(fixed[sh.next_fixed].first, sim, st.res, obs);
            ++sh.next_fixed;
        }
    }

    /// A history row now, with frames and states A and B; returns it.
    biaxial_sample take_row(const biaxial_simulation& sim, run_state& st, const biaxial_observer& obs,
                            double t_start) const {
        auto& res = st.res;
        auto& sh = st.shear;
        sh.next_sample += s_.sample_strain;
        biaxial_sample m = measure(sim, st.h0, st.a0);
        while (sh.next_sample <= m.eps_a + strain_slack) sh.next_sample += s_.sample_strain;
        const auto& prev = res.history.back();
        const double broken_now = double(m.broken[0] + m.broken[1] + m.broken[2] + m.broken[3]);
        const double broken_before = double(prev.broken[0] + prev.broken[1] + prev.broken[2] + prev.broken[3]);
        m.breakage_rate = m.eps_a > prev.eps_a ? (broken_now - broken_before) / (m.eps_a - prev.eps_a) : 0.0;
        m.wall_seconds = detail::clock_seconds() - t_start;
        detail::check_contained(m, s_.confining);
        res.history.push_back(m);
        if (obs.sample) obs.sample(m, res);
        if (obs.frame && sh.frame_strain > 0 && m.eps_a + strain_slack >= sh.next_frame) {
            while (sh.next_frame <= m.eps_a + strain_slack) sh.next_frame += sh.frame_strain;
            obs.frame(take_snapshot('F', sim, m.eps_a), res);
        }
        if (sh.yield.add(m.eps_a, m.q)) {
            res.states.push_back({'A', m.eps_a, m.q});
            snapshot('A', sim, res, obs);
        }
        if (m.q > res.peak_q) {
            res.peak_q = m.q;
            res.eps_a_at_peak = m.eps_a;
            snapshot('B', sim, res, obs);  // the observer keeps the latest peak
        }
        return m;
    }

    /// Starts the next increment of the equilibrium driver at axial strain `eps`: its target is the
    /// next multiple of the increment, so rows land on the same strains in every run.
    void start_increment(const biaxial_simulation& sim, run_state& st, double eps) const {
        auto& sh = st.shear;
        const auto& e = s_.equilibrium;
        // The next multiple of the increment's size: sizes are powers of two of the smallest, so
        // every target lies on the grid of the smallest.
        const double k = std::floor((eps + strain_slack) / sh.increment_size) + 1;
        const double target = std::min(k * sh.increment_size, s_.max_strain);
        // x is the platen's travel, eps h0.
        sh.increment.start(eps * st.h0, target * st.h0, sim.time(), e.platen_rate * st.h0);
        sh.increment_step0 = sim.step_count();
        sh.increment_broken0 = std::int64_t(sim.bonds().broken_total());
    }

    /// Sets the platen's velocity; under the affine move, every disc's vertical velocity changes
    /// with it in proportion to its height above the bottom platen, so the specimen follows the
    /// platen at once instead of through a stress wave from the top (the discs keep whatever they
    /// had beyond the affine field, and contacts see the affine shear through their velocities).
    void set_platen_velocity(biaxial_simulation& sim, double v) const {
        auto& b = sim.boundary();
        if (s_.equilibrium.move == move_choice::affine) {
            const double change = v - b.top_velocity(), bottom = b.bottom(), height = b.height();
            auto& pt = sim.particles();
            using S = typename biaxial_simulation::scalar;
            for (std::size_t k = 0; k < pt.size(); ++k)
                pt.vy[k] += S(change * (double(pt.y[k]) - bottom) / height);
        }
        b.set_top_velocity(v);
    }

    /// One step of the equilibrium driver; true when the increment has ended (the specimen is held
    /// in equilibrium, or its relaxation hit the cap).
    bool equilibrium_step(biaxial_simulation& sim, run_state& st, const biaxial_observer& obs) const {
        auto& sh = st.shear;
        auto& inc = sh.increment;
        auto& res = st.res;
        const double h0 = st.h0;
        if (inc.moving) {
            const double travel = h0 - sim.boundary().height();
            set_platen_velocity(sim, -inc.velocity(sim.time(), sim.dt(), travel));
            sim.set_bond_tag(travel / h0);
            sim.step();
            if (sim.step_count() == sh.step0 + 1) snapshot('O', sim, res, obs);
            if (!inc.moving) set_platen_velocity(sim, 0.0);
            return false;
        }
        // Bonds that break while the platen holds count at the strain of their increment.
        sim.set_bond_tag(inc.x_end / h0);
        sim.step();
        increment_record r;
        bool capped = false;
        if (!inc.hold_step(s_.equilibrium, [&] { return equilibrium_now(sim); }, r.error, capped)) return false;
        r.eps_begin = inc.x_begin / h0;
        r.eps_end = eps_of(sim, h0);
        r.step_begin = sh.increment_step0;
        r.relax_steps = inc.relax_steps;
        r.steps_below = inc.first_below;
        r.move_steps = sim.step_count() - sh.increment_step0 - inc.relax_steps;
        r.broken = std::int64_t(sim.bonds().broken_total()) - sh.increment_broken0;
        r.capped = capped ? 1 : 0;
        res.increments.push_back(r);
        sh.increment_size = next_increment_size(s_.equilibrium, sh.increment_size, r.broken, res.bonds_initial);
        if (obs.increment) obs.increment(r, res);
        return true;
    }
};

using biaxial_test = basic_biaxial_test<mh_biaxial<double>>;
using rigid_biaxial_test = basic_biaxial_test<mh_biaxial_rigid<double>>;

}  // namespace mhbs::protocol
