// Local (non-viscous) damping, F <- F - alpha |F| sign(v) (spec section 6), on a one-degree-of-
// freedom oscillator: a disc pressed between a floor and a ceiling wall (frictionless, kn each),
// both overlapping it by delta0 at rest. While the amplitude stays below delta0 both walls push,
// so the disc is a linear oscillator of stiffness K = 2 kn about the mid-height.
//
// Derivation (x from equilibrium, restoring force F = -K x):
//  - moving towards equilibrium F and v have the same sign: the damped force is (1 - alpha) F,
//    so from rest at amplitude A0 the disc reaches x = 0 with kinetic energy (1 - alpha) K A0^2 / 2;
//  - moving away F opposes v: the damped force is (1 + alpha) F, so it stops at A1 with
//    (1 + alpha) K A1^2 / 2 = (1 - alpha) K A0^2 / 2.
// Per half cycle: the energy K A^2 / 2 at the turning points scales by (1 - alpha) / (1 + alpha),
// the amplitude by sqrt((1 - alpha) / (1 + alpha)). (Small alpha: energy lost per full cycle
// ~ 4 alpha, equal to 4 pi xi of viscous damping, i.e. PFC's alpha = pi xi.)
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>
#include <vector>

#include "engine/engine_support.hpp"
#include "mhbs/core/core.hpp"
#include "mhbs/scene/scene.hpp"

namespace {

using damped_scene = mhbs::simulation<mhbs::scene_config<double, mhbs::contact::frictional_law,
                                                         mhbs::integrate::damped_leapfrog,
                                                         mhbs::neighbour::brute_force, mhbs::boundary::rigid_walls>>;

/// Amplitudes |x| at successive turning points.
std::vector<double> turning_amplitudes(double alpha, int half_cycles) {
    const double r = 3e-3, kn = 6e8, delta0 = 1e-5, a0 = 5e-6;
    const double h = 2 * r - 2 * delta0;  // ceiling height; equilibrium at y = h / 2
    const double y_eq = h / 2;
    mhbs::boundary::rigid_walls walls({{-1.0, 0.0, 1.0, 0.0, 0, 0, kn}, {1.0, h, -1.0, h, 0, 0, kn}});
    mhbs::packing discs;
    discs.add(0.0, y_eq + a0, r);
    damped_scene::settings s;
    s.integration.damping.alpha = alpha;
    const double m = engine_test::disc_mass(r);
    const double period = 2 * std::numbers::pi * std::sqrt(m / (2 * kn));
    s.time_step.mode = mhbs::time_step_mode::fixed;
    s.time_step.dt = period / 2000;
    damped_scene sim(s, walls, discs);
    auto& p = sim.particles();
    std::vector<double> amplitude{a0};
    // In leapfrog the turning point is the whole-step position between two half-step velocities
    // of opposite sign: the y before the step whose velocity update flips the sign.
    for (int k = 0; k < 200 * 2000 && int(amplitude.size()) <= half_cycles; ++k) {
        const double y = p.y[0], v_before = p.vy[0];
        sim.step();
        if (k > 0 && ((v_before > 0) != (p.vy[0] > 0))) amplitude.push_back(std::abs(y - y_eq));
    }
    return amplitude;
}

}  // namespace

TEST_CASE("local damping: amplitude ratio per half cycle is sqrt((1 - alpha) / (1 + alpha))", "[engine][damping]") {
    const double alpha = GENERATE(0.0, 0.1, 0.3, 0.7);
    const auto a = turning_amplitudes(alpha, 8);
    REQUIRE(a.size() == 9);
    const double expected = std::sqrt((1 - alpha) / (1 + alpha));
    for (std::size_t k = 1; k < a.size(); ++k) {
        INFO("alpha = " << alpha << ", half cycle " << k << ": A_k / A_(k-1) = " << a[k] / a[k - 1]);
        CHECK(a[k] / a[k - 1] == Approx(expected).epsilon(1e-4));  // measured within 1e-5
    }
    // Over 8 half cycles the energy at the turning points scales by ((1 - alpha) / (1 + alpha))^8.
    CHECK(a[8] * a[8] / (a[0] * a[0]) == Approx(std::pow((1 - alpha) / (1 + alpha), 8)).epsilon(1e-2));
}

TEST_CASE("the one local damping law and the damped servo give hand-computed values", "[engine][damping][servo]") {
    // F - alpha |F| sign(v) with alpha = 0.7 and F = 10 N:
    //   v > 0: 10 - 7 = 3;  v < 0: 10 + 7 = 17;  v = 0: 10 (no damping at rest).
    CHECK(mhbs::local_damping_force(10.0, 1.0, 0.7) == Approx(3.0).epsilon(1e-15));
    CHECK(mhbs::local_damping_force(10.0, -1.0, 0.7) == Approx(17.0).epsilon(1e-15));
    CHECK(mhbs::local_damping_force(10.0, 0.0, 0.7) == 10.0);
    CHECK(mhbs::local_damping_force(-10.0, 1.0, 0.7) == Approx(-17.0).epsilon(1e-15));
    CHECK(mhbs::local_damping_force(2.0f, 1.0f, 0.5f) == 1.0f);  // float: 2 - 0.5 * 2 = 1 exactly
    // The integrator's policy is the same law.
    mhbs::integrate::local_damping::parameters p;
    CHECK(mhbs::integrate::local_damping::apply(p, 10.0, -1.0) == mhbs::local_damping_force(10.0, -1.0, 0.7));

    // Servo: mass 2 kg, dt 0.5 s, alpha 0.7, a body driven by an unbalanced load F(v) = 4 - 8 v (N);
    // the step is far too long for this load, so the values swing, which makes each sign visible.
    //   step 1: v = 0 (no damping at rest): v1 = 0 + 4 / 2 * 0.5 = 1.0
    //   step 2: F = 4 - 8 = -4, v > 0: damped -4 - 0.7 * 4 = -6.8, v2 = 1 - 6.8 / 2 * 0.5 = -0.7
    //   step 3: F = 4 + 5.6 = 9.6, v < 0: damped 9.6 + 6.72 = 16.32, v3 = -0.7 + 4.08 = 3.38
    const mhbs::boundary::damped_servo servo{0.7};
    double v = 0;
    const double expected[] = {1.0, -0.7, 3.38};
    for (double e : expected) {
        v = servo.next_velocity(v, 4.0 - 8.0 * v, 2.0, 0.5);
        CHECK(v == Approx(e).epsilon(1e-12));
    }
    // A servo under a constant load with alpha = 0 is a free body: v = F t / m after n steps.
    const mhbs::boundary::damped_servo free_body{0.0};
    double w = 0;
    for (int k = 0; k < 10; ++k) w = free_body.next_velocity(w, 3.0, 1.5, 0.1);
    CHECK(w == Approx(3.0 * 1.0 / 1.5).epsilon(1e-12));  // 10 steps of 0.1 s
    // alpha outside [0, 1) is refused with the setting's name.
    CHECK_THROWS_WITH(mhbs::boundary::damped_servo{1.0}.validate("walls.damping"),
                      Catch::Contains("walls.damping"));
}
