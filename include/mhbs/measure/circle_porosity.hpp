// Porosity and planar void ratio inside a measurement circle (spec section 9), from the exact area
// of each disc inside the circle (circle-circle lens areas, no sampling):
//
//   A_s = sum_p |disc_p ∩ circle|,   n = 1 - A_s / (pi R^2),   e = n / (1 - n).
//
// Overlaps between discs are small in DEM (a few per mille of a radius) and are not subtracted,
// as in PFC's measurement circles.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <numbers>

#include "mhbs/core/particle_store.hpp"
#include "mhbs/measure/measurement_circle.hpp"

namespace mhbs::measure {

/// Area of the intersection of two circles of radii r and R whose centres are `d` apart.
[[nodiscard]] inline double circle_intersection_area(double d, double r, double R) noexcept {
    constexpr double pi = std::numbers::pi;
    if (d >= r + R) return 0.0;
    if (d <= std::abs(R - r)) {
        const double m = std::min(r, R);
        return pi * m * m;
    }
    // Two circular segments: r^2 acos(...) + R^2 acos(...) - (1/2) sqrt(Heron-like product).
    const double a = std::clamp((d * d + r * r - R * R) / (2 * d * r), -1.0, 1.0);
    const double b = std::clamp((d * d + R * R - r * r) / (2 * d * R), -1.0, 1.0);
    const double k = (-d + r + R) * (d + r - R) * (d - r + R) * (d + r + R);
    return r * r * std::acos(a) + R * R * std::acos(b) - 0.5 * std::sqrt(std::max(0.0, k));
}

struct porosity_result {
    double porosity = 0;    // n
    double void_ratio = 0;  // planar void ratio e = n / (1 - n) (void area / solid area)
    double solid_area = 0;  // A_s (m^2 per unit thickness)
    double circle_area = 0; // pi R^2
};

/// The one void-ratio convention of mhbs: n = 1 - A_s / area over the area that holds the discs
/// (the whole circle, or the part of it inside the specimen outline for a circle at an edge), and
/// e = n / (1 - n); a circle without solid has no void ratio (NaN, "no data"), not an infinite one.
[[nodiscard]] inline porosity_result porosity_from_solid(double solid, double area) noexcept {
    porosity_result res;
    res.solid_area = solid;
    res.circle_area = area;
    res.porosity = area > 0 ? 1.0 - solid / area : 0.0;
    const double s = 1.0 - res.porosity;
    res.void_ratio = s > 0 ? res.porosity / s : std::numeric_limits<double>::quiet_NaN();
    return res;
}

/// Porosity inside `c` of discs given as plain columns (n discs).
template <class T>
[[nodiscard]] porosity_result circle_porosity(const measurement_circle& c, const T* x, const T* y, const T* r,
                                              std::size_t n) noexcept {
    double solid = 0;
    for (std::size_t k = 0; k < n; ++k) {
        const double dx = double(x[k]) - c.x, dy = double(y[k]) - c.y, rk = double(r[k]);
        const double reach = c.radius + rk;
        if (dx * dx + dy * dy >= reach * reach) continue;
        solid += circle_intersection_area(std::hypot(dx, dy), rk, c.radius);
    }
    return porosity_from_solid(solid, c.area());
}

/// Porosity inside `c` of the simulation's discs.
template <class S>
[[nodiscard]] porosity_result circle_porosity(const measurement_circle& c, const particle_store<S>& p) noexcept {
    return circle_porosity(c, p.x.data(), p.y.data(), p.r.data(), p.size());
}

}  // namespace mhbs::measure
