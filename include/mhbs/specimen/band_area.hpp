// Exact solid area of discs inside a horizontal band, for layer void ratios and density profiles.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <numbers>
#include <vector>

#include "mhbs/core/packing.hpp"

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

/// Solid fraction of the packing in `bins` equal horizontal bands of its box, bottom to top: where
/// a specimen is loose (layer interfaces, platens), which its layer void ratios average away.
inline std::vector<double> solid_fraction_profile(const packing& p, int bins) {
    std::vector<double> f(static_cast<std::size_t>(std::max(bins, 0)), 0.0);
    const double width = p.box_x1 - p.box_x0, height = p.box_y1 - p.box_y0;
    for (int b = 0; b < bins; ++b) {
        const double lo = p.box_y0 + height * b / bins, hi = p.box_y0 + height * (b + 1) / bins;
        double solid = 0;
        for (std::size_t k = 0; k < p.size(); ++k) solid += disc_area_in_band(p.y[k], p.r[k], lo, hi);
        f[std::size_t(b)] = solid / (width * (hi - lo));
    }
    return f;
}

}  // namespace mhbs::specimen
