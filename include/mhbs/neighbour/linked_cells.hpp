// Linked-cell search as a counting sort (after Cabana): particles are binned into square cells
// at least one interaction reach wide, a prefix sum gives each cell its slice of a permutation
// array, and each particle tests only the 3 x 3 cells around its own.
//
// Pairs come out sorted by (i, j): each block of particles is handled by one thread into its own
// buffer, the buffers are joined in block order, so the list is the same for any thread count.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "mhbs/core/error.hpp"
#include "mhbs/core/pair.hpp"
#include "mhbs/core/particle_store.hpp"
#include "mhbs/neighbour/brute_force.hpp"

#include "mhbs/core/parallel.hpp"

namespace mhbs::neighbour {

namespace detail {

template <class S, class Boundary>
void cell_candidates(const particle_store<S>& p, const Boundary& box, double margin,
                     std::vector<particle_pair>& out) {
    out.clear();
    const std::size_t n = p.size();
    if (n < 2) return;
    double r_max = 0;
    for (std::size_t k = 0; k < n; ++k) r_max = std::max(r_max, double(p.r[k]));
    const auto dom = box.search_domain(p);
    double cell = 2 * r_max + margin;
    const double wx = dom.x1 - dom.x0, wy = dom.y1 - dom.y0;
    // Keep the grid no larger than a few cells per particle, whatever the spread.
    while ((wx / cell + 1) * (wy / cell + 1) > 4.0 * double(n) + 64) cell *= 1.5;
    auto cells_along = [cell](double width, bool periodic) {
        return periodic ? std::int64_t(std::floor(width / cell)) : std::int64_t(std::floor(width / cell)) + 1;
    };
    const std::int64_t nx = std::max<std::int64_t>(1, cells_along(wx, Boundary::periodic_x));
    const std::int64_t ny = std::max<std::int64_t>(1, cells_along(wy, Boundary::periodic_y));
    // A periodic direction with fewer than three cells would visit a cell twice.
    if ((Boundary::periodic_x && nx < 3) || (Boundary::periodic_y && ny < 3)) {
        brute_force::candidates(p, box, margin, out);
        return;
    }
    const double sx = Boundary::periodic_x ? wx / double(nx) : cell;
    const double sy = Boundary::periodic_y ? wy / double(ny) : cell;

    std::vector<std::uint32_t> cell_of(n);
    std::vector<std::uint32_t> start(std::size_t(nx * ny) + 1, 0);
    for (std::size_t k = 0; k < n; ++k) {
        const auto cx = std::clamp<std::int64_t>(std::int64_t((double(p.x[k]) - dom.x0) / sx), 0, nx - 1);
        const auto cy = std::clamp<std::int64_t>(std::int64_t((double(p.y[k]) - dom.y0) / sy), 0, ny - 1);
        cell_of[k] = std::uint32_t(cy * nx + cx);
        ++start[cell_of[k] + 1];
    }
    for (std::size_t c = 0; c + 1 < start.size(); ++c) start[c + 1] += start[c];
    std::vector<std::uint32_t> sorted(n);
    {
        std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
        for (std::size_t k = 0; k < n; ++k) sorted[fill[cell_of[k]]++] = std::uint32_t(k);
    }

    const int blocks = n >= parallel_threshold ? max_threads() : 1;
    std::vector<std::vector<particle_pair>> found(static_cast<std::size_t>(blocks));
MHBS_OMP(omp parallel for schedule(static, 1))
    for (int b = 0; b < blocks; ++b) {
        const std::size_t lo = n * std::size_t(b) / std::size_t(blocks);
        const std::size_t hi = n * std::size_t(b + 1) / std::size_t(blocks);
        auto& mine = found[std::size_t(b)];
        std::vector<std::uint32_t> partners;
        for (std::size_t a = lo; a < hi; ++a) {
            partners.clear();
            const std::int64_t cx = cell_of[a] % nx, cy = cell_of[a] / nx;
            for (std::int64_t oy = -1; oy <= 1; ++oy)
                for (std::int64_t ox = -1; ox <= 1; ++ox) {
                    std::int64_t qx = cx + ox, qy = cy + oy;
                    if constexpr (Boundary::periodic_x) qx = (qx + nx) % nx;
                    else if (qx < 0 || qx >= nx) continue;
                    if constexpr (Boundary::periodic_y) qy = (qy + ny) % ny;
                    else if (qy < 0 || qy >= ny) continue;
                    const std::size_t q = std::size_t(qy * nx + qx);
                    for (std::uint32_t s = start[q]; s < start[q + 1]; ++s) {
                        const std::uint32_t b2 = sorted[s];
                        if (b2 > a && within_reach(p, box, a, b2, margin)) partners.push_back(b2);
                    }
                }
            std::sort(partners.begin(), partners.end());
            for (auto b2 : partners) mine.push_back({std::uint32_t(a), b2});
        }
    }
    std::size_t total = 0;
    for (const auto& f : found) total += f.size();
    out.reserve(total);
    for (const auto& f : found) out.insert(out.end(), f.begin(), f.end());
}

}  // namespace detail

/// Cells rebuilt every step (skin 0 by default).
struct linked_cells {
    using parameters = every_step_parameters;

    template <class S, class Boundary>
    static void candidates(const particle_store<S>& p, const Boundary& box, double margin,
                           std::vector<particle_pair>& out) {
        detail::cell_candidates(p, box, margin, out);
    }
};

}  // namespace mhbs::neighbour
