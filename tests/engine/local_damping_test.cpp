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
#include "mhbs/mhbs.hpp"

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
