// Phase distance L(T, P) of methane hydrate to its fitted equilibrium curve (spec section 5, Eq. 12).
//
// The source fits the hydrate equilibrium curve piecewise in normalised coordinates
// T* = T / 243 K, P* = P / 1 MPa: a circle in region I (low pressure) and two straight lines in
// regions II and III. L > 0 means stable hydrate (a bond exists), and L scales the bond properties
// of Eq. 11. The source prints |v| in regions II and III, which is positive on both sides of the
// line; the physical reading is L = -v. Both are kept as compile-time policies (spec Choice):
// `signed_phase` for physics, `paper_phase` to reproduce the source's tests. Region I is signed in
// both, as printed.
//
// The kernels here are plain functions of (T, P) in SI units; the validating entry points check
// the fit's domain first, so a Celsius temperature or a pressure in MPa is caught before any work.
#pragma once

#include <cmath>
#include <concepts>
#include <string_view>

#include <fmt/format.h>

#include "mhbs/core/error.hpp"

namespace mhbs {

/// Region of the piecewise equilibrium fit (Eq. 12).
enum class phase_region { I, II, III };

[[nodiscard]] constexpr std::string_view to_string(phase_region r) noexcept {
    switch (r) {
        case phase_region::I: return "I";
        case phase_region::II: return "II";
        case phase_region::III: return "III";
    }
    return "?";
}

/// Domain of the fit (spec section 5). Pressures are in Pa.
inline constexpr double phase_fit_T_min = 200.0;
inline constexpr double phase_fit_T_max = 330.0;
inline constexpr double phase_fit_P_max = 100e6;

/// Refuses a temperature outside the fit's domain; a value below 200 K is most likely Celsius.
inline void check_temperature(double T) {
    detail::require_finite("temperature T", T);
    if (T < phase_fit_T_min)
        throw invalid_parameter(
            "temperature T", T,
            fmt::format("[{}, {}] K; a value below {} K is likely a temperature in Celsius by "
                        "mistake ({} C would be {} K)",
                        phase_fit_T_min, phase_fit_T_max, phase_fit_T_min, T, T + 273.15));
    require_in_closed("temperature T", T, phase_fit_T_min, phase_fit_T_max, " K");
}

/// Refuses a water pressure outside [0, 100] MPa (given in Pa).
inline void check_water_pressure(double P) {
    detail::require_finite("water pressure sigma_w", P);
    if (!(P >= 0.0 && P <= phase_fit_P_max))
        throw invalid_parameter("water pressure sigma_w", P, "[0, 1e+08] Pa (0 to 100 MPa)");
}

namespace detail {

inline constexpr double phase_T_ref = 243.0;  // K, normalises T (Eq. 12)
inline constexpr double phase_P_ref = 1e6;    // Pa, normalises P (Eq. 12)

/// Region and raw value: L itself in region I, the line value v in II and III (v < 0 stable).
struct phase_point {
    phase_region region;
    double value;
};

// Eq. 12, as printed (11.9198 in region II; the paper's 11.9189 is a typo, spec section 5).
inline phase_point phase_point_at(double T, double P) noexcept {
    const double t = T / phase_T_ref;
    const double p = P / phase_P_ref;
    if (0.083894 * t + p - 0.9881 < 0.0) {
        const double dt = t + 0.9890;
        const double dp = p - 1.0711;
        return {phase_region::I, 2.0 - std::sqrt(dt * dt + dp * dp)};
    }
    if (17.8560 * t + 414.8010 * p - 1079.5990 < 0.0)
        return {phase_region::II, (11.9198 * t - p - 11.0636) / 11.9617};
    return {phase_region::III, (426.7615 * t - p - 484.9765) / 426.7627};
}

/// The physical phase distance (L = -v in II and III); its sign says which side of the line.
inline double signed_distance(double T, double P) noexcept {
    const auto q = phase_point_at(T, P);
    return q.region == phase_region::I ? q.value : -q.value;
}

/// Root in x of a function that is positive at lo and non-positive at hi.
template <class F>
double bisect_sign_change(F&& f, double lo, double hi) {
    for (int i = 0; i < 200 && hi - lo > 1e-13 * std::abs(hi); ++i) {
        const double mid = 0.5 * (lo + hi);
        (f(mid) > 0.0 ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
}

/// Equilibrium temperature (K) at P by bisection on the signed distance. Fallback for the rare
/// pressure where the region test disagrees with every closed-form root (a jump of ~1e-6 in L at a
/// region boundary); signed L falls with T at fixed P.
inline double equilibrium_temperature_bisect(double P) {
    return bisect_sign_change([P](double T) { return signed_distance(T, P); }, 1.0, 1000.0);
}

/// Equilibrium pressure (Pa) at T by bisection; signed L rises with P at fixed T.
inline double equilibrium_pressure_bisect(double T) {
    return bisect_sign_change([T](double P) { return -signed_distance(T, P); }, 0.0, 1e9);
}

}  // namespace detail

/// A phase policy maps (T, P) in SI units to L without checking the domain (Eq. 12).
template <class P>
concept PhasePolicy = requires(double T, double p) {
    { P::name } -> std::convertible_to<std::string_view>;
    { P::distance(T, p) } noexcept -> std::same_as<double>;
};

/// Physical reading: L = -v in regions II and III, so L <= 0 on the dissociation side.
struct signed_phase {
    static constexpr std::string_view name = "signed";
    static double distance(double T, double P) noexcept { return detail::signed_distance(T, P); }
};

/// Reproduction of the source: L = |v| in regions II and III, as printed.
struct paper_phase {
    static constexpr std::string_view name = "paper";
    static double distance(double T, double P) noexcept {
        const auto q = detail::phase_point_at(T, P);
        return q.region == phase_region::I ? q.value : std::abs(q.value);
    }
};

/// Region of (T, P) in the fit (Eq. 12). T in K, P in Pa.
[[nodiscard]] inline phase_region phase_region_at(double T, double P) {
    check_temperature(T);
    check_water_pressure(P);
    return detail::phase_point_at(T, P).region;
}

/// L(T, P) of Eq. 12 under the chosen policy. T in K, P in Pa.
template <PhasePolicy Phase>
[[nodiscard]] double phase_distance(double T, double P) {
    check_temperature(T);
    check_water_pressure(P);
    return Phase::distance(T, P);
}

/// Temperature (K) on the fitted equilibrium curve at pressure P (Pa): the root of L = 0 of the
/// region that the root itself lies in. May lie outside [200, 330] K (about 170 K at P = 0 and
/// 333 K at 100 MPa); it is a position on the fit, not an input.
[[nodiscard]] inline double equilibrium_temperature(double P) {
    check_water_pressure(P);
    const double p = P / detail::phase_P_ref;
    const double ref = detail::phase_T_ref;
    const auto in = [P](double T, phase_region r) {
        return std::isfinite(T) && detail::phase_point_at(T, P).region == r;
    };
    const double d = 4.0 - (p - 1.0711) * (p - 1.0711);
    if (d >= 0.0) {
        const double T = (std::sqrt(d) - 0.9890) * ref;  // circle, region I
        if (in(T, phase_region::I)) return T;
    }
    if (const double T = (p + 11.0636) / 11.9198 * ref; in(T, phase_region::II)) return T;
    if (const double T = (p + 484.9765) / 426.7615 * ref; in(T, phase_region::III)) return T;
    return detail::equilibrium_temperature_bisect(P);
}

/// Pressure (Pa) on the fitted equilibrium curve at temperature T (K); between about 0.22 MPa
/// (200 K) and 95 MPa (330 K). Below it hydrate dissociates.
[[nodiscard]] inline double equilibrium_pressure(double T) {
    check_temperature(T);
    const double t = T / detail::phase_T_ref;
    const double ref = detail::phase_P_ref;
    const auto in = [T](double P, phase_region r) {
        return std::isfinite(P) && P >= 0.0 && detail::phase_point_at(T, P).region == r;
    };
    const double dt = t + 0.9890;
    if (const double d = 4.0 - dt * dt; d >= 0.0) {
        const double P = (1.0711 - std::sqrt(d)) * ref;  // lower branch of the circle, region I
        if (in(P, phase_region::I)) return P;
    }
    if (const double P = (11.9198 * t - 11.0636) * ref; in(P, phase_region::II)) return P;
    if (const double P = (426.7615 * t - 484.9765) * ref; in(P, phase_region::III)) return P;
    return detail::equilibrium_pressure_bisect(T);
}

}  // namespace mhbs
