// Shared helpers of the measurement tests: lattices of discs with contact stores built by hand,
// so forces and velocities are exactly what the test says.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <numbers>
#include <vector>

#include "mhbs/core/contact_store.hpp"
#include "mhbs/core/particle_store.hpp"

namespace measure_test {

using store = mhbs::particle_store<double>;
using contacts = mhbs::contact_store<double, 0>;

/// Discs of radius r on a square lattice of spacing 2r (touching), n x n, rotated by `angle`.
inline store square_lattice(int n, double r, double angle = 0.0) {
    store p;
    const double c = std::cos(angle), s = std::sin(angle);
    for (int a = 0; a < n; ++a)
        for (int b = 0; b < n; ++b) {
            const double x = 2 * r * (a - 0.5 * (n - 1)), y = 2 * r * (b - 0.5 * (n - 1));
            p.add(c * x - s * y, s * x + c * y, r, 2600);
        }
    return p;
}

/// Discs of radius r on a hexagonal (triangular) lattice of spacing 2r, about (2n)^2 discs centred
/// on the origin, rotated by `angle`.
inline store hexagonal_lattice(int n, double r, double angle = 0.0) {
    store p;
    const double c = std::cos(angle), s = std::sin(angle);
    const double h = std::sqrt(3.0) * r;
    for (int row = -n; row <= n; ++row)
        for (int col = -n; col <= n; ++col) {
            const double x = 2 * r * col + (row % 2 != 0 ? r : 0.0), y = h * row;
            p.add(c * x - s * y, s * x + c * y, r, 2600);
        }
    return p;
}

/// Contacts of every pair whose centres are closer than `reach` (O(N^2), small lattices).
inline contacts touching_pairs(const store& p, double reach) {
    std::vector<mhbs::particle_pair> pairs;
    for (std::size_t i = 0; i < p.size(); ++i)
        for (std::size_t j = i + 1; j < p.size(); ++j)
            if (std::hypot(p.x[j] - p.x[i], p.y[j] - p.y[i]) < reach)
                pairs.push_back({std::uint32_t(i), std::uint32_t(j)});
    contacts c;
    c.rebuild(pairs, p.size(), [](std::size_t) { return false; });
    return c;
}

/// Sets every contact to a normal force fn (compression > 0) and shear fs, force on i = -fn n + fs t.
inline void set_forces(contacts& c, const store& p, double fn, double fs = 0.0) {
    for (std::size_t k = 0; k < c.size(); ++k) {
        const auto i = c.i[k], j = c.j[k];
        const double dx = p.x[j] - p.x[i], dy = p.y[j] - p.y[i], d = std::hypot(dx, dy);
        const double nx = dx / d, ny = dy / d;
        c.fn[k] = fn;
        c.fs[k] = fs;
        c.fx[k] = -fn * nx - fs * ny;
        c.fy[k] = -fn * ny + fs * nx;
    }
}

}  // namespace measure_test
