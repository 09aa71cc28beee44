// Fields on a grid of measurement circles (spec section 9): void ratio, coordination, average
// stress (tensor, principal values and direction), APR, bond breakage density and velocity, one
// value per circle; plus the derived scalar fields the shear-band detector reads (deformation,
// stress-direction deviation) and a CSV writer.
//
// Cost: each field is a pass over the discs or contacts per circle, O(circles x (discs +
// contacts)); a 10 x 20 grid over 6,000 discs takes milliseconds. Nothing runs unless called.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <numbers>
#include <span>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "mhbs/core/particle_store.hpp"
#include "mhbs/io/svg_canvas.hpp"  // write_file_atomically
#include "mhbs/measure/average_stress.hpp"
#include "mhbs/measure/circle_porosity.hpp"
#include "mhbs/measure/concepts.hpp"
#include "mhbs/measure/coordination.hpp"
#include "mhbs/measure/pure_rotation.hpp"
#include "mhbs/measure/scalar_field.hpp"

namespace mhbs::measure {

/// All per-circle fields of one state; a vector per quantity, indexed like grid_layout cells.
/// Quantities not measured stay NaN.
struct field_set {
    grid_layout grid{};
    std::vector<double> discs, void_ratio, coordination;
    std::vector<double> sigma_xx, sigma_yy, sigma_xy, sigma_1, sigma_3, angle_deg;  // Pa, degrees
    std::vector<double> apr;               // rad/s (or rad per interval, see add_interval_rotation)
    std::vector<double> breakage_density;  // broken bonds per m^2 of circle
    std::vector<double> vx, vy;            // m/s: mean displacement over the interval / interval

    explicit field_set(const grid_layout& g = {}) : grid(g) {
        for (auto* v : columns()) v->assign(g.size(), no_data);
    }

    /// Stores the stress tensor (symmetrised shear) and its principal values at circle k.
    void set_stress(std::size_t k, const average_stress_result& s) {
        sigma_xx[k] = s.sigma.xx;
        sigma_yy[k] = s.sigma.yy;
        sigma_xy[k] = 0.5 * (s.sigma.xy + s.sigma.yx);
        sigma_1[k] = s.principal.sigma_1;
        sigma_3[k] = s.principal.sigma_3;
        angle_deg[k] = s.principal.angle_deg;
    }

    /// One quantity as a scalar field (for pictures and band detection).
    [[nodiscard]] scalar_field field(const std::vector<double>& column) const { return {grid, column}; }

