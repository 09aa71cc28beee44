// Time-step settings and the PFC-style critical time step (spec section 6).
//
//   dt_crit = min over particles of min( sqrt(m / K_t), sqrt(I / K_r) )
//
// K_t is taken per translational degree of freedom, K_x = sum(kn nx^2 + ks ny^2) and
// K_y = sum(kn ny^2 + ks nx^2), the larger of the two counting; K_r = sum(ks r_p^2 + km).
// With this per-degree-of-freedom form a 6 mm disc held by four contacts at 90 degrees is limited
// in rotation (about 4.7e-6 s), as the spec states. A disc with fewer contacts is assumed to have at
// least one contact of the particle part's stiffness, so a loose disc cannot set a step that the
// next collision would make unstable.
#pragma once

#include <cmath>
#include <cstddef>
#include <limits>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "mhbs/core/error.hpp"

namespace mhbs {

enum class time_step_mode {
    automatic,        // dt = safety * dt_crit, recomputed at every neighbour rebuild
    fixed,            // a given dt; refused when above dt_crit
    fixed_unguarded,  // a given dt, never checked: for stability experiments only
};

struct time_step_settings {
    time_step_mode mode = time_step_mode::automatic;
    double safety = 0.8;        // fraction of dt_crit in automatic mode
    double dt = 0.0;            // the fixed step (s)
    double density_scaling = 1.0;  // masses and inertias multiplied by this (quasi-static runs)

    void validate() const {
        require_in_open_closed("time_step.safety", safety, 0.0, 1.0);
        if (mode != time_step_mode::automatic) require_positive("time_step.dt", dt);
        require_positive("time_step.density_scaling", density_scaling);
    }
};

/// The bound and the particle that sets it.
struct critical_step {
    double dt = std::numeric_limits<double>::infinity();
    std::size_t particle = 0;
    double stiffness = 0;    // K_t (N/m) or K_r (N m/rad) of that particle
    bool rotational = false;
    bool boundary_disc = false;  // set by a boundary's own discs (membrane chain)

    template <class Ar>
    void serialize(Ar& ar) {
        ar(dt)(particle)(stiffness)(rotational)(boundary_disc);
    }

    [[nodiscard]] std::string describe() const {
        return fmt::format("dt_crit = {:.4g} s, set by {} {} ({} stiffness {:.4g} {})", dt,
                           boundary_disc ? "boundary disc" : "particle", particle,
                           rotational ? "rotational" : "translational", stiffness, rotational ? "N m/rad" : "N/m");
    }
};

/// Per-particle stiffness sums, filled by the contacts, bonds and walls of a scene.
struct stiffness_sums {
    std::vector<double> kx, ky, kr;
    void reset(std::size_t n) {
        kx.assign(n, 0.0);
        ky.assign(n, 0.0);
        kr.assign(n, 0.0);
    }
};

/// floor_kt, floor_kr(p): the stiffness of one contact assumed for every disc.
template <class MassOf, class InertiaOf, class FloorRot>
critical_step critical_time_step(const stiffness_sums& k, std::size_t n, MassOf&& mass, InertiaOf&& inertia,
                                 double floor_kt, FloorRot&& floor_kr) {
    critical_step best;
    for (std::size_t p = 0; p < n; ++p) {
        const double kt = std::max({k.kx[p], k.ky[p], floor_kt});
        const double kr = std::max(k.kr[p], floor_kr(p));
        const double t = std::sqrt(mass(p) / kt);
        const double r = std::sqrt(inertia(p) / kr);
        if (t < best.dt) best = {t, p, kt, false};
        if (r < best.dt) best = {r, p, kr, true};
    }
    return best;
}

}  // namespace mhbs
