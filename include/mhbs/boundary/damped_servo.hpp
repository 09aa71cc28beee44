// A stress-controlled body (the consolidating top platen, a rigid side wall held at sigma_3): its
// velocity follows the unbalanced load through a mass and local damping,
//   v <- v + (F - alpha |F| sign(v)) dt / m,   F = load the discs put on it - target load.
// A proportional servo with PFC's gain crept on these specimens (far softer than the wall
// contacts) and a stiffer gain chattered; the damped body settles on the target without either.
#pragma once

#include "mhbs/core/error.hpp"
#include "mhbs/core/local_damping.hpp"

namespace mhbs::boundary {

struct damped_servo {
    double alpha = 0.7;  // local damping of the body's motion, [0, 1)

    void validate(const char* name) const { require_in_half_open(name, alpha, 0.0, 1.0); }

    /// The velocity after one step of dt under the unbalanced load F (N) on a body of mass m (kg).
    [[nodiscard]] double next_velocity(double v, double unbalanced_load, double mass, double dt) const noexcept {
        return v + local_damping_force(unbalanced_load, v, alpha) / mass * dt;
    }
};

}  // namespace mhbs::boundary