    std::array<std::vector<double>*, 13> columns() {
        return {&discs,   &void_ratio, &coordination, &sigma_xx, &sigma_yy,         &sigma_xy, &sigma_1,
                &sigma_3, &angle_deg,  &apr,          &breakage_density, &vx, &vy};
    }
};

/// Void ratio, coordination, stress and APR from the live state, for every circle of `grid`.
template <class S, ContactRecords C, class Space = open_space>
    requires BranchRule<Space, S>
[[nodiscard]] field_set measure_fields(const grid_layout& grid, const particle_store<S>& p, const C& contacts,
                                       const Space& space = {}) {
    field_set f(grid);
    for (std::size_t k = 0; k < grid.size(); ++k) {
        const auto circle = grid.circle(k);
        f.void_ratio[k] = circle_porosity(circle, p).void_ratio;
        const auto z = coordination_number(circle, p, contacts);
        f.discs[k] = double(z.discs);
        f.coordination[k] = z.number;
        f.set_stress(k, average_stress(circle, p, contacts, space));
        const auto a = average_pure_rotation_rate(circle, p, contacts, space);
        f.apr[k] = a.contacts ? a.apr : no_data;
    }
    return f;
}

/// Bond breakage density: broken bonds (given by their midpoints, e.g. all failures since the start
/// of shear) inside each circle per unit circle area.
inline void add_bond_breakage(field_set& f, std::span<const std::array<double, 2>> broken) {
    for (std::size_t k = 0; k < f.grid.size(); ++k) {
        const auto c = f.grid.circle(k);
        std::size_t n = 0;
        for (const auto& b : broken) n += c.contains(b[0], b[1]);
        f.breakage_density[k] = double(n) / c.area();
    }
}

/// Velocity: mean displacement of the discs whose centre (at the later state) lies in the circle,
/// divided by `interval` (s; 1 gives the displacement itself).
inline void add_velocity(field_set& f, std::span<const double> x0, std::span<const double> y0,
                         std::span<const double> x1, std::span<const double> y1, double interval) {
    const std::size_t n = std::min({x0.size(), y0.size(), x1.size(), y1.size()});
    for (std::size_t k = 0; k < f.grid.size(); ++k) {
        const auto c = f.grid.circle(k);
        double sx = 0, sy = 0;
        std::size_t m = 0;
        for (std::size_t q = 0; q < n; ++q)
            if (c.contains(x1[q], y1[q])) {
                sx += x1[q] - x0[q];
                sy += y1[q] - y0[q];
                ++m;
            }
        f.vx[k] = m ? sx / double(m) / interval : no_data;
        f.vy[k] = m ? sy / double(m) / interval : no_data;
    }
}

/// APR over an interval from two saved states (no velocities needed): theta_p = (rotation change of
/// p) - (turn of the branch vector), the spec's formula with rates replaced by increments, divided
/// by `interval`. `pairs` are the contacts (i, j) of the later state.
inline void add_interval_rotation(field_set& f, std::span<const double> x0, std::span<const double> y0,
                                  std::span<const double> rot0, std::span<const double> x1,
                                  std::span<const double> y1, std::span<const double> rot1,
                                  std::span<const double> r, std::span<const std::array<std::uint32_t, 2>> pairs,
                                  double interval) {
    std::vector<double> value(pairs.size()), px(pairs.size()), py(pairs.size());
    for (std::size_t k = 0; k < pairs.size(); ++k) {
        const auto i = pairs[k][0], j = pairs[k][1];
        const double turn = branch_turn(x0[j] - x0[i], y0[j] - y0[i], x1[j] - x1[i], y1[j] - y1[i]);
        const double ti = rot1[i] - rot0[i] - turn, tj = rot1[j] - rot0[j] - turn;
        value[k] = (ti * r[i] + tj * r[j]) / (0.5 * (r[i] + r[j])) / interval;
        const double dx = x1[j] - x1[i], dy = y1[j] - y1[i], d = std::hypot(dx, dy);
        const double a = d > 0 ? (r[i] - 0.5 * (r[i] + r[j] - d)) / d : 0.0;
        px[k] = x1[i] + a * dx;
        py[k] = y1[i] + a * dy;
    }
    for (std::size_t k = 0; k < f.grid.size(); ++k) {
        const auto c = f.grid.circle(k);
        double s = 0;
        std::size_t m = 0;
        for (std::size_t q = 0; q < pairs.size(); ++q)
            if (c.contains(px[q], py[q])) {
                s += value[q];
                ++m;
            }
        f.apr[k] = m ? s / double(m) : no_data;
    }
}

/// Deformation criterion: magnitude of the deviatoric displacement gradient of the gridded
/// displacement (vx, vy) by central differences, gamma = sqrt((u_x,x - u_y,y)^2 + (u_x,y + u_y,x)^2);
/// the engineering shear strain (rate) of each cell. Edge cells use one-sided differences.
[[nodiscard]] inline scalar_field shear_strain_field(const field_set& f) {
    const auto& g = f.grid;
    auto out = make_field(g, no_data);
    auto val = [&](const std::vector<double>& v, int ix, int iy) { return v[g.index(ix, iy)]; };
    for (int iy = 0; iy < g.ny; ++iy)
        for (int ix = 0; ix < g.nx; ++ix) {
            const int xa = std::max(0, ix - 1), xb = std::min(g.nx - 1, ix + 1);
            const int ya = std::max(0, iy - 1), yb = std::min(g.ny - 1, iy + 1);
            if (xa == xb || ya == yb) continue;
            const double hx = (xb - xa) * g.spacing, hy = (yb - ya) * g.spacing;
            const double uxx = (val(f.vx, xb, iy) - val(f.vx, xa, iy)) / hx;
            const double uxy = (val(f.vx, ix, yb) - val(f.vx, ix, ya)) / hy;
            const double uyx = (val(f.vy, xb, iy) - val(f.vy, xa, iy)) / hx;
            const double uyy = (val(f.vy, ix, yb) - val(f.vy, ix, ya)) / hy;
            out.at(ix, iy) = std::hypot(uxx - uyy, uxy + uyx);
        }
    return out;
}

/// Stress-field criterion: |angle of sigma_1 - median angle| (degrees, axial directions, so the
/// difference is taken modulo 180 into [0, 90]). Principal stresses rotate inside a band.
[[nodiscard]] inline scalar_field stress_direction_deviation(const field_set& f) {
    std::vector<double> a;
    for (double v : f.angle_deg)
        if (std::isfinite(v)) a.push_back(v);
    auto out = make_field(f.grid, no_data);
    if (a.empty()) return out;
    // Mean axial direction from the doubled-angle vector sum (robust to the +-90 wrap).
    double c = 0, s = 0;
    for (double v : a) {
        c += std::cos(2 * v * std::numbers::pi / 180);
        s += std::sin(2 * v * std::numbers::pi / 180);
    }
    const double mean = 0.5 * std::atan2(s, c) * 180 / std::numbers::pi;
    for (std::size_t k = 0; k < f.grid.size(); ++k) {
        if (!std::isfinite(f.angle_deg[k])) continue;
        double d = std::fmod(std::abs(f.angle_deg[k] - mean), 180.0);
        out.value[k] = std::min(d, 180 - d);
    }
    return out;
}

/// |x| of a field (for the APR criterion: both bands of a conjugate pair, opposite signs).
[[nodiscard]] inline scalar_field absolute(scalar_field f) {
    for (double& v : f.value) v = std::abs(v);
    return f;
}

/// Writes the fields as CSV: one row per circle.
inline void write_fields_csv(const field_set& f, const std::string& path) {
    std::string s = "ix,iy,x,y,radius,discs,void_ratio,coordination,sigma_xx,sigma_yy,sigma_xy,sigma_1,sigma_3,"
                    "angle_deg,apr,breakage_density,vx,vy\n";
    auto out = std::back_inserter(s);
    const auto& g = f.grid;
    for (std::size_t k = 0; k < g.size(); ++k) {
        fmt::format_to(out, "{},{},{:.9g},{:.9g},{:.6g}", g.ix(k), g.iy(k), g.cx(g.ix(k)), g.cy(g.iy(k)), g.radius);
        for (const auto* v : {&f.discs, &f.void_ratio, &f.coordination, &f.sigma_xx, &f.sigma_yy, &f.sigma_xy,
                              &f.sigma_1, &f.sigma_3, &f.angle_deg, &f.apr, &f.breakage_density, &f.vx, &f.vy})
            fmt::format_to(out, ",{:.9g}", (*v)[k]);
        s += '\n';
    }
    io::write_file_atomically(path, s);
}

}  // namespace mhbs::measure
