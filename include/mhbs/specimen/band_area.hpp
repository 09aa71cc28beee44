// Exact solid area of discs inside a horizontal band, for layer void ratios.
#pragma once

#include <algorithm>
#include <cmath>
#include <numbers>

namespace mhbs::specimen {

/// Area of a disc (centre height yc, radius r) below the line y = t: a circular cap.
inline double disc_area_below(double yc, double r, double t) noexcept {
    const double h = std::clamp(t - (yc - r), 0.0, 2.0 * r);  // cap height
    const double c = r - h;
    return r * r * std::acos(std::clamp(c / r, -1.0, 1.0)) - c * std::sqrt(std::max(0.0, 2.0 * r * h - h * h));
}

/// Area of the disc between y = a and y = b (a < b).
inline double disc_area_in_band(double yc, double r, double a, double b) noexcept {
    return disc_area_below(yc, r, b) - disc_area_below(yc, r, a);
}

}  // namespace mhbs::specimen
