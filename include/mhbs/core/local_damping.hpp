// PFC local (non-viscous) damping, per degree of freedom (spec section 6, Table 3: alpha = 0.7):
// F <- F - alpha |F| sign(v). The one copy of the law: the integrator, the membrane chain discs and
// the damped servos all call it.
#pragma once

#include <cmath>

namespace mhbs {

template <class S>
[[nodiscard]] inline S local_damping_force(S force, S velocity, S alpha) noexcept {
    // Selects on values, so the integrator's loop stays vectorisable.
    const S sign = velocity > S(0) ? S(1) : (velocity < S(0) ? S(-1) : S(0));
    return force - alpha * std::abs(force) * sign;
}

}  // namespace mhbs
