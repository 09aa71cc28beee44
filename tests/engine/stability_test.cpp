// Stability at the extremes of the time step (spec section 6).
//
// The packing: a periodic hexagonal lattice of 16 x 16 discs (r0 = 3.5 mm) compressed so every
// nearest pair overlaps by ~2 % of r0, made disordered by +-0.2 % radii and +-0.1 % position
// jitter. Every disc keeps its six contacts for the whole run (checked), so the undamped,
// frictionless (mu = 0) system is a smooth Hamiltonian one with a fixed contact set, and no
// contact ever opens or closes (those events cost an O(dt) energy error each).
//
// Energy measured at whole steps. Leapfrog keeps velocities at half steps, and for a linear
// system it exactly conserves
//   E = sum 1/2 m v(n - 1/2) . v(n + 1/2) + sum 1/2 kn u_n(n)^2,
// the kinetic energy formed with the two half-step velocities around step n (it differs from
// 1/2 m v(n)^2 by O(dt^2)). Geometry (the normals turn as discs move) makes the system weakly
// nonlinear, so E still oscillates a little; the symplectic integrator keeps it bounded.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "mhbs/core/core.hpp"
#include "mhbs/scene/scene.hpp"

namespace {

using quiet_scene = mhbs::simulation<mhbs::scene_config<double, mhbs::contact::frictional_law,
                                                        mhbs::integrate::undamped_leapfrog,
                                                        mhbs::neighbour::linked_cells_with_skin, mhbs::boundary::periodic_box>>;

struct lattice {
    mhbs::packing discs;
    double lx, ly;
};

lattice quiet_lattice() {
    const int nx = 16, ny = 16;
    const double r0 = 3.5e-3, a = 2 * r0 * (1 - 0.01);
    std::mt19937_64 rng(11);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    lattice l;
    l.lx = nx * a;
    l.ly = ny * a * std::sqrt(3.0) / 2;
    for (int j = 0; j < ny; ++j)
        for (int i = 0; i < nx; ++i)
            l.discs.add((i + 0.5 * (j % 2)) * a + 1e-3 * r0 * u(rng), j * a * std::sqrt(3.0) / 2 + 1e-3 * r0 * u(rng),
                        r0 * (1 + 2e-3 * u(rng)));
    return l;
}

quiet_scene::settings quiet_settings() {
    quiet_scene::settings s;
    s.contact.particle.mu = 0.0;  // frictionless: shear force always 0
    return s;
}

}  // namespace

