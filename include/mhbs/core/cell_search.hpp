// The one linked-cell pair search of mhbs, as a counting sort (after Cabana): points are binned
// into square cells at least one interaction reach wide, a prefix sum gives each cell its slice of
// a permutation array, and each point tests only the 3 x 3 cells around its own. The neighbour
// search of the engine and the contact search of a saved state both call it, each with its own
// pair test.
//
// Pairs come out sorted by (i, j): each block of points is handled by one thread into its own
// buffer, the buffers are joined in block order, so the list is the same for any thread count.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "mhbs/core/pair.hpp"
#include "mhbs/core/parallel.hpp"

namespace mhbs {

/// The grid of a search: the box the points lie in and the cell side (at least the largest
/// reach of a pair). Along a periodic direction the box is the period.
struct cell_grid {
    double x0 = 0, y0 = 0, x1 = 0, y1 = 0;
    double cell = 1;
};

/// Every pair (a < b) of the n points for which near(a, b) holds, among points in the same or
/// adjacent cells, sorted by pair. Returns false, leaving `out` empty, when a periodic direction
/// has fewer than three cells (a cell would be visited twice): the caller then tests all pairs.
template <bool PeriodicX, bool PeriodicY, class X, class Near>
bool cell_pairs(const X* x, const X* y, std::size_t n, cell_grid g, Near&& near, std::vector<particle_pair>& out) {
    out.clear();
    if (n < 2) return true;
    double cell = g.cell;
    const double wx = g.x1 - g.x0, wy = g.y1 - g.y0;
    // Keep the grid no larger than a few cells per point, whatever the spread.
    while ((wx / cell + 1) * (wy / cell + 1) > 4.0 * double(n) + 64) cell *= 1.5;
    auto cells_along = [cell](double width, bool periodic) {
        return periodic ? std::int64_t(std::floor(width / cell)) : std::int64_t(std::floor(width / cell)) + 1;
    };
    const std::int64_t nx = std::max<std::int64_t>(1, cells_along(wx, PeriodicX));
    const std::int64_t ny = std::max<std::int64_t>(1, cells_along(wy, PeriodicY));
    if ((PeriodicX && nx < 3) || (PeriodicY && ny < 3)) return false;
    const double sx = PeriodicX ? wx / double(nx) : cell;
    const double sy = PeriodicY ? wy / double(ny) : cell;

    std::vector<std::uint32_t> cell_of(n);
    std::vector<std::uint32_t> start(std::size_t(nx * ny) + 1, 0);
    for (std::size_t k = 0; k < n; ++k) {
        // Clamped before the cast: a point far outside the grid would overflow the integer.
        const auto cx = std::int64_t(std::clamp((double(x[k]) - g.x0) / sx, 0.0, double(nx - 1)));
        const auto cy = std::int64_t(std::clamp((double(y[k]) - g.y0) / sy, 0.0, double(ny - 1)));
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
                    if constexpr (PeriodicX) qx = (qx + nx) % nx;
                    else if (qx < 0 || qx >= nx) continue;
                    if constexpr (PeriodicY) qy = (qy + ny) % ny;
                    else if (qy < 0 || qy >= ny) continue;
                    const std::size_t q = std::size_t(qy * nx + qx);
                    for (std::uint32_t s = start[q]; s < start[q + 1]; ++s) {
                        const std::uint32_t b2 = sorted[s];
                        if (b2 > a && near(a, std::size_t(b2))) partners.push_back(b2);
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
    return true;
}

}  // namespace mhbs
