// The states a hydrate bond row passes through and how a bond fails (spec section 4).
#pragma once

#include <cstdint>

namespace mhbs::contact {

/// Failure modes of a bond (spec section 4), in the order the counters are reported.
enum class bond_failure : std::uint8_t {
    none = 0,
    tension = 1,             // Fn_b < -R_tb
    compression = 2,         // Fn_b > R_cb
    shear_tension = 3,       // Eq. 8b with Fn_b < 0
    shear_compression = 4,   // Eq. 8b with Fn_b >= 0
};

/// Bond state stored per contact. `debris` exists only under post_failure::stiff_debris and
/// `roughened` (a failed bond whose discs still touch) only under post_failure::residual_caps.
enum class bond_state : std::uint8_t { none = 0, intact = 1, debris = 2, roughened = 3 };

/// What happened to a row's bond in the current step, for the two passes and the failure log.
enum class bond_step_event : std::uint8_t {
    none = 0,
    pending = 1,  // pass 1 could not decide Eq. 9 cheaply; pass 2 (resolve) must
    failed = 2,   // failed in this step, not yet in the failure log
};

}  // namespace mhbs::contact
