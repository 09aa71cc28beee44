// The quasi-static check (spec section 10): halving the knob that controls the loading on the same
// specimen (the platen speed of a constant-rate test; the tolerance or the increment of an
// equilibrium-controlled one) may change peak q by under 5 %, residual q by under 10 % and the
// broken share of the bonds at 1 % and 5 % axial strain by under 5 % of the bonds. Quasi-static is
// this measured property, not a strain rate. The tolerances are defined here and nowhere else.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <utility>

#include <fmt/format.h>

#include "mhbs/io/json_object.hpp"
#include "mhbs/protocol/biaxial_result.hpp"

namespace mhbs::protocol {

/// Spec section 10's tolerances of one halving.
inline constexpr double peak_tolerance = 0.05;          // relative change of peak q
inline constexpr double residual_tolerance = 0.10;      // relative change of residual q
inline constexpr double broken_share_tolerance = 0.05;  // change of the broken share, as a share of the bonds
/// The strains at which the broken shares are compared.
inline constexpr std::array<double, 2> broken_share_strains{0.01, 0.05};

/// Broken bonds as a share of the bonds formed, at axial strain `eps` (linear between the two rows
/// around it); NaN when the run stopped before `eps` or formed no bond.
inline double broken_share_at(const biaxial_result& r, double eps) {
    if (r.bonds_initial <= 0 || r.history.empty() || r.history.back().eps_a + 1e-9 < eps) return NAN;
    auto broken = [&](const biaxial_sample& m) {
        return double(r.bonds_initial - m.bonds_intact) / double(r.bonds_initial);
    };
    for (std::size_t k = 1; k < r.history.size(); ++k) {
        const auto &a = r.history[k - 1], &b = r.history[k];
        if (b.eps_a + 1e-9 < eps) continue;
        const double w = b.eps_a > a.eps_a ? std::clamp((eps - a.eps_a) / (b.eps_a - a.eps_a), 0.0, 1.0) : 1.0;
        return (1 - w) * broken(a) + w * broken(b);
    }
    return broken(r.history.back());
}

struct halving_result {
    std::string knob = "strain_rate";  // what was halved: strain_rate, tolerance or increment
    double rate = 0;  // the knob's value in the first run; the second ran at rate / 2
    double peak_fast = 0, peak_slow = 0, eps_peak_fast = 0, eps_peak_slow = 0;
    double residual_fast = 0, residual_slow = 0;
    double peak_change = 0, residual_change = 0;  // |fast - slow| / slow
    std::array<double, 2> broken_fast{NAN, NAN}, broken_slow{NAN, NAN};  // shares at broken_share_strains
    std::array<double, 2> broken_change{NAN, NAN};                       // |fast - slow|, NaN where not reached
    bool peak_in_ramp = false;  // either run peaked inside the start ramp

    [[nodiscard]] bool peak_passes() const noexcept { return peak_change < peak_tolerance; }
    [[nodiscard]] bool residual_passes() const noexcept { return residual_change < residual_tolerance; }
    /// Where both runs reached the strain (an unbonded pair passes trivially: no bond to break).
    [[nodiscard]] bool broken_passes() const noexcept {
        for (double c : broken_change)
            if (std::isfinite(c) && !(c < broken_share_tolerance)) return false;
        return true;
    }
    [[nodiscard]] bool passes() const noexcept {
        return peak_passes() && residual_passes() && broken_passes() && !peak_in_ramp;
    }

    [[nodiscard]] std::string describe() const {
        std::string broken;
        for (std::size_t k = 0; k < broken_change.size(); ++k)
            if (std::isfinite(broken_change[k]))
                broken += fmt::format("; broken at {:g} %: {:.1f} % against {:.1f} % of the bonds (limit {:.0f} points)",
                                      100 * broken_share_strains[k], 100 * broken_fast[k], 100 * broken_slow[k],
                                      100 * broken_share_tolerance);
        const bool rate_knob = knob == "strain_rate";
        return fmt::format(
            "quasi-static check at {} {:.4g}{}: peak q {:.1f} kPa (at {:.2f} %) against {:.1f} kPa (at {:.2f} %) at half "
            "the {}, change {:.1f} % (limit {:.0f} %); residual q {:.1f} against {:.1f} kPa, change {:.1f} % (limit "
            "{:.0f} %){}{}: {}",
            rate_knob ? "strain rate" : knob, rate, rate_knob ? " 1/s" : "", peak_fast / 1e3, 100 * eps_peak_fast,
            peak_slow / 1e3, 100 * eps_peak_slow, rate_knob ? "rate" : knob, 100 * peak_change, 100 * peak_tolerance,
            residual_fast / 1e3, residual_slow / 1e3, 100 * residual_change, 100 * residual_tolerance, broken,
            peak_in_ramp ? "; a peak lies inside the start ramp" : "", passes() ? "passes" : "FAILS");
    }

    [[nodiscard]] io::json_object to_json() const {
        io::json_object j;
        j.string("knob", knob)
            .number(knob, rate)
            .number(knob + "_half", 0.5 * rate)
            .number("peak_q", peak_fast)
            .number("peak_q_half", peak_slow)
            .number("eps_a_at_peak", eps_peak_fast)
            .number("eps_a_at_peak_half", eps_peak_slow)
            .number("residual_q", residual_fast)
            .number("residual_q_half", residual_slow)
            .number("peak_change", peak_change)
            .number("residual_change", residual_change)
            .number("peak_tolerance", peak_tolerance)
            .number("residual_tolerance", residual_tolerance)
            .boolean("peak_in_ramp", peak_in_ramp)
            .numbers("broken_share_strains", {broken_share_strains.begin(), broken_share_strains.end()})
            .numbers("broken_share", {broken_fast.begin(), broken_fast.end()})
            .numbers("broken_share_half", {broken_slow.begin(), broken_slow.end()})
            .numbers("broken_share_change", {broken_change.begin(), broken_change.end()})
            .number("broken_share_tolerance", broken_share_tolerance)
            .boolean("passes", passes());
        return j;
    }
};

/// Compares a run at `rate` of `knob` with the same specimen at rate / 2.
inline halving_result halving_check(const biaxial_result& fast, const biaxial_result& slow, double rate,
                                    std::string knob = "strain_rate") {
    halving_result h;
    h.knob = std::move(knob);
    h.rate = rate;
    h.peak_fast = fast.peak_q;
    h.peak_slow = slow.peak_q;
    h.eps_peak_fast = fast.eps_a_at_peak;
    h.eps_peak_slow = slow.eps_a_at_peak;
    h.residual_fast = fast.residual_q;
    h.residual_slow = slow.residual_q;
    auto change = [](double a, double b) { return b != 0 ? std::abs(a - b) / std::abs(b) : (a == b ? 0.0 : INFINITY); };
    h.peak_change = change(fast.peak_q, slow.peak_q);
    h.residual_change = change(fast.residual_q, slow.residual_q);
    h.peak_in_ramp = fast.peak_in_ramp || slow.peak_in_ramp;
    for (std::size_t k = 0; k < broken_share_strains.size(); ++k) {
        h.broken_fast[k] = broken_share_at(fast, broken_share_strains[k]);
        h.broken_slow[k] = broken_share_at(slow, broken_share_strains[k]);
        h.broken_change[k] = std::abs(h.broken_fast[k] - h.broken_slow[k]);  // NaN where either is
    }
    return h;
}

}  // namespace mhbs::protocol
