// What a contact law returns: the contact action and, for the time-step guard, its stiffness.
#pragma once

namespace mhbs::contact {

/// Total contact action; stored quantities are what disc i receives (spec section 1).
template <class S>
struct contact_force {
    S fn;  // normal force, compression positive; force on i is -fn n + fs t
    S fs;  // shear force along t
    S m;   // moment on i (j receives -m)
};

/// Stiffnesses one contact presents (spec section 6).
struct contact_stiffness {
    double kn = 0, ks = 0, km = 0;
};

}  // namespace mhbs::contact
