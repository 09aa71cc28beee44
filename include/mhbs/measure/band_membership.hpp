// The geometry of a shear band, written once: the distance to its centre segment, which points lie
// inside it (within half its thickness of that segment), and its edges for drawing. Used for spec
// section 10's "the great majority of the later breakage lies in the band": the share of bonds
// broken between two states that lie inside the bands of the later one, against the share of the
// discs the bands hold (what uniform breakage would give).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <optional>
#include <vector>

#include "mhbs/measure/result_folder.hpp"
#include "mhbs/measure/shear_band.hpp"

namespace mhbs::measure {

/// Distance from (x, y) to the centre line of `b` (the segment of its extent).
[[nodiscard]] inline double distance_to_band(const band& b, double x, double y) noexcept {
    const double dx = b.end_x - b.start_x, dy = b.end_y - b.start_y, L2 = dx * dx + dy * dy;
    const double t = L2 > 0 ? std::clamp(((x - b.start_x) * dx + (y - b.start_y) * dy) / L2, 0.0, 1.0) : 0.0;
    return std::hypot(x - (b.start_x + t * dx), y - (b.start_y + t * dy));
}

/// Inside: at most half the thickness from the centre segment (the band's strip with round ends).
[[nodiscard]] inline bool inside_band(const band& b, double x, double y) noexcept {
    return b.thickness > 0 && distance_to_band(b, x, y) <= 0.5 * b.thickness;
}

/// True when (x, y) lies inside any of the bands.
[[nodiscard]] inline bool inside_bands(const std::vector<band>& bands, double x, double y) noexcept {
    for (const auto& b : bands)
        if (inside_band(b, x, y)) return true;
    return false;
}

/// A straight piece of a band's outline: from (x0, y0) to (x1, y1).
struct band_line {
    double x0, y0, x1, y1;
};

/// A band's outline for drawing: its centre line and the two edges half the thickness either side.
struct band_outline {
    band_line lower, centre, upper;
};

/// The outline of `b`; nothing for a band of no extent.
[[nodiscard]] inline std::optional<band_outline> band_edges(const band& b) {
    const double dx = b.end_x - b.start_x, dy = b.end_y - b.start_y, L = std::hypot(dx, dy);
    if (!(L > 0)) return std::nullopt;
    const double nx = -dy / L * 0.5 * b.thickness, ny = dx / L * 0.5 * b.thickness;
    auto shifted = [&](double s) { return band_line{b.start_x + s * nx, b.start_y + s * ny, b.end_x + s * nx, b.end_y + s * ny}; };
    return band_outline{shifted(-1.0), shifted(0.0), shifted(1.0)};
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

/// Of the points (x[k], y[k]), e.g. the disc centres of a state, how many lie inside any of
/// `bands`: for discs, the share of the specimen the bands hold, which is what the breakage share
/// inside them would be if bonds broke anywhere alike.
[[nodiscard]] inline band_share points_inside_bands(const std::vector<double>& x, const std::vector<double>& y,
                                                    const std::vector<band>& bands) {
    band_share s;
    s.total = std::min(x.size(), y.size());
    for (std::size_t k = 0; k < s.total; ++k)
        if (inside_bands(bands, x[k], y[k])) ++s.inside;
    return s;
}

}  // namespace mhbs::measure
