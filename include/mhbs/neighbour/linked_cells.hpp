// Linked-cell neighbour search: the pair search of core/cell_search.hpp with the boundary's
// search domain and minimum image, returning every pair whose gap is below the margin.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "mhbs/core/cell_search.hpp"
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
    const cell_grid grid{dom.x0, dom.y0, dom.x1, dom.y1, 2 * r_max + margin};
    auto near = [&](std::size_t a, std::size_t b) { return within_reach(p, box, a, b, margin); };
    if (!cell_pairs<Boundary::periodic_x, Boundary::periodic_y>(p.x.data(), p.y.data(), n, grid, near, out))
        brute_force::candidates(p, box, margin, out);
}

}  // namespace detail

/// Linked cells rebuilt every step (skin 0 by default).
struct linked_cells {
    using parameters = every_step_parameters;

    template <class S, class Boundary>
    static void candidates(const particle_store<S>& p, const Boundary& box, double margin,
                           std::vector<particle_pair>& out) {
        detail::cell_candidates(p, box, margin, out);
    }
};

/// Linked cells with a skin (the Verlet-list idea on a cell search): the pair list is rebuilt only
/// when the largest displacement since the last build could have brought a new pair into contact
/// (2 * max displacement + wall travel reaches the skin).
struct linked_cells_with_skin {
    struct parameters {
        double skin = 1.0e-3;  // search margin (m), about 0.13 D50 of the default specimen
        void validate() const { require_positive("neighbour.skin", skin); }
    };

    template <class S, class Boundary>
    static void candidates(const particle_store<S>& p, const Boundary& box, double margin,
                           std::vector<particle_pair>& out) {
        detail::cell_candidates(p, box, margin, out);
    }
};

}  // namespace mhbs::neighbour
