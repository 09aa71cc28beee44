// PFC-style central differences (leapfrog): velocities live at half steps, positions and forces
// at whole steps (spec section 6).
//
//   v(t + dt/2) = v(t - dt/2) + dt * D(F(t), v(t - dt/2)) / m,   x(t + dt) = x(t) + dt * v(t + dt/2)
//
// with D the damping policy. The loop touches each particle once, reads and writes whole
// columns, and has no branch but the damping sign, so it vectorises.
#pragma once

#include <algorithm>
#include <cstddef>

#include "mhbs/core/parallel.hpp"
#include "mhbs/core/particle_store.hpp"
#include "mhbs/integrate/damping.hpp"

namespace mhbs::integrate {

/// What one integration pass reports to the watchdog and the rebuild trigger.
template <class S>
struct step_report {
    S fastest2;  // largest squared speed
    S probe;     // 0, or NaN when any position or rotation became non-finite
};

template <class Damping>
struct leapfrog {
    using damping = Damping;
    struct parameters {
        [[no_unique_address]] typename Damping::parameters damping{};
        double gravity_x = 0.0, gravity_y = 0.0;  // body acceleration (m/s^2)
        void validate() const {
            damping.validate();
            mhbs::detail::require_finite("integration.gravity_x", gravity_x);
            mhbs::detail::require_finite("integration.gravity_y", gravity_y);
        }
    };

    /// Advances particles [begin, end); reports the largest squared speed and a NaN probe. Not
    /// inlined (one call per block) so that a profile still tells the integration from the rest.
    template <class S>
    [[gnu::noinline]] static step_report<S> step(const parameters& prm, particle_store<S>& p, S dt, std::size_t begin, std::size_t end) noexcept {
        const S gx = S(prm.gravity_x), gy = S(prm.gravity_y);
        S* __restrict x = p.x.data();
        S* __restrict y = p.y.data();
        S* __restrict vx = p.vx.data();
        S* __restrict vy = p.vy.data();
        S* __restrict w = p.w.data();
        S* __restrict rot = p.rotation.data();
        const S* __restrict fx = p.fx.data();
        const S* __restrict fy = p.fy.data();
        const S* __restrict tq = p.torque.data();
        const S* __restrict im = p.inv_m.data();
        const S* __restrict ii = p.inv_inertia.data();
        S fastest = 0, probe = 0;
MHBS_OMP(omp simd reduction(max : fastest) reduction(+ : probe))
        for (std::size_t k = begin; k < end; ++k) {
            const S m = im[k] > S(0) ? S(1) / im[k] : S(0);  // 1/m = 0 pins a disc
            const S ax = Damping::apply(prm.damping, fx[k] + m * gx, vx[k]) * im[k];
            const S ay = Damping::apply(prm.damping, fy[k] + m * gy, vy[k]) * im[k];
            const S aw = Damping::apply(prm.damping, tq[k], w[k]) * ii[k];
            vx[k] += ax * dt;
            vy[k] += ay * dt;
            w[k] += aw * dt;
            x[k] += vx[k] * dt;
            y[k] += vy[k] * dt;
            rot[k] += w[k] * dt;
            fastest = std::max(fastest, vx[k] * vx[k] + vy[k] * vy[k]);
            probe += (x[k] + y[k] + rot[k]) * S(0);  // 0 unless a NaN or infinity appeared
        }
        return {fastest, probe};
    }
};

using damped_leapfrog = leapfrog<local_damping>;
using undamped_leapfrog = leapfrog<no_damping>;

}  // namespace mhbs::integrate
