// Methane hydrate saturation S_MH of a bonded specimen (spec section 5, Eq. 7).
//
// A diagnostic computed once after bonding: each bond of common radius r and width B = beta_b r is
// credited with the hydrate area between two touching discs of radius r: the strip of width B
// joining their centres (area 2 r B) minus the parts of the two discs inside it. Summed over bonds,
// divided by the void area, plus the spec's constant 0.264.
#pragma once

#include <cmath>
#include <span>

#include "mhbs/core/error.hpp"

namespace mhbs {

/// Constant term of Eq. 7, as given by the spec.
inline constexpr double saturation_offset = 0.264;

/// Refuses beta_b outside (0, 2): the bond must be narrower than the disc diameter 2r.
inline void check_beta_b(double beta_b) {
    require_in_open("beta_b", beta_b, 0.0, 2.0);
}

/// Hydrate area of one bond (Eq. 7 summand): r^2 [2 beta_b - 2 asin(beta_b / 2)
/// - beta_b sqrt(1 - beta_b^2 / 4)], with r the common radius (m) and the result in m^2.
[[nodiscard]] inline double bond_hydrate_area(double r, double beta_b) {
    require_positive("common radius r", r);
    check_beta_b(beta_b);
    const double h = 0.5 * beta_b;
    return r * r * (2.0 * beta_b - 2.0 * std::asin(h) - beta_b * std::sqrt(1.0 - h * h));
}

/// S_MH of Eq. 7 for bonds with the given common radii (m), a common beta_b, and the specimen's
/// void area V_v (m^2 per unit thickness).
[[nodiscard]] inline double hydrate_saturation(std::span<const double> common_radii, double beta_b,
                                               double void_area) {
    check_beta_b(beta_b);
    require_positive("void area V_v", void_area);
    double area = 0.0;
    for (const double r : common_radii) area += bond_hydrate_area(r, beta_b);
    return area / void_area + saturation_offset;
}

}  // namespace mhbs
