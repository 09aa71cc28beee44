// The quasi-static check over several specimens. On one small specimen a brittle bonded test's
// post-peak path is chaotic: a 1 % change of the driver's tolerance, which changes no physics,
// moved the residual q of a 1,500-disc specimen by 27 % (docs/calibration.md section 4). A single
// halving then measures that path noise as much as the knob. Here each specimen (seed) is run at a
// knob's value and at its half, as in rate_check.hpp; the knob's effect is the change of the seed
// means, judged with the same tolerances, and the noise is the standard error of the paired
// differences, so a reader sees whether the change is resolved at all.
#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <vector>

#include "mhbs/core/error.hpp"
#include "mhbs/protocol/rate_check.hpp"

namespace mhbs::protocol {

/// One quantity over the pairs: the seed means at the knob and at its half, the change of the means
/// (relative to the half's mean for q, in points of the bonds for a broken share) and the standard
/// error of the mean paired difference in the same unit (NaN with one pair).
struct seed_mean_change {
    double mean = NAN, mean_half = NAN;
    double change = NAN, standard_error = NAN;
    double tolerance = 0;
    std::vector<double> per_seed;  // each pair's own change, signed (knob minus half), same unit

    [[nodiscard]] bool passes() const noexcept { return !std::isfinite(change) || change < tolerance; }
    /// The change is told apart from zero at about two standard errors, or the noise is so small
    /// that a change at the tolerance would be: the check then says something about the knob.
    [[nodiscard]] bool resolved() const noexcept {
        return std::isfinite(standard_error) && 2 * standard_error < tolerance;
    }
};

struct seed_check_result {
    std::size_t seeds = 0;
    seed_mean_change peak, residual;
    std::array<seed_mean_change, 2> broken;  // at broken_share_strains
    bool peak_in_ramp = false;

    [[nodiscard]] bool passes() const noexcept {
        return peak.passes() && residual.passes() && broken[0].passes() && broken[1].passes() && !peak_in_ramp;
    }
};

namespace detail {

/// values: (at the knob, at its half) per seed. relative: q (change over |mean_half|) or a share
/// (absolute). Pairs where either value is NaN (a strain not reached) are left out.
inline seed_mean_change seed_change(const std::vector<std::array<double, 2>>& values, bool relative, double tolerance) {
    seed_mean_change c;
    c.tolerance = tolerance;
    std::vector<double> diff;
    double a = 0, b = 0;
    for (const auto& v : values) {
        if (!std::isfinite(v[0]) || !std::isfinite(v[1])) continue;
        a += v[0];
        b += v[1];
        diff.push_back(v[0] - v[1]);
        c.per_seed.push_back(relative ? (v[0] - v[1]) / std::abs(v[1]) : v[0] - v[1]);
    }
    if (diff.empty()) return c;
    const double n = double(diff.size());
    c.mean = a / n;
    c.mean_half = b / n;
    const double scale = relative ? std::abs(c.mean_half) : 1.0;
    c.change = scale > 0 ? std::abs(c.mean - c.mean_half) / scale : (c.mean == c.mean_half ? 0.0 : INFINITY);
    if (diff.size() > 1 && scale > 0) {
        const double mean_diff = (a - b) / n;
        double ss = 0;
        for (double d : diff) ss += (d - mean_diff) * (d - mean_diff);
        c.standard_error = std::sqrt(ss / (n - 1)) / std::sqrt(n) / scale;
    }
    return c;
}

}  // namespace detail

/// The check over pairs of one knob's halving, each pair on its own specimen.
inline seed_check_result seed_check(const std::vector<halving_result>& pairs) {
    if (pairs.empty()) throw invalid_parameter("seed_check pairs", "0 pairs; give one halving per specimen, at least 1");
    seed_check_result r;
    r.seeds = pairs.size();
    std::vector<std::array<double, 2>> peak, residual;
    std::array<std::vector<std::array<double, 2>>, 2> broken;
    for (const auto& h : pairs) {
        peak.push_back({h.peak_fast, h.peak_slow});
        residual.push_back({h.residual_fast, h.residual_slow});
        for (std::size_t k = 0; k < broken.size(); ++k) broken[k].push_back({h.broken_fast[k], h.broken_slow[k]});
        r.peak_in_ramp = r.peak_in_ramp || h.peak_in_ramp;
    }
    r.peak = detail::seed_change(peak, true, peak_tolerance);
    r.residual = detail::seed_change(residual, true, residual_tolerance);
    for (std::size_t k = 0; k < broken.size(); ++k)
        r.broken[k] = detail::seed_change(broken[k], false, broken_share_tolerance);
    return r;
}

}  // namespace mhbs::protocol
