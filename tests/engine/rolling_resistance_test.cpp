// Rolling resistance (spec section 2, Eq. 4c; Jiang, Yu & Harris 2005): the contact moment grows
// linearly with the relative rotation at km = kn (beta r)^2 / 12 and caps at Fn beta r / 6.
//
// Two discs of different radii (r_i = 3 mm, r_j = 4 mm) held at a fixed overlap u_n = 1e-5 m:
// after every step positions are restored and the spins are set by hand (kinematic drive), so
// each step sees exactly the relative rotation we prescribe. They roll on each other without slip,
// w_i r_i + w_j r_j = 0, so du_s = 0 and only the moment acts.
//   common radius  r = 2 r_i r_j / (r_i + r_j) = 3.4286e-3 m
//   km = kn (beta r)^2 / 12 = 6e8 (0.5 r)^2 / 12 = 146.94 N m/rad
//   Fn = kn u_n = 6000 N,  cap = Fn beta r / 6 = 1.7143 N m
//   dtheta per step = (w_i - w_j) dt = w_i (1 + r_i / r_j) dt
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

#include "mhbs/core/core.hpp"
#include "mhbs/scene/scene.hpp"

namespace {

using rolling_pair_scene = mhbs::simulation<mhbs::scene_config<double, mhbs::contact::rolling_law,
                                                               mhbs::integrate::undamped_leapfrog,
                                                               mhbs::neighbour::brute_force, mhbs::boundary::rigid_walls>>;

}  // namespace

TEST_CASE("rolling moment: linear at km, capped at Fn beta r / 6, elastic unloading", "[engine][rolling]") {
    const double ri = 3e-3, rj = 4e-3, un = 1e-5, kn = 6e8, beta = 0.5;
    const double r = 2 * ri * rj / (ri + rj);
    const double km = kn * (beta * r) * (beta * r) / 12;
    const double fn = kn * un;
    const double cap = fn * beta * r / 6;
    mhbs::packing discs;
    discs.add(0.0, 0.0, ri);
    discs.add(ri + rj - un, 0.0, rj);
    rolling_pair_scene::settings s;
    s.time_step.mode = mhbs::time_step_mode::fixed;
    s.time_step.dt = 1e-6;
    rolling_pair_scene sim(s, {}, discs);
    auto& p = sim.particles();
    const double dt = sim.dt();

    auto drive = [&](double wi) {
        p.x[0] = 0;
        p.y[0] = 0;
        p.x[1] = ri + rj - un;
        p.y[1] = 0;
        p.vx[0] = p.vy[0] = p.vx[1] = p.vy[1] = 0;
        p.w[0] = wi;
        p.w[1] = -wi * ri / rj;
        sim.step();
        REQUIRE(sim.contacts().size() == 1);
        return double(sim.contacts().m[0]);
    };

    const double wi = 10.0;
    const double dtheta = wi * (1 + ri / rj) * dt;  // 1.75e-5 rad per step
    const int steps_to_cap = int(cap / (km * dtheta));  // 666
    REQUIRE(steps_to_cap > 100);
    // Loading: M_k = -k km dtheta (it resists i's counter-clockwise excess), until the cap.
    double worst_linear = 0;
    for (int k = 1; k <= steps_to_cap; ++k) {
        const double m = drive(wi);
        worst_linear = std::max(worst_linear, std::abs(m - (-k * km * dtheta)) / (k * km * dtheta));
    }
    CHECK(worst_linear < 1e-9);
    CHECK(sim.contacts().fn[0] == Approx(fn).epsilon(1e-9));
    // The moment acts on i with the shear torque (zero here), and -M on j.
    CHECK(std::abs(sim.contacts().fs[0]) < 1e-9 * fn);
    CHECK(sim.contacts().torque_on_i(0, sim.particles().r[0]) == Approx(sim.contacts().m[0]).epsilon(1e-9));
    CHECK(sim.contacts().torque_on_j(0, sim.particles().r[1]) == Approx(-sim.contacts().m[0]).epsilon(1e-9));
    CHECK(sim.particles().torque[0] == Approx(sim.contacts().m[0]).epsilon(1e-9));
    // Beyond the cap: |M| stays at Fn beta r / 6.
    for (int k = 0; k < 200; ++k) drive(wi);
    CHECK(drive(wi) == Approx(-cap).epsilon(1e-9));
    // Reversal: elastic unloading at the same km, from -cap through zero to +cap.
    const double m1 = drive(-wi);
    CHECK(m1 == Approx(-cap + km * dtheta).epsilon(1e-9));
    for (int k = 0; k < 2 * steps_to_cap + 100; ++k) drive(-wi);
    CHECK(drive(-wi) == Approx(cap).epsilon(1e-9));
}

TEST_CASE("rolling moment: two discs spinning together feel none", "[engine][rolling]") {
    // dtheta = (w_i - w_j) dt = 0 for equal spins (spec section 1): a rigid co-rotation is not rolling.
    // (The shear spring does see it, du_s = -(w_i r_i + w_j r_j) dt, which is not under test here.)
    const double r = 3e-3, un = 1e-5;
    mhbs::packing discs;
    discs.add(0.0, 0.0, r);
    discs.add(2 * r - un, 0.0, r);
    rolling_pair_scene::settings s;
    s.contact.particle.mu = 0.0;  // keep the shear spring out of it
    s.time_step.mode = mhbs::time_step_mode::fixed;
    s.time_step.dt = 1e-6;
    rolling_pair_scene sim(s, {}, discs);
    auto& p = sim.particles();
    for (int k = 0; k < 100; ++k) {
        p.x[0] = 0;
        p.x[1] = 2 * r - un;
        p.y[0] = p.y[1] = 0;
        p.vx[0] = p.vy[0] = p.vx[1] = p.vy[1] = 0;
        p.w[0] = p.w[1] = 50.0;
        sim.step();
    }
    CHECK(sim.contacts().m[0] == 0.0);
}