TEST_CASE("undamped frictionless packing at 0.8 dt_crit conserves energy over 1e5 steps", "[engine][stability]") {
    const auto l = quiet_lattice();
    const mhbs::boundary::periodic_box box(0, 0, l.lx, l.ly);
    quiet_scene sim(quiet_settings(), box, l.discs);  // automatic: dt = 0.8 dt_crit
    REQUIRE(sim.dt() == Approx(0.8 * sim.critical().dt).epsilon(1e-12));
    const double kn = sim.parameters().contact.particle.kn;
    auto& p = sim.particles();
    const std::size_t n = p.size();
    std::vector<double> vx(n), vy(n);

    std::size_t touching0 = 0;
    double e0 = 0, e_min = 1e300, e_max = -1e300, ke_max = 0, mean_first = 0, mean_last = 0;
    double naive_dev = 0;  // same, with 1/2 m ((v- + v+)/2)^2 as the kinetic energy
    const int steps = 100000, window = 10000;
    bool contacts_constant = true;
    for (int k = 0; k < steps; ++k) {
        for (std::size_t q = 0; q < n; ++q) {
            vx[q] = p.vx[q];
            vy[q] = p.vy[q];
        }
        sim.step();
        double ke = 0, ke_naive = 0, pe = 0;
        for (std::size_t q = 0; q < n; ++q) {
            const double m = p.mass(q);
            ke += 0.5 * m * (vx[q] * p.vx[q] + vy[q] * p.vy[q]);
            const double ax = 0.5 * (vx[q] + p.vx[q]), ay = 0.5 * (vy[q] + p.vy[q]);
            ke_naive += 0.5 * m * (ax * ax + ay * ay);
        }
        std::size_t touching = 0;
        const auto& c = sim.contacts();
        for (std::size_t q = 0; q < c.size(); ++q) {
            pe += 0.5 * double(c.fn[q]) * c.fn[q] / kn;  // forces of this step come from x(n)
            touching += c.fn[q] > 0;
        }
        if (k == 0) {
            touching0 = touching;
            e0 = ke + pe;
        }
        contacts_constant = contacts_constant && touching == touching0;
        const double e = ke + pe;
        e_min = std::min(e_min, e);
        e_max = std::max(e_max, e);
        ke_max = std::max(ke_max, ke);
        naive_dev = std::max(naive_dev, std::abs(ke_naive + pe - e0));
        if (k < window) mean_first += e / window;
        if (k >= steps - window) mean_last += e / window;
    }
    const double drift = std::abs(mean_last - mean_first) / e0;
    const double spread = (e_max - e_min) / e0;
    INFO("E0 = " << e0 << " J, peak kinetic " << ke_max << " J; spread (max-min)/E0 = " << spread
                 << ", drift of the 1e4-step mean / E0 = " << drift << ", naive kinetic energy deviation / E0 = "
                 << naive_dev / e0 << ", relative to peak kinetic: spread " << (e_max - e_min) / ke_max
                 << ", drift " << std::abs(mean_last - mean_first) / ke_max);
    CHECK(touching0 == 3 * n);  // six contacts a disc
    CHECK(contacts_constant);
    CHECK(ke_max > 1e-3 * e0);  // the packing really moves
    // Measured (seeded, deterministic): spread 2.2e-7 and drift 5.6e-8 of E0 = 1131 J. E0 is mostly
    // the lattice's prestress; relative to the energy that moves (peak kinetic, 3.55 J) the same
    // numbers are 7e-5 and 1.8e-5, and they come from the weak geometric nonlinearity, not from a
    // secular drift. With 1/2 m v(n)^2 (averaged half-step velocities) the deviation is 2.5e-4 of E0,
    // the O(dt^2) difference between that and the leapfrog invariant.
    CHECK(spread < 1e-6);
    CHECK(drift < 1e-6);
    CHECK((e_max - e_min) / ke_max < 5e-4);
    CHECK(std::abs(mean_last - mean_first) / ke_max < 1e-4);
}

TEST_CASE("at 2.5 dt_crit (fixed_unguarded) the watchdog stops the run with a step number", "[engine][stability]") {
    const auto l = quiet_lattice();
    const mhbs::boundary::periodic_box box(0, 0, l.lx, l.ly);
    auto s = quiet_settings();
    const double dt_crit = quiet_scene(s, box, l.discs).critical().dt;
    s.time_step.mode = mhbs::time_step_mode::fixed_unguarded;
    s.time_step.dt = 2.5 * dt_crit;
    quiet_scene sim(s, box, l.discs);  // accepted: unguarded is never checked
    bool thrown = false;
    try {
        sim.run(100000);
    } catch (const mhbs::simulation_error& e) {
        thrown = true;
        INFO(e.what());
        CHECK(e.step() > 0);
        CHECK(e.step() == sim.step_count());
        CHECK(std::string(e.what()).find("step") != std::string::npos);
        CHECK(std::string(e.what()).find("step " + std::to_string(e.step())) != std::string::npos);
    }
    CHECK(thrown);
    // The same dt in guarded fixed mode is refused up front.
    s.time_step.mode = mhbs::time_step_mode::fixed;
    CHECK_THROWS_AS(quiet_scene(s, box, l.discs), mhbs::invalid_parameter);
}
