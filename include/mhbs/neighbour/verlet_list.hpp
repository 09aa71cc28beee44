// Verlet list: linked-cell search with a skin, rebuilt only when the largest displacement since
// the last build could have brought a new pair into contact (2 * max displacement + wall travel
// reaches the skin).
#pragma once

#include <vector>

#include "mhbs/core/error.hpp"
#include "mhbs/neighbour/linked_cells.hpp"

namespace mhbs::neighbour {

struct verlet_list {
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
