// The open choices of the MH bond law (spec sections 3 and 4), as run-time policies of one bond
// part: the choice is a loop-invariant value, so the branch-free kernel stays one vectorised loop
// and a calibration study can sweep the choices without a type per combination.
#pragma once

#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>

#include <fmt/format.h>

#include "mhbs/core/error.hpp"

namespace mhbs::contact {

/// What a bond carries after it fails (spec section 4, "after failure").
enum class post_failure : std::uint8_t {
    eq5a = 0,           // Fn_b = 0, so the residual caps vanish; the particle part goes on alone
    residual_caps = 1,  // as eq5a, and while the discs touch the particle caps use mu_b and beta_b
    stiff_debris = 2,   // default (calibrated): compression at kn_b with mu_b / beta_b caps
};

/// How thick a bond is at formation (spec section 3, "bond thickness l_b").
enum class bond_thickness : std::uint8_t {
    bridge = 0,           // default (calibrated): l_b = max(gap, t0), t0 the Eq. 7 bridge's mean thickness
    constant = 1,         // l_b = max(gap, l_min)
    gap_plus_bridge = 2,  // l_b = gap + t0
};

inline const char* to_string(post_failure p) noexcept {
    switch (p) {
        case post_failure::eq5a: return "eq5a";
        case post_failure::residual_caps: return "residual_caps";
        case post_failure::stiff_debris: return "stiff_debris";
    }
    return "?";
}

inline const char* to_string(bond_thickness t) noexcept {
    switch (t) {
        case bond_thickness::bridge: return "bridge";
        case bond_thickness::constant: return "constant";
        case bond_thickness::gap_plus_bridge: return "gap_plus_bridge";
    }
    return "?";
}

/// Parses a policy name; `option` names the setting in the error.
inline post_failure post_failure_from(std::string_view name, const std::string& option = "post_failure") {
    if (name == "eq5a") return post_failure::eq5a;
    if (name == "residual_caps") return post_failure::residual_caps;
    if (name == "stiff_debris") return post_failure::stiff_debris;
    throw invalid_parameter(option, fmt::format("is '{}'; valid: eq5a, residual_caps, stiff_debris", name));
}

inline bond_thickness bond_thickness_from(std::string_view name, const std::string& option = "thickness") {
    if (name == "bridge") return bond_thickness::bridge;
    if (name == "constant") return bond_thickness::constant;
    if (name == "gap_plus_bridge") return bond_thickness::gap_plus_bridge;
    throw invalid_parameter(option, fmt::format("is '{}'; valid: bridge, constant, gap_plus_bridge", name));
}

/// Mean thickness t0 = A / B of the hydrate bridge that Eq. 7 assumes between two touching discs of
/// common radius r over the width B = beta r, A = 2 beta r^2 - 2 r^2 asin(beta/2) - beta r^2 sqrt(1 - beta^2/4).
/// Below beta = 1e-3 the three terms cancel to 1e-7 of their size; their series
/// t0 / r = beta^2 / 12 + beta^4 / 320 is then exact to rounding.
inline double bridge_thickness(double r, double beta) noexcept {
    const double b2 = beta * beta;
    if (beta < 1e-3) return r * (b2 / 12.0 + b2 * b2 / 320.0);
    return r * (2.0 - std::sqrt(1.0 - 0.25 * b2) - 2.0 * std::asin(0.5 * beta) / beta);
}

}  // namespace mhbs::contact
