// Hydrate bond properties from temperature, water pressure and hydrate density (spec section 5,
// Eq. 11).
//
// These are computed once per scene (cold path), so the code favours clarity and validation over
// speed. The implicit tensile strength of Eq. 11c is solved exactly as the spec's Choice says: the
// smallest root of g(s) = s - f(sigma_w - s), bracketed by an upward scan from 0 and bisected. The
// smallest root is the physically meaningful one (the first tensile stress at which the bond fails)
// and it is well defined for both phase policies, although g is monotone only for `signed_phase`.
#pragma once

#include <algorithm>
#include <string_view>

#include <fmt/format.h>

#include "mhbs/core/error.hpp"
#include "mhbs/core/warning.hpp"
#include "mhbs/hydrate/phase_distance.hpp"

namespace mhbs {

/// Atmospheric pressure p_a of Eq. 11 (Pa).
inline constexpr double atmospheric_pressure = 101325.0;

/// Default relative hydrate density rho* = rho_MH / rho_water(4 C) (0.9 g/cm3, Table 3).
inline constexpr double default_rho_star = 0.9;

/// Bond properties at one state (T, sigma_w). Stresses and moduli in Pa.
struct mh_properties {
    double L;                            // phase distance under the policy used (Eq. 12)
    phase_region region;                 // region of (T, sigma_w) in the fit
    double E, sigma_c, sigma_t;          // Eq. 11a-c; zero where L <= 0
    double margin_beyond_equilibrium_K;  // T - T_eq(sigma_w); > 0 on the dissociation side
    bool beyond_equilibrium;             // the state lies on the dissociation side (signed L < 0)
    double T, sigma_w, rho_star;         // the inputs
    double T_eq;                         // equilibrium temperature at sigma_w (K)
    std::string_view policy;             // name of the phase policy
};

/// Refuses rho* outside (0, 1.2]; a value in kg/m3 is caught with a hint.
inline void check_rho_star(double rho_star) {
    detail::require_finite("rho*", rho_star);
    if (!(rho_star > 0.0 && rho_star <= 1.2))
        throw invalid_parameter("rho*", rho_star,
                                "(0, 1.2]; rho* = rho_MH / 1000 kg/m3, e.g. 0.9 for 900 kg/m3");
}

/// Eq. 11a as a modulus (Pa): E = p_a (7840 L + 8620 rho* - 4890), zero where L <= 0.
/// Clamped at zero as well: for rho* < 0.567 the fit would give a negative modulus near L = 0.
[[nodiscard]] inline double hydrate_modulus(double L, double rho_star) noexcept {
    if (!(L > 0.0)) return 0.0;
    return std::max(0.0, atmospheric_pressure * (7840.0 * L + 8620.0 * rho_star - 4890.0));
}

/// Right-hand side of Eq. 11b/11c as a stress (Pa): p_a (715 L + 186 rho* - 133), zero where
/// L <= 0. Clamped at zero for the same reason (negative for rho* < 0.715 near L = 0).
[[nodiscard]] inline double hydrate_strength(double L, double rho_star) noexcept {
    if (!(L > 0.0)) return 0.0;
    return std::max(0.0, atmospheric_pressure * (715.0 * L + 186.0 * rho_star - 133.0));
}

namespace detail {

/// Scan resolution for Eq. 11c: finer than the spec's minimum (1000) so that a narrow root window
/// of the non-monotone paper g is less likely to be stepped over; about 0.1 ms per solve.
inline constexpr int sigma_t_scan_steps = 10000;

[[noreturn]] inline void throw_no_tensile_root(double T, double sigma_w) {
    throw invalid_parameter(
        "water pressure sigma_w",
        fmt::format("{} Pa at T = {} K: Eq. 11c has no root for sigma_t in [0, sigma_w]", sigma_w,
                    T));
}

inline void warn_beyond_equilibrium(std::string_view policy, double T, double sigma_w,
                                    double T_eq, double L) {
    warn_once(fmt::format("hydrate.beyond_equilibrium.{}", policy),
              fmt::format("{} phase policy at T = {} K, sigma_w = {} MPa: the state lies {:.2f} K "
                          "beyond the fitted equilibrium line (T_eq = {:.2f} K at this pressure), "
                          "yet L = {:.6g} > 0 gives a bonded hydrate, as in the source; use "
                          "signed_phase for the physical behaviour (reported once)",
                          policy, T, sigma_w / 1e6, T - T_eq, T_eq, L));
}

/// Smallest root of g(s) = s - f(sigma_w - s) in [0, sigma_w] (Eq. 11c, spec Choice).
template <PhasePolicy Phase>
double solve_tensile_strength(double T, double sigma_w, double rho_star) {
    const auto g = [&](double s) {
        return s - hydrate_strength(Phase::distance(T, sigma_w - s), rho_star);
    };
    if (g(0.0) >= 0.0) return 0.0;  // no strength at sigma_w itself (includes sigma_w = 0)
    double lo = 0.0;
    double hi = 0.0;
    bool bracketed = false;
    for (int k = 1; k <= sigma_t_scan_steps; ++k) {
        // k / N rather than accumulated steps, so the last point is exactly sigma_w (P = 0).
        hi = k == sigma_t_scan_steps ? sigma_w : sigma_w * (double(k) / sigma_t_scan_steps);
        if (g(hi) >= 0.0) {
            bracketed = true;
            break;
        }
        lo = hi;
    }
    if (!bracketed) throw_no_tensile_root(T, sigma_w);
    // Invariant g(lo) < 0 <= g(hi); where f jumps to zero the root is the jump itself.
    for (int i = 0; i < 200 && hi - lo > 1e-12 * hi; ++i) {
        const double mid = 0.5 * (lo + hi);
        (g(mid) >= 0.0 ? hi : lo) = mid;
    }
    return hi;
}

}  // namespace detail

/// Bond properties at temperature T (K), water pressure sigma_w (Pa) and relative density rho*
/// (Eq. 11, 12). Inputs are validated first. With a policy that reports bonded hydrate on the
/// dissociation side (`paper_phase`), warns once per process, naming the margin in kelvin.
template <PhasePolicy Phase>
[[nodiscard]] mh_properties hydrate_properties(double T, double sigma_w,
                                               double rho_star = default_rho_star) {
    check_temperature(T);
    check_water_pressure(sigma_w);
    check_rho_star(rho_star);

    mh_properties m{};
    m.T = T;
    m.sigma_w = sigma_w;
    m.rho_star = rho_star;
    m.policy = Phase::name;
    m.region = detail::phase_point_at(T, sigma_w).region;
    m.L = Phase::distance(T, sigma_w);
    m.E = hydrate_modulus(m.L, rho_star);
    m.sigma_c = hydrate_strength(m.L, rho_star);
    m.sigma_t = detail::solve_tensile_strength<Phase>(T, sigma_w, rho_star);
    m.T_eq = equilibrium_temperature(sigma_w);
    m.margin_beyond_equilibrium_K = T - m.T_eq;
    m.beyond_equilibrium = detail::signed_distance(T, sigma_w) < 0.0;
    if (m.beyond_equilibrium && m.L > 0.0)
        detail::warn_beyond_equilibrium(Phase::name, T, sigma_w, m.T_eq, m.L);
    return m;
}

}  // namespace mhbs
