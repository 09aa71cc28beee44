// Damping policies of the integrator (spec section 6, Table 3: local 0.7, viscous 0).
#pragma once

#include <cmath>

#include "mhbs/core/error.hpp"
#include "mhbs/core/local_damping.hpp"

namespace mhbs::integrate {

/// PFC local (non-viscous) damping, per degree of freedom (core/local_damping.hpp).
struct local_damping {
    static constexpr bool enabled = true;
    struct parameters {
        double alpha = 0.7;
        void validate() const { require_in_half_open("integration.damping.alpha", alpha, 0.0, 1.0); }
    };
    template <class S>
    static S apply(const parameters& p, S force, S velocity) noexcept {
        return local_damping_force(force, velocity, S(p.alpha));
    }
};

struct no_damping {
    static constexpr bool enabled = false;
    struct parameters {
        void validate() const {}
    };
    template <class S>
    static S apply(const parameters&, S force, S) noexcept {
        return force;
    }
};

}  // namespace mhbs::integrate
