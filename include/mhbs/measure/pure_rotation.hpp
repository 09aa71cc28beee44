// Average pure rotation rate (APR, Eq. 14) and pure rotation value (Omega, Eq. 15), spec section 9.
//
// Choice (the source is vague; spec section 9): at contact k between discs 1 and 2 the branch
// vector turns at alpha_dot_k = ((x_2 - x_1) x (v_2 - v_1)) / d^2 (alpha_k the angle of n), and
// the pure rotation rate of disc p is its spin relative to that branch: theta_p = w_p - alpha_dot_k.
//
//   APR = (1/N) sum_k (theta_1 r_1 + theta_2 r_2) / rbar_k,   rbar_k = (r_1 + r_2) / 2,
//
// over the N force-carrying contacts whose contact point lies in the circle. Signed (conjugate
// bands show opposite signs). A rigid rotation of the assembly (v = W x r, w = W) gives 0; equal
// spin w of discs with fixed centres gives 2w. Omega = integral APR dt (pure_rotation_value).
//
// The same formula over a finite interval (rotation increments and branch-angle increments
// between two saved states, divided by the interval) is `add_interval_rotation` (field_grid.hpp), for result
// folders that keep positions and rotations but not velocities.
#pragma once

#include <cmath>
#include <cstddef>
#include <numbers>

#include "mhbs/core/particle_store.hpp"
#include "mhbs/measure/concepts.hpp"
#include "mhbs/measure/measurement_circle.hpp"

namespace mhbs::measure {

/// (theta_1 r_1 + theta_2 r_2) / rbar for one contact: dx, dy = x_2 - x_1 (minimum image),
/// dvx, dvy = v_2 - v_1, w1, w2 spins (counter-clockwise positive), r1, r2 radii.
[[nodiscard]] inline double contact_pure_rotation(double dx, double dy, double dvx, double dvy, double w1, double w2,
                                                  double r1, double r2) noexcept {
    const double d2 = dx * dx + dy * dy;
    const double alpha_dot = d2 > 0 ? (dx * dvy - dy * dvx) / d2 : 0.0;
    const double rbar = 0.5 * (r1 + r2);
    return ((w1 - alpha_dot) * r1 + (w2 - alpha_dot) * r2) / rbar;
}

/// The branch-angle change over an interval, in (-pi, pi]: angle of (x2 - x1) after minus before.
[[nodiscard]] inline double branch_turn(double dx0, double dy0, double dx1, double dy1) noexcept {
    return std::atan2(dx0 * dy1 - dy0 * dx1, dx0 * dx1 + dy0 * dy1);
}

struct apr_result {
    double apr = 0;            // rad/s (or rad per interval for interval_pure_rotation with interval 1)
    std::size_t contacts = 0;  // N
};

/// APR in `circle` from the live state (velocities and spins of the last step).
template <class S, ContactRecords C, class Space = open_space>
    requires BranchRule<Space, S>
[[nodiscard]] apr_result average_pure_rotation_rate(const measurement_circle& circle, const particle_store<S>& p,
                                                    const C& contacts, const Space& space = {}) {
    apr_result res;
    double sum = 0;
    for (std::size_t k = 0; k < contacts.size(); ++k) {
        if (!carries_force(contacts, k)) continue;
        const std::size_t i = std::size_t(contacts.i[k]), j = std::size_t(contacts.j[k]);
        S dx = p.x[j] - p.x[i], dy = p.y[j] - p.y[i];
        space.minimum_image(dx, dy);
        const double d = std::hypot(double(dx), double(dy));
        if (!(d > 0)) continue;
        const double ri = double(p.r[i]), rj = double(p.r[j]);
        const double a = ri - 0.5 * (ri + rj - d);  // contact point x_i + a n
        if (!circle.contains(double(p.x[i]) + a * double(dx) / d, double(p.y[i]) + a * double(dy) / d)) continue;
        sum += contact_pure_rotation(double(dx), double(dy), double(p.vx[j] - p.vx[i]), double(p.vy[j] - p.vy[i]),
                                     double(p.w[i]), double(p.w[j]), ri, rj);
        ++res.contacts;
    }
    if (res.contacts) res.apr = sum / double(res.contacts);
    return res;
}

/// Omega = integral of APR over time (Eq. 15), trapezoidal between samples.
class pure_rotation_value {
public:
    /// Adds the APR sampled at `time`; the first sample only starts the integral.
    void sample(double time, double apr) noexcept {
        if (started_) value_ += 0.5 * (apr + last_apr_) * (time - last_time_);
        started_ = true;
        last_time_ = time;
        last_apr_ = apr;
    }
    /// Adds APR dt directly (rectangle rule), e.g. once per step.
    void add(double apr, double dt) noexcept { value_ += apr * dt; }

    [[nodiscard]] double value() const noexcept { return value_; }
    void reset() noexcept { *this = {}; }

private:
    double value_ = 0, last_time_ = 0, last_apr_ = 0;
    bool started_ = false;
};

}  // namespace mhbs::measure
