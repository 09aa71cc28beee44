// A measurement circle (spec section 9): the region over which porosity, coordination, average
// stress and pure rotation are averaged. A disc belongs to the circle when its centre lies inside
// (porosity alone uses the exact disc area inside the circle).
#pragma once

#include <numbers>

namespace mhbs::measure {

struct measurement_circle {
    double x = 0, y = 0;  // centre (m)
    double radius = 1;    // R (m); the source uses 0.08 m for the stress field

    [[nodiscard]] constexpr bool contains(double px, double py) const noexcept {
        const double dx = px - x, dy = py - y;
        return dx * dx + dy * dy <= radius * radius;
    }
    [[nodiscard]] constexpr double area() const noexcept { return std::numbers::pi * radius * radius; }
};

}  // namespace mhbs::measure
