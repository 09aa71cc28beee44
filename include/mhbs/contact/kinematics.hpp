// Contact geometry and kinematics of two discs (spec section 1, Eq. 1).
//
// Computed once per contact per step and handed by const reference to every part of the contact
// law, so the parts never recompute (or disagree on) the normal, overlap or increments.
#pragma once

#include <cmath>

namespace mhbs::contact {

template <class S>
struct contact_kinematics {
    S nx, ny;      // unit normal from i to j; tangent t = (-ny, nx)
    S un;          // overlap r_i + r_j - d (> 0 overlapping, < 0 a gap)
    S r_common;    // 2 r_i r_j / (r_i + r_j)
    S dus;         // shear displacement increment along t over the step
    S dtheta;      // relative rotation increment (w_i - w_j) dt
};

/// dx, dy = x_j - x_i (minimum image already applied); dvx, dvy = v_j - v_i.
template <class S>
[[nodiscard]] inline contact_kinematics<S> compute_kinematics(S dx, S dy, S ri, S rj, S dvx, S dvy,
                                                              S wi, S wj, S dt) noexcept {
    const S d2 = dx * dx + dy * dy;
    // Coincident centres have no normal; any unit vector keeps the arithmetic finite.
    const bool coincident = !(d2 > S(0));
    const S d = std::sqrt(d2);
    const S inv_d = coincident ? S(0) : S(1) / d;
    contact_kinematics<S> k;
    k.nx = coincident ? S(1) : dx * inv_d;
    k.ny = coincident ? S(0) : dy * inv_d;
    k.un = ri + rj - d;
    k.r_common = S(2) * ri * rj / (ri + rj);
    // Eq. 1: relative tangential velocity of j with respect to i at the contact point.
    k.dus = ((-k.ny) * dvx + k.nx * dvy - (wi * ri + wj * rj)) * dt;
    k.dtheta = (wi - wj) * dt;
    return k;
}

}  // namespace mhbs::contact
