// Consolidation of a biaxial specimen (spec section 8, step 3): the side boundary holds sigma_3
// while a stress-controlled top platen (a damped servo) brings each platen's stress to sigma_3
// within tolerance and the unbalanced force ratio below its bound.
#pragma once

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <string>

#include <fmt/format.h>

#include "mhbs/boundary/damped_servo.hpp"
#include "mhbs/protocol/biaxial_result.hpp"
#include "mhbs/protocol/biaxial_settings.hpp"

namespace mhbs::protocol {

namespace detail {

inline double clock_seconds() {
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

}  // namespace detail

/// Mean stress on the top (or bottom) platen: its load over its width.
template <class Simulation>
[[nodiscard]] double platen_stress(const Simulation& sim, bool top) {
    const auto& b = sim.boundary();
    return (top ? b.top_load() : b.bottom_load()) / b.platen_width(top);
}

/// Where a consolidation stands: its step and the errors of its last check.
struct consolidation_progress {
    std::int64_t k = 0;
    double err_top = 1, err_bottom = 1, err_mean = 1, unbalanced = 1;
    template <class Ar>
    void serialize(Ar& ar) {
        ar(k)(err_top)(err_bottom)(err_mean)(unbalanced);
    }
};

/// Consolidates `sim` to s.confining from wherever `p` stands; writes the consolidation_* fields of
/// res. d50: median diameter, which sets the platen servo's mass. With every_steps > 0, calls
/// checkpoint() at the top of every every_steps-th step (not at the step it started from).
template <class Simulation, class Log, class Checkpoint>
void consolidate(Simulation& sim, const biaxial_settings& s, double d50, biaxial_result& res,
                 const biaxial_observer& obs, Log& log, consolidation_progress& p, std::int64_t every_steps,
                 Checkpoint&& checkpoint) {
    const double target = s.confining;
    const double rate = s.consolidation_rate > 0 ? s.consolidation_rate : 2.0 * s.strain_rate;
    const double t0 = detail::clock_seconds();
    auto& [k, err_top, err_bottom, err_mean, unbalanced] = p;
    const std::int64_t k0 = k;
    for (; k < s.consolidation_max_steps; ++k) {
        if (every_steps > 0 && k > k0 && k % every_steps == 0) checkpoint();
        // The top platen is a damped servo (boundary/damped_servo.hpp) driven by the load it
        // carries against the target force. Its mass is four times the smallest that keeps its own
        // contacts (about one per d50 of width, 3e10 N/m each) stable at this dt.
        const auto& b = sim.boundary();
        const double width = b.mean_width();
        const double platen_mass = 4.0 * (width / d50) * b.settings().platen_stiffness * sim.dt() * sim.dt();
        const double unbalanced_force = (0.5 * (platen_stress(sim, true) + platen_stress(sim, false)) - target) * width;
        const double v = boundary::damped_servo{s.platen_damping}.next_velocity(
            sim.boundary().top_velocity(), unbalanced_force, platen_mass, sim.dt());
        const double v_max = rate * b.height();
        sim.boundary().set_top_velocity(std::clamp(v, -v_max, v_max));
        sim.step();
        if (k % 100 == 99) {
            err_top = std::abs(platen_stress(sim, true) - target) / target;
            err_bottom = std::abs(platen_stress(sim, false) - target) / target;
            unbalanced = sim.unbalanced_force_ratio();
            if (obs.progress && k % 2000 == 1999) {
                biaxial_sample now;
                now.step = sim.step_count();
                now.sigma_1 = platen_stress(sim, true);
                now.sigma_3 = target;
                now.unbalanced_ratio = unbalanced;
                const double elapsed = detail::clock_seconds() - t0;
                obs.progress("consolidation", std::min(1.0, s.consolidation_tolerance / std::max(err_mean, 1e-12)), now,
                             double(k + 1 - k0) / std::max(elapsed, 1e-9), -1.0);
            }
            err_mean = std::abs(0.5 * (platen_stress(sim, true) + platen_stress(sim, false)) - target) / target;
            // Each platen, not only their mean: the servo drives the mean, and a 6,000-disc
            // specimen stopped on the mean alone had its bottom platen 0.54 % off.
            if (std::max({err_mean, err_top, err_bottom}) < s.consolidation_tolerance &&
                unbalanced < s.unbalanced_tolerance)
                break;
        }
    }
    sim.boundary().set_top_velocity(0.0);
    res.consolidation_steps = k;
    res.consolidation_error = err_mean;
    res.consolidation_error_top = err_top;
    res.consolidation_error_bottom = err_bottom;
    res.consolidation_unbalanced = unbalanced;
    log("consolidation",
        fmt::format("{} after {} steps: top platen {:.4g} kPa, bottom {:.4g} kPa (target {:.4g} kPa), membranes "
                    "{:.4g} / {:.4g} kPa, unbalanced force ratio {:.2g}",
                    k < s.consolidation_max_steps ? "converged" : "NOT converged (step limit)", k,
                    platen_stress(sim, true) / 1e3, platen_stress(sim, false) / 1e3, target / 1e3,
                    sim.boundary().lateral_load(0) / sim.boundary().height() / 1e3,
                    sim.boundary().lateral_load(1) / sim.boundary().height() / 1e3, unbalanced));
}

}  // namespace mhbs::protocol
