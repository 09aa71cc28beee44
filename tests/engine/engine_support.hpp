// Shared helpers of the engine tests: seeded random packings, an O(N^2) contact reference and
// small measurements (touching pairs, elastic energy). Kept free of Catch2 so any test can use it.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <numbers>
#include <random>
#include <utility>
#include <vector>

#include "mhbs/core/packing.hpp"
#include "mhbs/core/particle_store.hpp"

namespace engine_test {

using pair_list = std::vector<std::pair<std::uint32_t, std::uint32_t>>;

inline double disc_mass(double r, double rho = 2600.0) { return rho * std::numbers::pi * r * r; }
inline double disc_inertia(double r, double rho = 2600.0) { return 0.5 * disc_mass(r, rho) * r * r; }

/// A dense-ish random packing of n discs, radii uniform in [r_lo, r_hi], in the square
/// [0, L]^2 (L from the target fill fraction). Built in two passes:
///  1. random sequential addition without overlap (fill 0.45 is below the RSA limit, 0.547);
///  2. each disc in turn grows (or shrinks) until it overlaps its nearest neighbour by a random
///     delta < 0.03 r_lo. Its overlap with every other neighbour is then <= delta, and later discs
///     only set overlaps with their own delta, so every overlap stays below 3 % of r_lo (< 5 % of
///     either radius). Discs farther than r/2 from everything are left alone (rattlers).
/// periodic: distances use the minimum image of the box, so the packing tiles the plane.
inline mhbs::packing random_packing(std::size_t n, double r_lo, double r_hi, std::uint64_t seed,
                                    bool periodic = false, double fill = 0.45) {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u01(0.0, 1.0);
    std::vector<double> radius(n);
    double area = 0;
    for (auto& r : radius) {
        r = r_lo + (r_hi - r_lo) * u01(rng);
        area += std::numbers::pi * r * r;
    }
    const double L = std::sqrt(area / fill);
    // Cells 4 r_hi wide: wider than any pair reach in either pass (radii stay below 1.53 r_hi).
    const int nc = std::max(1, int(L / (4.0 * r_hi)));
    const double cs = L / nc;
    std::vector<std::vector<std::uint32_t>> cells(std::size_t(nc) * std::size_t(nc));
    std::vector<double> px, py, pr;
    auto image = [&](double& dx, double& dy) {
        if (periodic) {
            dx -= L * std::nearbyint(dx / L);
            dy -= L * std::nearbyint(dy / L);
        }
    };
    auto cell_index = [&](double v) { return std::clamp(int(v / cs), 0, nc - 1); };
    // Visits the discs in the 3 x 3 cells around (x, y); a cell may be visited twice when nc < 3,
    // which is harmless for the minimum and "any overlap" questions asked here.
    auto for_near = [&](double x, double y, auto&& f) {
        const int cx = cell_index(x), cy = cell_index(y);
        for (int oy = -1; oy <= 1; ++oy)
            for (int ox = -1; ox <= 1; ++ox) {
                int qx = cx + ox, qy = cy + oy;
                if (periodic) {
                    qx = (qx + nc) % nc;
                    qy = (qy + nc) % nc;
                } else if (qx < 0 || qy < 0 || qx >= nc || qy >= nc) {
                    continue;
                }
                for (auto k : cells[std::size_t(qy) * std::size_t(nc) + std::size_t(qx)]) f(k);
            }
    };
    for (std::size_t a = 0; a < n; ++a) {
        const double r = radius[a];
        for (int attempt = 0; attempt < 5000; ++attempt) {
            const double lo = periodic ? 0.0 : r, hi = periodic ? L : L - r;
            const double x = lo + (hi - lo) * u01(rng), y = lo + (hi - lo) * u01(rng);
            bool free = true;
            for_near(x, y, [&](std::uint32_t k) {
                double dx = px[k] - x, dy = py[k] - y;
                image(dx, dy);
                if (dx * dx + dy * dy < (r + pr[k]) * (r + pr[k])) free = false;
            });
            if (!free) continue;
            cells[std::size_t(cell_index(y)) * std::size_t(nc) + std::size_t(cell_index(x))].push_back(
                std::uint32_t(px.size()));
            px.push_back(x);
            py.push_back(y);
            pr.push_back(r);
            break;
        }
    }
    for (std::size_t a = 0; a < px.size(); ++a) {
        double gap = 0.5 * pr[a];
        for_near(px[a], py[a], [&](std::uint32_t k) {
            if (k == a) return;
            double dx = px[k] - px[a], dy = py[k] - py[a];
            image(dx, dy);
            gap = std::min(gap, std::sqrt(dx * dx + dy * dy) - pr[a] - pr[k]);
        });
        if (gap < 0.5 * pr[a]) pr[a] += gap + 0.03 * r_lo * u01(rng);
    }
    mhbs::packing p;
    for (std::size_t a = 0; a < px.size(); ++a) p.add(px[a], py[a], pr[a]);
    p.box_x1 = L;
    p.box_y1 = L;
    return p;
}

/// O(N^2) reference: every pair (i < j) with d < r_i + r_j (u_n > 0), in (i, j) order.
template <class S, class Boundary>
pair_list reference_touching(const mhbs::particle_store<S>& p, const Boundary& box) {
    pair_list out;
    for (std::size_t a = 0; a < p.size(); ++a)
        for (std::size_t b = a + 1; b < p.size(); ++b) {
            S dx = p.x[b] - p.x[a], dy = p.y[b] - p.y[a];
            box.minimum_image(dx, dy);
            const double reach = double(p.r[a]) + double(p.r[b]);
            if (double(dx) * dx + double(dy) * dy < reach * reach) out.emplace_back(std::uint32_t(a), std::uint32_t(b));
        }
    return out;
}

/// The touching pairs (same predicate as the reference) among a simulation's contact rows.
template <class Sim>
pair_list touching_rows(const Sim& sim) {
    const auto& p = sim.particles();
    const auto& c = sim.contacts();
    pair_list out;
    for (std::size_t k = 0; k < c.size(); ++k) {
        const auto a = c.i[k], b = c.j[k];
        auto dx = p.x[b] - p.x[a], dy = p.y[b] - p.y[a];
        sim.boundary().minimum_image(dx, dy);
        const double reach = double(p.r[a]) + double(p.r[b]);
        if (double(dx) * dx + double(dy) * dy < reach * reach) out.emplace_back(a, b);
    }
    return out;
}

/// Largest overlap over the smaller radius, among touching pairs.
template <class S, class Boundary>
double max_relative_overlap(const mhbs::particle_store<S>& p, const Boundary& box, const pair_list& touching) {
    double worst = 0;
    for (auto [a, b] : touching) {
        S dx = p.x[b] - p.x[a], dy = p.y[b] - p.y[a];
        box.minimum_image(dx, dy);
        const double un = double(p.r[a]) + double(p.r[b]) - std::hypot(double(dx), double(dy));
        worst = std::max(worst, un / std::min(double(p.r[a]), double(p.r[b])));
    }
    return worst;
}

/// Elastic energy of the normal springs, sum of 0.5 kn u_n^2 over touching rows (from positions).
template <class Sim>
double normal_elastic_energy(const Sim& sim, double kn) {
    const auto& p = sim.particles();
    const auto& c = sim.contacts();
    double e = 0;
    for (std::size_t k = 0; k < c.size(); ++k) {
        const auto a = c.i[k], b = c.j[k];
        auto dx = p.x[b] - p.x[a], dy = p.y[b] - p.y[a];
        sim.boundary().minimum_image(dx, dy);
        const double un = double(p.r[a]) + double(p.r[b]) - std::hypot(double(dx), double(dy));
        if (un > 0) e += 0.5 * kn * un * un;
    }
    return e;
}

/// Least-squares slope of y over x.
inline double slope(const std::vector<double>& x, const std::vector<double>& y) {
    const double n = double(x.size());
    double sx = 0, sy = 0, sxx = 0, sxy = 0;
    for (std::size_t k = 0; k < x.size(); ++k) {
        sx += x[k];
        sy += y[k];
        sxx += x[k] * x[k];
        sxy += x[k] * y[k];
    }
    return (n * sxy - sx * sy) / (n * sxx - sx * sx);
}

}  // namespace engine_test
