// A regular grid of measurement points and a scalar field on it: what the field pictures draw and
// what the shear-band detector reads. Plain data, no simulation types.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

#include "mhbs/measure/measurement_circle.hpp"

namespace mhbs::measure {

/// nx x ny cells of side `spacing`; cell (ix, iy) has its centre at
/// (x0 + (ix + 1/2) spacing, y0 + (iy + 1/2) spacing) and carries a measurement circle of `radius`.
struct grid_layout {
    double x0 = 0, y0 = 0, spacing = 1;
    int nx = 0, ny = 0;
    double radius = 0.5;

    /// The largest grid of `spacing` that fits in [x0, x1] x [y0, y1], centred in it.
    [[nodiscard]] static grid_layout covering(double x0, double y0, double x1, double y1, double spacing,
                                              double radius) {
        grid_layout g;
        g.spacing = spacing;
        g.radius = radius;
        g.nx = std::max(1, int(std::floor((x1 - x0) / spacing + 1e-9)));
        g.ny = std::max(1, int(std::floor((y1 - y0) / spacing + 1e-9)));
        g.x0 = 0.5 * (x0 + x1) - 0.5 * g.nx * spacing;
        g.y0 = 0.5 * (y0 + y1) - 0.5 * g.ny * spacing;
        return g;
    }

    [[nodiscard]] std::size_t size() const noexcept { return std::size_t(nx) * std::size_t(ny); }
    [[nodiscard]] std::size_t index(int ix, int iy) const noexcept { return std::size_t(iy) * std::size_t(nx) + std::size_t(ix); }
    [[nodiscard]] int ix(std::size_t k) const noexcept { return int(k % std::size_t(nx)); }
    [[nodiscard]] int iy(std::size_t k) const noexcept { return int(k / std::size_t(nx)); }
    [[nodiscard]] double cx(int ix) const noexcept { return x0 + (ix + 0.5) * spacing; }
    [[nodiscard]] double cy(int iy) const noexcept { return y0 + (iy + 0.5) * spacing; }
    [[nodiscard]] double x1() const noexcept { return x0 + nx * spacing; }
    [[nodiscard]] double y1() const noexcept { return y0 + ny * spacing; }
    [[nodiscard]] measurement_circle circle(std::size_t k) const noexcept { return {cx(ix(k)), cy(iy(k)), radius}; }
};

/// One value per grid cell; NaN marks a cell without data (ignored by the band detector).
struct scalar_field {
    grid_layout grid{};
    std::vector<double> value{};

    [[nodiscard]] double at(int ix, int iy) const noexcept { return value[grid.index(ix, iy)]; }
    [[nodiscard]] double& at(int ix, int iy) noexcept { return value[grid.index(ix, iy)]; }
};

[[nodiscard]] inline scalar_field make_field(const grid_layout& g, double fill = 0.0) {
    return {g, std::vector<double>(g.size(), fill)};
}

inline constexpr double no_data = std::numeric_limits<double>::quiet_NaN();

}  // namespace mhbs::measure
