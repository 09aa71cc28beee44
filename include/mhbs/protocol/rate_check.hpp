// The quasi-static check (spec section 10): halving the platen speed on the same specimen may
// change peak q by under 5 % and residual q by under 10 %. Quasi-static is this measured
// property, not a strain rate.
#pragma once

#include <cmath>
#include <string>

#include <fmt/format.h>

#include "mhbs/io/json_object.hpp"
#include "mhbs/protocol/biaxial_protocol.hpp"

namespace mhbs::protocol {

struct halving_result {
    double rate = 0;  // the faster rate (1/s); the slower one is rate / 2
    double peak_fast = 0, peak_slow = 0, eps_peak_fast = 0, eps_peak_slow = 0;
    double residual_fast = 0, residual_slow = 0;
    double peak_change = 0, residual_change = 0;  // |fast - slow| / slow
    double peak_tolerance = 0.05, residual_tolerance = 0.10;
    bool peak_in_ramp = false;  // either run peaked inside the start ramp

    [[nodiscard]] bool peak_passes() const noexcept { return peak_change < peak_tolerance; }
    [[nodiscard]] bool residual_passes() const noexcept { return residual_change < residual_tolerance; }
    [[nodiscard]] bool passes() const noexcept { return peak_passes() && residual_passes() && !peak_in_ramp; }

    [[nodiscard]] std::string describe() const {
        return fmt::format(
            "quasi-static check at {:.4g} 1/s: peak q {:.1f} kPa (at {:.2f} %) against {:.1f} kPa (at {:.2f} %) at half "
            "the rate, change {:.1f} % (limit {:.0f} %); residual q {:.1f} against {:.1f} kPa, change {:.1f} % (limit "
            "{:.0f} %){}: {}",
            rate, peak_fast / 1e3, 100 * eps_peak_fast, peak_slow / 1e3, 100 * eps_peak_slow, 100 * peak_change,
            100 * peak_tolerance, residual_fast / 1e3, residual_slow / 1e3, 100 * residual_change,
            100 * residual_tolerance, peak_in_ramp ? "; a peak lies inside the start ramp" : "",
            passes() ? "passes" : "FAILS");
    }

    [[nodiscard]] io::json_object to_json() const {
        io::json_object j;
        j.number("strain_rate", rate)
            .number("strain_rate_half", 0.5 * rate)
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
            .boolean("passes", passes());
        return j;
    }
};

/// Compares a run at `rate` with the same specimen at rate / 2.
inline halving_result halving_check(const biaxial_result& fast, const biaxial_result& slow, double rate) {
    halving_result h;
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
    return h;
}

}  // namespace mhbs::protocol
