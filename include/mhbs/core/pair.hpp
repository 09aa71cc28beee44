// A contact's identity: the ordered pair of particle indices (i < j).
#pragma once

#include <cstdint>

namespace mhbs {

struct particle_pair {
    std::uint32_t i, j;
    friend constexpr bool operator==(particle_pair, particle_pair) = default;
    friend constexpr bool operator<(particle_pair a, particle_pair b) {
        return a.i < b.i || (a.i == b.i && a.j < b.j);
    }
};

}  // namespace mhbs
