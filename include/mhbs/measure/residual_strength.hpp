// The residual strength as spec section 9 decides it: the mean q over the second half of a test's
// axial strain (5-10 % for a test to 10 %), with the standard deviation of q over the same rows.
// After the peak q saws by 20-40 % on one specimen; a short window at the end measures that noise.
#pragma once

#include <cmath>
#include <cstddef>
#include <limits>

namespace mhbs::measure {

struct residual_strength {
    double mean = std::numeric_limits<double>::quiet_NaN();
    double standard_deviation = std::numeric_limits<double>::quiet_NaN();  // of q over the window (population)
    double from = 0, to = 0;  // the window of axial strain
    std::size_t rows = 0;
};

/// The residual over history rows (anything with `eps_a` and `q`) up to `end` of axial strain: the
/// rows with eps_a >= end / 2. `end` < 0 (the default) takes the last row's strain. No row in the
/// window: mean and deviation are NaN.
template <class Rows>
[[nodiscard]] residual_strength residual_of(const Rows& history, double end = -1.0) {
    residual_strength r;
    if (history.empty()) return r;
    r.to = end < 0 ? history.back().eps_a : end;
    r.from = 0.5 * r.to;
    // Rows land on their marks to rounding (the equilibrium driver's strain_slack is 1e-9).
    constexpr double slack = 1e-9;
    auto inside = [&](double eps) { return eps + slack >= r.from && eps <= r.to + slack; };
    double sum = 0;
    for (const auto& s : history)
        if (inside(s.eps_a)) sum += s.q, ++r.rows;
    if (r.rows == 0) return r;
    r.mean = sum / double(r.rows);
    double squares = 0;
    for (const auto& s : history)
        if (inside(s.eps_a)) squares += (s.q - r.mean) * (s.q - r.mean);
    r.standard_deviation = std::sqrt(squares / double(r.rows));
    return r;
}

}  // namespace mhbs::measure
