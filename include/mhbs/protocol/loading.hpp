// How the shear stage loads the specimen (spec sections 8 and 10): the loading driver.
//
//   constant_rate  the top platen moves at eps_dot H0 from a start ramp to the end of the test. Its
//                  result depends on eps_dot: a bonded cascade runs while the platen keeps moving.
//   equilibrium    the platen moves by one strain increment at a time, along a smooth (sin^2) speed
//                  profile so that no move starts or stops with a jump, then holds still until the
//                  specimen is in equilibrium under its membranes: the unbalanced force ratio below
//                  `tolerance` and the side boundary's own unbalance (a membrane chain's net forces
//                  over its confining forces, a servo wall's load error) below `side_tolerance`.
//                  Only then does the next increment start. (Static differences are no criterion:
//                  a held specimen at an unbalanced ratio of 1e-12 still had its two platens'
//                  stresses 1.4-2.9 % apart and its membranes' lateral load 0.5 % off sigma_3 H; the
//                  membrane's springs and its ends on the platens carry the difference.) The result depends on the tolerance and the increment, not on a speed,
//                  and the cost goes where the specimen changes (a cascade relaxes longer).
//
// A relaxation that does not reach the tolerance within `max_relax_steps` is stopped, counted and
// reported (increments.csv, summary.json), never passed silently.
#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <string>

#include <fmt/format.h>

#include "mhbs/core/error.hpp"

namespace mhbs::protocol {

enum class loading_choice { constant_rate, equilibrium };

inline const char* to_string(loading_choice l) noexcept {
    return l == loading_choice::constant_rate ? "constant_rate" : "equilibrium";
}

inline loading_choice loading_from(const std::string& name, const std::string& option) {
    if (name == "constant_rate") return loading_choice::constant_rate;
    if (name == "equilibrium") return loading_choice::equilibrium;
    throw invalid_parameter(option, fmt::format("must be 'constant_rate' or 'equilibrium', got '{}'", name));
}

/// How a move drives the specimen: the top platen alone, or the platen with an affine vertical
/// velocity field through the specimen (loading.hpp's header).
enum class move_choice { platen, affine };

inline const char* to_string(move_choice m) noexcept { return m == move_choice::platen ? "platen" : "affine"; }

/// The knobs of the equilibrium driver. Halving `tolerance` or `increment` is its quasi-static
/// check (spec section 10); the others set how fast it gets there.
struct equilibrium_settings {
    double increment = 1.0e-4;         // axial strain per increment (the first, and the smallest)
    double max_increment = 0;          // > increment: increments double after each quiet one, up to this
                                       // (0: every increment is `increment`)
    double quiet_share = 1.0e-4;       // quiet: fewer bonds broke than this share of those formed (and < 1)
    double tolerance = 1.0e-4;         // unbalanced force ratio at which a relaxation ends
    double side_tolerance = 5.0e-3;  // side boundary's unbalance (boundary side_unbalance())
    double platen_rate = 0.0625;       // mean axial strain rate of a move (1/s)
    std::int64_t max_relax_steps = 200000;  // cap per increment (reported when reached)
    int check_every = 10;              // steps between two equilibrium checks while relaxing
    move_choice move = move_choice::platen;

    template <class Ar>
    void serialize(Ar& ar) {
        ar(increment)(max_increment)(quiet_share)(tolerance)(side_tolerance)(platen_rate)(max_relax_steps)(check_every);
        ar(move);
    }

    void validate() const {
        require_in_open_closed("equilibrium.increment", increment, 0.0, 0.01);
        if (max_increment != 0) require_in_closed("equilibrium.max_increment", max_increment, increment, 0.01);
        require_in_half_open("equilibrium.quiet_share", quiet_share, 0.0, 1.0);
        require_in_open("equilibrium.tolerance", tolerance, 0.0, 0.1);
        require_in_open("equilibrium.side_tolerance", side_tolerance, 0.0, 0.5);
        require_in_open_closed("equilibrium.platen_rate", platen_rate, 0.0, 100.0, " 1/s");
        require_in_closed("equilibrium.max_relax_steps", double(max_relax_steps), 1.0, 1.0e9);
        require_in_closed("equilibrium.check_every", double(check_every), 1.0, 10000.0);
    }
};

/// The next increment's size: twice the last one after a quiet increment (fewer bonds broke than
/// quiet_share of those formed, and at most none when that share is below one bond), up to
/// max_increment; the smallest after any other. Cascades are thus crossed in small steps, the
/// elastic and the quiet softening stretches in large ones.
[[nodiscard]] inline double next_increment_size(const equilibrium_settings& s, double last, std::int64_t broken,
                                                std::int64_t bonds_formed) noexcept {
    if (!(s.max_increment > s.increment)) return s.increment;
    const bool quiet = double(broken) < std::max(1.0, s.quiet_share * double(bonds_formed));
    return quiet ? std::min(2.0 * last, s.max_increment) : s.increment;
}

/// Platen speed of a smooth move, as a fraction of its mean speed, at tau = elapsed / duration in
/// [0, 1]: 2 sin^2(pi tau), zero speed and zero acceleration at both ends, integral 1 over the move.
[[nodiscard]] inline double smooth_move_speed(double tau) noexcept {
    if (!(tau > 0.0 && tau < 1.0)) return 0.0;
    const double s = std::sin(std::numbers::pi * tau);
    return 2.0 * s * s;
}

/// How far a held specimen is from equilibrium (each relative, dimensionless).
struct equilibrium_error {
    double unbalanced = 1.0;  // mean unbalanced force / mean contact force
    double sides = 1.0;       // the side boundary's unbalance (membrane chains or servo walls)

