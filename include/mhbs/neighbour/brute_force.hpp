// O(N^2) reference search: every pair is tested. Slow on purpose; the other policies are
// tested against it.
#pragma once

#include <cstdint>
#include <vector>

#include "mhbs/core/error.hpp"
#include "mhbs/core/pair.hpp"
#include "mhbs/core/particle_store.hpp"

namespace mhbs::neighbour {

/// Search settings of the policies that rebuild every step by default.
struct every_step_parameters {
    double skin = 0.0;  // search margin (m); 0 rebuilds every step
    void validate() const { require_non_negative("neighbour.skin", skin); }
};

namespace detail {

/// Whether discs a and b are closer than their radii plus margin (minimum image applied).
template <class S, class Boundary>
bool within_reach(const particle_store<S>& p, const Boundary& box, std::size_t a, std::size_t b, double margin) noexcept {
    S dx = p.x[b] - p.x[a], dy = p.y[b] - p.y[a];
    box.minimum_image(dx, dy);
    const double reach = double(p.r[a]) + double(p.r[b]) + margin;
    return double(dx) * dx + double(dy) * dy < reach * reach;
}

}  // namespace detail

struct brute_force {
    using parameters = every_step_parameters;

    template <class S, class Boundary>
    static void candidates(const particle_store<S>& p, const Boundary& box, double margin,
                           std::vector<particle_pair>& out) {
        out.clear();
        const std::size_t n = p.size();
        for (std::size_t a = 0; a < n; ++a)
            for (std::size_t b = a + 1; b < n; ++b)
                if (detail::within_reach(p, box, a, b, margin)) out.push_back({std::uint32_t(a), std::uint32_t(b)});
    }
};

}  // namespace mhbs::neighbour
