// The neighbour-search slot. A search returns every pair (i < j) whose gap is below `margin`,
// sorted by pair; the simulation decides when to call it from the policy's skin.
#pragma once

#include <concepts>
#include <vector>

#include "mhbs/boundary/rigid_walls.hpp"
#include "mhbs/core/pair.hpp"
#include "mhbs/core/particle_store.hpp"

namespace mhbs::neighbour {

template <class N>
concept NeighbourSearch = requires(const typename N::parameters& p, const particle_store<double>& ps,
                                   const boundary::rigid_walls& b, std::vector<particle_pair>& out) {
    { p.validate() };
    { p.skin } -> std::convertible_to<double>;
    { N::candidates(ps, b, 0.0, out) };
};

}  // namespace mhbs::neighbour
