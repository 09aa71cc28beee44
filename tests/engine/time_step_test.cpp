// The time-step guard (spec section 6; core/time_step.hpp):
//   dt_crit = min over particles of min( sqrt(m / K_t), sqrt(I / K_r) ),
//   K_t = max(K_x, K_y) per translational degree of freedom, K_r = sum (ks r_p^2 + km).
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <string>

#include "engine/engine_support.hpp"
#include "mhbs/core/core.hpp"
#include "mhbs/scene/scene.hpp"

namespace {

template <class Law>
using guard_scene = mhbs::simulation<mhbs::scene_config<double, Law, mhbs::integrate::damped_leapfrog,
                                                        mhbs::neighbour::linked_cells_with_skin, mhbs::boundary::rigid_walls>>;

/// A 6 mm disc (index 0) held by four equal discs at 0, 90, 180, 270 degrees, overlap 1e-5 m.
mhbs::packing cross_of_five(double r) {
    const double d = 2 * r - 1e-5;
    mhbs::packing p;
    p.add(0, 0, r);
    p.add(d, 0, r);
    p.add(0, d, r);
    p.add(-d, 0, r);
    p.add(0, -d, r);
    return p;
}

}  // namespace

TEST_CASE("dt_crit of a 6 mm disc held by four contacts matches the hand bound", "[engine][time_step]") {
    // r = 3e-3, rho = 2600: m = rho pi r^2 = 0.0735133 kg, I = m r^2 / 2 = 3.30810e-7 kg m^2.
    // Translation (per degree of freedom, two contacts along it, two across):
    //   K_x = 2 kn + 2 ks = 2e9 N/m,  sqrt(m / K_x) = 6.0627e-6 s.
    // Rotation, rolling_law: km = kn (beta r)^2 / 12 = 6e8 (1.5e-3)^2 / 12 = 112.5 N m/rad,
    //   K_r = 4 (ks r^2 + km) = 4 (3600 + 112.5) = 14850 N m/rad,  sqrt(I / K_r) = 4.7198e-6 s.
    // Rotation, frictional_law: K_r = 4 ks r^2 = 14400, sqrt(I / K_r) = 4.7930e-6 s (spec: ~4.8e-6).
    // The outer discs have one contact each (K_r = 3712.5): they allow 9.44e-6 s. So disc 0 in
    // rotation sets the bound.
    const double r = 3e-3, kn = 6e8, ks = 4e8, beta = 0.5;
    const double m = engine_test::disc_mass(r), I = engine_test::disc_inertia(r);
    const double km = kn * (beta * r) * (beta * r) / 12;
    const auto discs = cross_of_five(r);
    {
        guard_scene<mhbs::contact::rolling_law> sim({}, {}, discs);
        const auto& c = sim.critical();
        const double kr = 4 * (ks * r * r + km);
        INFO(c.describe());
        CHECK(c.particle == 0);
        CHECK(c.rotational);
        CHECK(c.stiffness == Approx(kr).epsilon(1e-9));
        CHECK(c.dt == Approx(std::sqrt(I / kr)).epsilon(1e-9));
        CHECK(c.dt == Approx(4.7198e-6).epsilon(1e-4));
        CHECK(std::sqrt(m / (2 * kn + 2 * ks)) > c.dt);  // translation is not the limit
        CHECK(sim.dt() == Approx(0.8 * c.dt).epsilon(1e-12));  // automatic: safety 0.8
    }
    {
        guard_scene<mhbs::contact::frictional_law> sim({}, {}, discs);
        const auto& c = sim.critical();
        CHECK(c.particle == 0);
        CHECK(c.rotational);
        CHECK(c.dt == Approx(std::sqrt(I / (4 * ks * r * r))).epsilon(1e-9));
        CHECK(c.dt == Approx(4.7930e-6).epsilon(1e-4));
    }
    {
        // Frictionless translation limit: with ks tiny the translational bound of disc 0,
        // sqrt(m / (2 kn)) = 7.8261e-6 s, is below its rotational one and is reported.
        guard_scene<mhbs::contact::frictional_law>::settings s;
        s.contact.particle.ks = 1.0;
        guard_scene<mhbs::contact::frictional_law> sim(s, {}, discs);
        const auto& c = sim.critical();
        CHECK(!c.rotational);
        CHECK(c.particle == 0);
        CHECK(c.stiffness == Approx(2 * kn + 2).epsilon(1e-12));
        CHECK(c.dt == Approx(std::sqrt(m / (2 * kn + 2))).epsilon(1e-9));
    }
}

TEST_CASE("a dense packing of spec discs refuses dt = 1e-5 s and runs 10,000 steps at the automatic dt",
          "[engine][time_step]") {
    // Spec discs: diameters 6.0 - 8.9 mm.
    const auto discs = engine_test::random_packing(300, 3e-3, 4.45e-3, 2718);
    const double margin = 5e-3;
    const auto walls = mhbs::boundary::rigid_walls::box(-margin, -margin, discs.box_x1 + margin, discs.box_y1 + margin);
    using scene = guard_scene<mhbs::contact::rolling_law>;
    scene::settings fixed;
    fixed.time_step.mode = mhbs::time_step_mode::fixed;
    fixed.time_step.dt = 1e-5;  // the source paper's step
    try {
        scene bad(fixed, walls, discs);
        FAIL("a fixed dt of 1e-5 s was accepted");
    } catch (const mhbs::invalid_parameter& e) {
        CHECK(e.name() == "time_step.dt");
        CHECK(std::string(e.what()).find("time_step.dt") != std::string::npos);
        CHECK(std::string(e.what()).find("dt_crit") != std::string::npos);
        CHECK(e.value() == 1e-5);
    }

    scene sim({}, walls, discs);  // automatic dt, local damping 0.7
    const double dt_crit = sim.critical().dt;
    INFO("dense packing: dt_crit = " << dt_crit << " s, dt = " << sim.dt() << " s");
    CHECK(dt_crit < 1e-5);
    CHECK(dt_crit > 2e-6);
    // Energy bound: the run starts at rest with elastic energy only in the overlaps; local damping
    // and friction only dissipate, so the kinetic energy can never exceed that initial energy.
    const double e0 = engine_test::normal_elastic_energy(sim, sim.parameters().contact.particle.kn);
    REQUIRE(e0 > 0);
    double ke_max = 0;
    REQUIRE_NOTHROW([&] {
        for (int k = 0; k < 10000; ++k) {
            sim.step();
            ke_max = std::max(ke_max, sim.kinetic_energy());
        }
    }());
    INFO("initial elastic energy " << e0 << " J, peak kinetic " << ke_max << " J, final " << sim.kinetic_energy());
    CHECK(ke_max < e0);
    CHECK(sim.kinetic_energy() < 5e-2 * ke_max);  // measured 1.5 %: the packing is settling
    CHECK(sim.dt() <= 0.8 * sim.critical().dt * (1 + 1e-12));
}
