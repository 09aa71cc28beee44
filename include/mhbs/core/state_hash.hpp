// A hash of the particle state, for determinism checks (same inputs, same bits).
#pragma once

#include <cstdint>
#include <cstring>

#include "mhbs/core/particle_store.hpp"

namespace mhbs {

template <class S>
std::uint64_t state_hash(const particle_store<S>& p) noexcept {
    std::uint64_t h = 1469598103934665603ull;  // FNV-1a
    auto mix = [&h](const auto& column, std::size_t n) {
        const auto* bytes = reinterpret_cast<const unsigned char*>(column.data());
        for (std::size_t b = 0; b < n * sizeof(S); ++b) {
            h ^= bytes[b];
            h *= 1099511628211ull;
        }
    };
    for (const auto* c : {&p.x, &p.y, &p.vx, &p.vy, &p.w}) mix(*c, p.size());
    return h;
}

}  // namespace mhbs
