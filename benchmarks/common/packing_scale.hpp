// Packings brought to a chosen coordination by scaling their centres (benchmarks/scaling and
// benchmarks/stability): a smaller scale brings every pair closer, so touching contacts per disc
// fall monotonically with it.
#pragma once

#include <cstddef>
#include <vector>

#include "mhbs/mhbs.hpp"

namespace mhbs_benchmarks {

/// The packing with its centres (and box) scaled by s about the box's lower-left corner.
inline mhbs::packing scaled(const mhbs::packing& p, double s) {
    mhbs::packing q = p;
    for (std::size_t k = 0; k < q.size(); ++k) {
        q.x[k] = p.box_x0 + s * (p.x[k] - p.box_x0);
        q.y[k] = p.box_y0 + s * (p.y[k] - p.box_y0);
    }
    q.box_x1 = p.box_x0 + s * (p.box_x1 - p.box_x0);
    q.box_y1 = p.box_y0 + s * (p.box_y1 - p.box_y0);
    return q;
}

/// 2 x (pairs that overlap) / N of a static packing, through the library's linked-cell search.
inline double static_touching(const mhbs::packing& p) {
    mhbs::particle_store<double> store;
    for (std::size_t k = 0; k < p.size(); ++k) store.add(p.x[k], p.y[k], p.r[k], 1.0);
    std::vector<mhbs::particle_pair> pairs;
    mhbs::neighbour::linked_cells::candidates(store, mhbs::boundary::rigid_walls{}, 0.0, pairs);
    return 2.0 * double(pairs.size()) / double(p.size());
}

/// The scale of the centres that gives `target` touching contacts per disc (bisection).
inline double scale_for(const mhbs::packing& p, double target) {
    double lo = 0.85, hi = 1.05;  // touching(lo) >= target >= touching(hi)
    for (int it = 0; it < 50; ++it) {
        const double mid = 0.5 * (lo + hi);
        if (static_touching(scaled(p, mid)) >= target) lo = mid;
        else hi = mid;
    }
    return 0.5 * (lo + hi);
}

}  // namespace mhbs_benchmarks
