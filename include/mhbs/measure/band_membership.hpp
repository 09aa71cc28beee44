// Which points lie inside a shear band: within half its thickness of the centre line, along the
// band's extent. Used for spec section 10's "the great majority of the later breakage lies in the
// band": the share of bonds broken between two states that lie inside the bands of the later one.
#pragma once

#include <cmath>
#include <cstddef>
#include <vector>

#include "mhbs/measure/result_folder.hpp"
#include "mhbs/measure/shear_band.hpp"

namespace mhbs::measure {

/// Inside: perpendicular distance to the centre line at most thickness / 2, and the projection on
/// the line between the band's ends (widened by thickness / 2 at each end).
[[nodiscard]] inline bool inside_band(const band& b, double x, double y) noexcept {
    const double dx = b.end_x - b.start_x, dy = b.end_y - b.start_y, L = std::hypot(dx, dy);
    if (!(L > 0) || !(b.thickness > 0)) return false;
    const double ux = dx / L, uy = dy / L;
    const double along = (x - b.start_x) * ux + (y - b.start_y) * uy;
    const double across = -(x - b.start_x) * uy + (y - b.start_y) * ux;
    const double half = 0.5 * b.thickness;
    return std::abs(across) <= half && along >= -half && along <= L + half;
}

struct band_share {
    std::size_t total = 0, inside = 0;
    [[nodiscard]] double fraction() const noexcept { return total ? double(inside) / double(total) : 0.0; }
};

/// Of the bonds broken after the first `already_broken` entries of `broken` (the failure log is in
/// the order bonds broke), how many lie inside any of `bands`.
[[nodiscard]] inline band_share breakage_inside_bands(const std::vector<broken_bond>& broken, std::size_t already_broken,
                                                      const std::vector<band>& bands) {
    band_share s;
    for (std::size_t k = already_broken; k < broken.size(); ++k) {
        ++s.total;
        for (const auto& b : bands)
            if (inside_band(b, broken[k].x, broken[k].y)) {
                ++s.inside;
                break;
            }
    }
    return s;
}

}  // namespace mhbs::measure
