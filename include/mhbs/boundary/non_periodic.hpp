// What every non-periodic boundary shares: no minimum image, and a search over the discs' bounding
// box.
#pragma once

#include "mhbs/boundary/domain.hpp"
#include "mhbs/core/particle_store.hpp"

namespace mhbs::boundary {

struct non_periodic {
    static constexpr bool periodic_x = false, periodic_y = false;

    template <class S>
    void minimum_image(S&, S&) const noexcept {}

    template <class S>
    domain search_domain(const particle_store<S>& p) const noexcept {
        return bounding_domain(p);
    }
};

}  // namespace mhbs::boundary
