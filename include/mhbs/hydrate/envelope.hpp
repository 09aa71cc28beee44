// Strength envelope of an intact hydrate bond (spec section 4, Eq. 9, 10).
//
// The shear and rolling resistances are evaluated for every intact bond at every step, inside the
// vectorisable bond loop, so they are stateless templates on the scalar type with no data-
// dependent branches: the normalised normal force x is clamped into [tiny, 1] by min/max instead
// of tested. The clamp is what keeps the end points finite: at x -> 0 the term x (ln 1/x)^f tends
// to 0, and evaluating it at the smallest normal number gives a value of order 1e-300 (double) or
// 1e-35 (float) instead of 0 * inf. The fitted parameters of Eq. 10 are computed once per scene
// (cold path, validated).
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "mhbs/core/error.hpp"

namespace mhbs {

/// Shape parameters of the bond envelope (Eq. 9c, 9d), fitted as functions of l_cr (Eq. 10).
struct envelope_parameters {
    double f_s, g_s, f_r, g_r;
};

/// Validity of the Eq. 10 fit, in metres.
inline constexpr double envelope_fit_lcr_min = 0.6e-3;
inline constexpr double envelope_fit_lcr_max = 1.5e-3;

/// Refuses l_cr (in metres) outside [0.6, 1.5] mm. A relative slack of 1e-9 at the ends accepts
/// values such as 0.6 / 1000 that miss the bound by rounding.
inline void check_lcr(double l_cr) {
    detail::require_finite("l_cr", l_cr);
    constexpr double slack = 1e-9;
    if (l_cr >= envelope_fit_lcr_min * (1.0 - slack) && l_cr <= envelope_fit_lcr_max * (1.0 + slack))
        return;
    const bool looks_like_mm = l_cr >= 0.6 && l_cr <= 1.5;
    throw invalid_parameter(
        "l_cr", l_cr,
        fmt::format("[{}, {}] m (0.6 to 1.5 mm, the domain of the Eq. 10 fit){}",
                    envelope_fit_lcr_min, envelope_fit_lcr_max,
                    looks_like_mm ? "; the value looks like millimetres: give metres, e.g. 6e-4"
                                  : ""));
}

/// Eq. 10: envelope parameters at the critical bond distance l_cr, given in metres.
[[nodiscard]] inline envelope_parameters envelope_parameters_from_lcr(double l_cr) {
    check_lcr(l_cr);
    const double l = std::clamp(l_cr * 1e3, 0.6, 1.5);  // mm in the fit; clamp absorbs the slack
    const auto gauss = [](double v, double mean, double sd) {
        const double z = (v - mean) / sd;
        return std::exp(-0.5 * z * z);
    };
    return {
        .f_s = 0.824 + 0.364 * gauss(l, 1.069, 0.353),
        .g_s = 2.876 - 1.623 * gauss(l, 1.236, 0.506),
        .f_r = 1.0 / (2.719 - 3.207 * l + 1.442 * l * l),
        .g_r = 3.068 * l * l - 7.347 * l + 6.358,
    };
}

/// Eq. 9a: tensile resistance R_tb = B sigma_t (N per unit thickness).
template <class S>
[[nodiscard]] constexpr S tensile_resistance(S B, S sigma_t) noexcept {
    return B * sigma_t;
}

/// Eq. 9b: compressive resistance R_cb = B sigma_c.
template <class S>
[[nodiscard]] constexpr S compressive_resistance(S B, S sigma_c) noexcept {
    return B * sigma_c;
}

namespace detail {

/// x (1 + g (ln 1/x)^f) with x = (Fn_b + R_tb) / (R_cb + R_tb) clamped into [tiny, 1].
/// A zero denominator (no hydrate) is replaced by 1; the caller's R_cb = 0 then zeroes the result.
template <class S>
[[nodiscard]] inline S envelope_shape(S Fn_b, S R_tb, S R_cb, S g, S f) noexcept {
    const S span = R_cb + R_tb;
    const S safe_span = span > S(0) ? span : S(1);
    const S x = std::clamp((Fn_b + R_tb) / safe_span, std::numeric_limits<S>::min(), S(1));
    const S ln_inv = std::max(S(0), -std::log(x));  // ln(1/x) without the rounding of 1/x
    return x * (S(1) + g * std::pow(ln_inv, f));
}

}  // namespace detail

/// A lower bound of Eq. 9's shape x (1 + g (ln 1/x)^f) without log or pow, for x in (0, 1], so the
/// bond loop can tell the bonds that surely hold from those that need the exact envelope:
/// - ln(1/x) >= a = 2 (1 - x) / (1 + x) (ln y >= 2 (y - 1) / (y + 1) for y >= 1: both sides vanish
///   at y = 1 and the derivative of their difference is (y - 1)^2 / (y (y + 1)^2) >= 0);
/// - for 0 < f <= 1, a^f >= min(a, 1) (a^f is monotone in f on each side of a = 1); for
///   1 < f <= 2, a^f >= max(f a - f + 1, min(a, a^2)) (the first is the tangent at a = 1 of the
///   convex a^f, the second as before); both bounds grow with a;
/// - with g >= 0 the shape is monotone in the bounded term.
/// Eq. 10 keeps f in [0.76, 1.19] and g above 1.2 over its l_cr range; other f or a negative g fall
/// back to the shape's trivial bound x. The result is lowered by 64 epsilon so that rounding in the
/// exact log and pow cannot put the exact value below it.
template <class S>
[[nodiscard]] inline S envelope_shape_lower_bound(S x, S g, S f) noexcept {
    const S xc = std::clamp(x, S(0), S(1));
    const S a = S(2) * (S(1) - xc) / (S(1) + xc);
    const S a_pow_f = f <= S(1) ? std::min(a, S(1)) : std::max(f * a - f + S(1), std::min(a, a * a));
    const bool usable = f > S(0) && f <= S(2) && g >= S(0);
    const S shape = xc * (S(1) + (usable ? g : S(0)) * a_pow_f);
    return shape * (S(1) - S(64) * std::numeric_limits<S>::epsilon());
}

/// Eq. 9c: shear resistance R_sb = mu_b R_cb x (1 + g_s (ln 1/x)^f_s). Finite for every Fn_b;
/// R_sb -> 0 at Fn_b = -R_tb and R_sb = mu_b R_cb at Fn_b = R_cb.
template <class S>
[[nodiscard]] inline S bond_shear_resistance(S Fn_b, S R_tb, S R_cb, S mu_b, S g_s, S f_s) noexcept {
    return mu_b * R_cb * detail::envelope_shape(Fn_b, R_tb, R_cb, g_s, f_s);
}

/// Eq. 9d: rotational resistance R_rb = (r beta_b R_cb / 6) x (1 + g_r (ln 1/x)^f_r), written
/// with the bond width B = beta_b r (section 3). R_rb = B R_cb / 6 at Fn_b = R_cb.
template <class S>
[[nodiscard]] inline S bond_rolling_resistance(S Fn_b, S R_tb, S R_cb, S B, S g_r, S f_r) noexcept {
    return B * R_cb / S(6) * detail::envelope_shape(Fn_b, R_tb, R_cb, g_r, f_r);
}

}  // namespace mhbs