    [[nodiscard]] bool within(const equilibrium_settings& s) const noexcept {
        return unbalanced < s.tolerance && sides < s.side_tolerance;
    }
    template <class Ar>
    void serialize(Ar& ar) {
        ar(unbalanced)(sides);
    }
};

/// The mechanics of one increment on one controlled coordinate x (the platen's travel, or any
/// kinematically driven body): a smooth move from x_begin to x_end at a mean speed, then a hold
/// until an equilibrium check passes or the step cap is reached. The caller steps its simulation.
struct equilibrium_increment {
    double x_begin = 0, x_end = 0, time0 = 0, duration = 0;
    bool moving = false, done = true;
    std::int64_t relax_steps = 0;
    // Holding steps at the first check whose unbalanced ratio was below 1e-2, 1e-3 and the tolerance
    // (0: not yet): how the ratio decays in a hold, and whether the sides are what it waits for.
    std::array<std::int64_t, 3> first_below{};

    void start(double x_now, double x_target, double time, double mean_speed) noexcept {
        x_begin = x_now;
        x_end = x_target;
        time0 = time;
        duration = std::abs(x_target - x_now) / mean_speed;
        moving = duration > 0;
        done = false;
        relax_steps = 0;
        first_below = {};
    }

    /// Velocity of x over the step [time, time + dt]. The step that ends the move lands x on x_end
    /// exactly (to rounding) and ends the move.
    [[nodiscard]] double velocity(double time, double dt, double x_now) noexcept {
        if (!moving) return 0.0;
        const double v = (x_end - x_begin) / duration * smooth_move_speed((time + 0.5 * dt - time0) / duration);
        // A move of a few steps would overshoot its target at mid-move speed: land instead.
        const bool passes = (x_end - x_now - v * dt) * (x_end - x_begin) <= 0;
        if ((time + dt - time0) / duration >= 1.0 || passes) {
            moving = false;
            return (x_end - x_now) / dt;
        }
        return v;
    }

    /// After a step with x held: true when the increment ends, with `error` at its end. `measure`
    /// (returning equilibrium_error) is called every check_every steps and at the cap.
    template <class Measure>
    bool hold_step(const equilibrium_settings& s, Measure&& measure, equilibrium_error& error, bool& capped) {
        ++relax_steps;
        capped = relax_steps >= s.max_relax_steps;
        if (relax_steps % s.check_every != 0 && !capped) return false;
        error = measure();
        const std::array<double, 3> marks{1.0e-2, 1.0e-3, s.tolerance};
        for (std::size_t k = 0; k < marks.size(); ++k)
            if (first_below[k] == 0 && error.unbalanced < marks[k]) first_below[k] = relax_steps;
        if (!error.within(s) && !capped) return false;
        capped = capped && !error.within(s);
        done = true;
        return true;
    }

    template <class Ar>
    void serialize(Ar& ar) {
        ar(x_begin)(x_end)(time0)(duration)(moving)(done)(relax_steps)(first_below);
    }
};

/// One increment of the equilibrium driver, as increments.csv lists it.
struct increment_record {
    double eps_begin = 0, eps_end = 0;
    std::int64_t step_begin = 0, move_steps = 0, relax_steps = 0;
    std::int64_t broken = 0;  // bonds that broke in this increment (move and relaxation)
    equilibrium_error error{};
    std::int64_t capped = 0;  // 1: the relaxation hit max_relax_steps (an integer: checkpoints copy this record
                              // as bytes, and a bool would leave padding of undefined value)
    std::array<std::int64_t, 3> steps_below{};  // equilibrium_increment::first_below at the end of the hold

    template <class Ar>
    void serialize(Ar& ar) {
        ar(eps_begin)(eps_end)(step_begin)(move_steps)(relax_steps)(broken)(capped)(error)(steps_below);
    }
};

}  // namespace mhbs::protocol
