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
#include "mhbs/core/packing.hpp"
#include "mhbs/core/warning.hpp"
#include "mhbs/hydrate/properties.hpp"
#include "mhbs/hydrate/saturation.hpp"
#include "mhbs/io/packing_file.hpp"
#include "mhbs/protocol/biaxial_result.hpp"
#include "mhbs/protocol/biaxial_settings.hpp"
#include "mhbs/protocol/consolidation.hpp"
#include "mhbs/protocol/initial_yield.hpp"
#include "mhbs/protocol/specimen_snapshot.hpp"
#include "mhbs/scene/mh_biaxial.hpp"
#include "mhbs/specimen/layered_compaction.hpp"

namespace mhbs::protocol {

namespace detail {

inline mh_properties hydrate_for(const biaxial_settings& s) {
    return s.phase == phase_choice::paper ? hydrate_properties<paper_phase>(s.temperature, s.water_pressure, s.rho_star)
                                          : hydrate_properties<signed_phase>(s.temperature, s.water_pressure, s.rho_star);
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

    biaxial_result run(const biaxial_observer& obs = {}) {
        const double t_start = detail::clock_seconds();
        biaxial_result res;
        res.hydrate = hydrate_;
        auto log = [&](const std::string& stage, const std::string& msg) {
            if (obs.log) obs.log(stage, msg);
        };

        // (1) specimen
        packing discs;
        if (!s_.packing_file.empty()) {
            discs = io::read_packing(s_.packing_file);
            log("specimen", fmt::format("read {} discs from {}", discs.size(), s_.packing_file));
        } else {
            const auto g = specimen::generate_specimen(s_.specimen, [&](int layer, int layers, std::int64_t steps) {
                log("specimen", fmt::format("layer {}/{} compacted ({} steps)", layer, layers, steps));
            });
            discs = g.discs;
            res.layer_void_ratios = g.layer_void_ratios;
            res.generation_void_ratio = g.void_ratio;
            res.generation_steps = g.steps;
            std::string layers;
            for (double e : g.layer_void_ratios) layers += fmt::format(" {:.4f}", e);
            log("specimen", fmt::format("{} discs, void ratio {:.4f}, layer void ratios{}, largest overlap {:.2f} % "
                                        "of the mean radius",
                                        discs.size(), g.void_ratio, layers, 100 * g.max_overlap));
        }
        res.particles = discs.size();
        double r_min = 1e9, solid = 0;
        std::vector<double> diameters;
        for (std::size_t k = 0; k < discs.size(); ++k) {
            r_min = std::min(r_min, discs.r[k]);
            solid += std::numbers::pi * discs.r[k] * discs.r[k];
            diameters.push_back(2 * discs.r[k]);
        }
        std::nth_element(diameters.begin(), diameters.begin() + std::ptrdiff_t(diameters.size() / 2), diameters.end());
        const double d50 = diameters[diameters.size() / 2];
        d50_ = d50;

        // (2) membranes (or servo-controlled rigid walls) replace the side walls
        typename biaxial_simulation::settings ss;
        ss.contact.particle = s_.particle;
        ss.contact.rolling.beta = s_.rolling_beta;
        ss.contact.bond = bond_;  // no hydrate (E = 0) when bonds are off: no bond forms
        ss.density = s_.specimen.density;
        ss.time_step = s_.time_step;
        ss.threads = s_.threads;
        biaxial_simulation sim(ss, make_boundary(discs, r_min), discs);
        log("boundary", fmt::format("{}, dt = {:.4g} s ({})", sim.boundary().describe(), sim.dt(),
                                    sim.critical().describe()));

        // (3) consolidation and (4) bonds, in the order the settings name
        const bool bond_first = s_.bonds && s_.order == bond_order::bond_then_consolidate;
        if (bond_first) form_bonds(sim, res, solid, log);
        consolidate(sim, s_, d50_, res, obs, log);
        const double h0 = sim.boundary().height();
        const double a0 = sim.boundary().specimen_area();
        res.void_ratio = a0 / solid - 1.0;
        if (s_.bonds && !bond_first) form_bonds(sim, res, solid, log);
        if (bond_first)
            log("bonds", fmt::format("{} of {} bonds broke during consolidation", sim.bonds().broken_total(),
                                     res.bonds_initial));

        // (5) shear
        const double rho = s_.specimen.density * s_.time_step.density_scaling;
        res.inertial_number = s_.strain_rate * d50 * std::sqrt(rho / s_.confining);
        const double m50 = rho * std::numbers::pi * d50 * d50 / 4;
        res.inertial_number_source = s_.strain_rate * std::sqrt(m50 / s_.confining);
        log("shear", fmt::format("strain rate {:.4g} 1/s (platen {:.3g} m/s), inertial number {:.3g}{}, to {:.1f} % axial "
                                 "strain",
                                 s_.strain_rate, s_.strain_rate * h0, res.inertial_number,
                                 res.inertial_number < 1e-3 ? "" : " (>= 1e-3: not quasi-static)",
                                 100 * s_.max_strain));
        // I < 1e-3 is necessary, not sufficient, for bonded specimens: their peak depends on the
        // platen speed well below it (the halving check of docs/calibration.md decides).
        shear(sim, res, obs, h0, a0, t_start);
        res.peak_in_ramp = res.peak_q > 0 && res.eps_a_at_peak <= s_.ramp_strain;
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

private:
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
    double d50_ = 7.5e-3;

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

    void shear(biaxial_simulation& sim, biaxial_result& res, const biaxial_observer& obs, double h0, double a0,
               double t_start) {
        const double t0 = detail::clock_seconds();
        const std::int64_t step0 = sim.step_count();
        // The platen speeds up linearly over the first ramp_strain of the test: a sudden start sends a
        // stress wave through the stiff bonded specimen that breaks bonds no quasi-static test would.
        const double v_target = -s_.strain_rate * h0;
        const double ramp_time = 2.0 * s_.ramp_strain / s_.strain_rate;
        const double t_shear = sim.time();
        biaxial_sample start = measure(sim, h0, a0);
        start.wall_seconds = t0 - t_start;
        res.history.push_back(start);
        res.states.push_back({'O', 0.0, start.q});
        if (obs.sample) obs.sample(start, res);

        const std::array<std::pair<char, double>, 3> fixed{{{'C', 0.02}, {'D', 0.06}, {'E', 0.10}}};
        std::size_t next_fixed = 0;
        double next_sample = s_.sample_strain;
        double next_frame = obs.frame_strain;
        initial_yield yield(std::max(5 * s_.sample_strain, s_.ramp_strain));
        double last_report = t0;
        while (true) {
            const double eps = (h0 - sim.boundary().height()) / h0;
            if (eps >= s_.max_strain) break;
            sim.set_bond_tag(eps);
            sim.boundary().set_top_velocity(v_target * std::min(1.0, (sim.time() - t_shear) / ramp_time));
            sim.step();
            // O is drawn after the first step of shear (the platen has barely moved): forming bonds
            // rebuilt the contact list, whose force columns are filled again only by a step.
            if (sim.step_count() == step0 + 1) snapshot('O', sim, res, obs);
            const double eps_now = (h0 - sim.boundary().height()) / h0;
            while (next_fixed < fixed.size() && eps_now >= fixed[next_fixed].second &&
                   fixed[next_fixed].second <= s_.max_strain + 1e-12) {
                const biaxial_sample m = measure(sim, h0, a0);
                res.states.push_back({fixed[next_fixed].first, m.eps_a, m.q});
                snapshot(fixed[next_fixed].first, sim, res, obs);
                ++next_fixed;
            }
            if (eps_now + 1e-12 < next_sample) continue;
            next_sample += s_.sample_strain;
            biaxial_sample m = measure(sim, h0, a0);
            const auto& prev = res.history.back();
            const double broken_now = double(m.broken[0] + m.broken[1] + m.broken[2] + m.broken[3]);
            const double broken_before = double(prev.broken[0] + prev.broken[1] + prev.broken[2] + prev.broken[3]);
            m.breakage_rate = m.eps_a > prev.eps_a ? (broken_now - broken_before) / (m.eps_a - prev.eps_a) : 0.0;
            m.wall_seconds = detail::clock_seconds() - t_start;
            res.history.push_back(m);
            if (obs.sample) obs.sample(m, res);
            if (obs.frame && obs.frame_strain > 0 && m.eps_a + 1e-12 >= next_frame) {
                while (next_frame <= m.eps_a + 1e-12) next_frame += obs.frame_strain;
                obs.frame(take_snapshot('F', sim, m.eps_a), res);
            }
            if (yield.add(m.eps_a, m.q)) {
                res.states.push_back({'A', m.eps_a, m.q});
                snapshot('A', sim, res, obs);
            }
            if (m.q > res.peak_q) {
                res.peak_q = m.q;
                res.eps_a_at_peak = m.eps_a;
                snapshot('B', sim, res, obs);  // the observer keeps the latest peak
            }
            const double now = detail::clock_seconds();
            if (obs.progress && now - last_report > 1.0) {
                last_report = now;
                const double fraction = m.eps_a / s_.max_strain;
                const double rate = double(sim.step_count() - step0) / std::max(now - t0, 1e-9);
                const double left = fraction > 0 ? (now - t0) * (1 - fraction) / fraction : -1.0;
                obs.progress("shear", fraction, m, rate, left);
            }
        }
        res.states.push_back({'B', res.eps_a_at_peak, res.peak_q});
        std::stable_sort(res.states.begin(), res.states.end(),
                         [](const state_marker& a, const state_marker& b) { return a.eps_a < b.eps_a; });
        const double end = res.history.back().eps_a;
        double sum = 0;
        int count = 0;
        for (const auto& m : res.history)
            if (m.eps_a >= end - 0.02) {
                sum += m.q;
                ++count;
            }
        res.residual_q = count ? sum / count : 0.0;
    }
};

using biaxial_test = basic_biaxial_test<mh_biaxial<double>>;
using rigid_biaxial_test = basic_biaxial_test<mh_biaxial_rigid<double>>;

}  // namespace mhbs::protocol
