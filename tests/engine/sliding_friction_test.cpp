// A disc sliding under gravity on a fixed floor decelerates at mu g (spec section 2, Eq. 4b).
//
// Walls are frictionless by spec (section 7), so the floor is a disc: R = 1000 m, its top at y = 0.
// Over the < 1 cm the slider travels the floor's slope stays below 1e-5 rad, so gravity's
// tangential component is below 0.005 % of mu g (with R = 10 m it was measurable: -0.2 %). The floor is held in place kinematically: after
// every step its position and velocity are restored. (Pinning by inv_m = inv_inertia = 0 does not
// work with gravity: the integrator forms m g = inf * g and then inf * 0 = NaN. See the report.)
//
// Hand solution (slider mass m, I = m r^2 / 2, normal load m g, u_n = m g / kn at rest):
//   sliding:  dv/dt = -mu g,  dw/dt = -mu m g r / I = -2 mu g / r (clockwise: rolls to the right);
//   the slip v + w r falls at 3 mu g and vanishes at t* = v0 / (3 mu g); then it rolls at
//   v = 2 v0 / 3 with w = -v / r (no rolling resistance in frictional_law).
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

#include "engine/engine_support.hpp"
#include "mhbs/core/core.hpp"
#include "mhbs/scene/scene.hpp"

namespace {

using slide_scene = mhbs::simulation<mhbs::scene_config<double, mhbs::contact::frictional_law,
                                                        mhbs::integrate::undamped_leapfrog,
                                                        mhbs::neighbour::brute_force, mhbs::boundary::rigid_walls>>;

}  // namespace

TEST_CASE("disc sliding on a fixed floor decelerates at mu g, then rolls at 2/3 v0", "[engine][friction]") {
    const double mu = GENERATE(0.3, 0.5);
    const double g = 9.81, r = 3e-3, R = 1000.0, v0 = 0.3, kn = 6e8;
    const double m = engine_test::disc_mass(r);
    const double un_eq = m * g / kn;  // 1.2e-9 m: static overlap under the disc's weight

    mhbs::packing discs;
    discs.add(0.0, -R, R);          // 0: floor
    discs.add(0.0, r - un_eq, r);   // 1: slider, at its equilibrium overlap
    slide_scene::settings s;
    s.contact.particle.mu = mu;
    s.integration.gravity_y = -g;
    slide_scene sim(s, {}, discs);
    auto& p = sim.particles();
    p.vx[1] = v0;

    const double t_star = v0 / (3 * mu * g);
    std::vector<double> t, vx, w;
    double worst_cap_error = 0;
    while (sim.time() < 1.5 * t_star) {
        sim.step();
        p.x[0] = 0;
        p.y[0] = -R;
        p.vx[0] = p.vy[0] = p.w[0] = 0;
        // Velocities after a step belong to the half step t - dt/2; an offset does not change a slope.
        if (sim.time() > 0.1 * t_star && sim.time() < 0.9 * t_star) {
            t.push_back(sim.time());
            vx.push_back(p.vx[1]);
            w.push_back(p.w[1]);
        }
        // Sliding phase: the shear force sits on the Coulomb cap.
        if (sim.time() < 0.9 * t_star) {
            const double fn = sim.contacts().fn[0], fs = sim.contacts().fs[0];
            worst_cap_error = std::max(worst_cap_error, std::abs(std::abs(fs) - mu * fn) / (mu * fn));
        }
    }
    REQUIRE(t.size() > 500);
    CHECK(worst_cap_error < 1e-12);
    const double decel = -engine_test::slope(t, vx);
    const double spin_rate = -engine_test::slope(t, w);
    INFO("mu = " << mu << ": measured deceleration " << decel << " m/s^2, mu g = " << mu * g);
    CHECK(decel == Approx(mu * g).epsilon(2e-4));  // measured 2e-5 (mu 0.3), 1.2e-5 (mu 0.5)
    CHECK(spin_rate == Approx(2 * mu * g / r).epsilon(2e-4));
    // Rolling after t*: v = 2 v0 / 3 and the contact point at rest, w r = -v.
    CHECK(p.vx[1] == Approx(2 * v0 / 3).epsilon(2e-3));
    CHECK(p.w[1] * r == Approx(-p.vx[1]).epsilon(2e-3));
    CHECK(std::abs(sim.contacts().fs[0]) < mu * sim.contacts().fn[0]);
}
