// Two-disc collisions, undamped, frictional law (spec sections 1, 2, 6).
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

#include "mhbs/core/core.hpp"
#include "mhbs/scene/scene.hpp"

namespace {

using collision_scene = mhbs::simulation<mhbs::scene_config<double, mhbs::contact::frictional_law,
                                                            mhbs::integrate::undamped_leapfrog,
                                                            mhbs::neighbour::brute_force, mhbs::boundary::rigid_walls>>;

}  // namespace

TEST_CASE("head-on collision: contact duration and energy", "[engine][collision]") {
    // Two equal discs r = 3 mm, rho = 2600: m = rho pi r^2 = 0.073513 kg, m_eff = m/2.
    // Linear spring kn: the contact is half a period of the relative oscillator,
    // t_c = pi sqrt(m_eff / kn) = pi sqrt(0.0367566 / 6e8) = 2.4589e-5 s.
    // Without friction torque (head-on, no tangential motion), kinetic energy is conserved.
    const double r = 3e-3, rho = 2600, kn = 6e8;
    mhbs::packing discs;
    discs.add(0.0, 0.0, r);
    discs.add(2 * r + 1e-4, 0.0, r);
    collision_scene::settings s;
    s.contact.particle.kn = kn;
    s.density = rho;
    // First find dt_crit, then run at 0.05 dt_crit.
    collision_scene probe(s, {}, discs);
    const double dt_crit = probe.critical().dt;
    s.time_step.mode = mhbs::time_step_mode::fixed;
    s.time_step.dt = 0.05 * dt_crit;
    collision_scene sim(s, {}, discs);
    sim.particles().vx[0] = 1.0;
    sim.particles().vx[1] = -1.0;
    const double e0 = sim.kinetic_energy();
    bool touching = false;
    double t_start = 0, t_end = 0;
    for (int k = 0; k < 200000 && (t_end == 0); ++k) {
        sim.step();
        const bool now = sim.contacts().size() > 0 && sim.contacts().fn[0] > 0;
        if (now && !touching) t_start = sim.time() - sim.dt();
        if (!now && touching) t_end = sim.time() - sim.dt();
        touching = now;
    }
    const double m = rho * std::numbers::pi * r * r;
    const double expected = std::numbers::pi * std::sqrt(0.5 * m / kn);
    REQUIRE(t_end > 0);
    CHECK(std::abs((t_end - t_start) - expected) / expected < 0.01);
    // Central differences are exact for the linear spring itself, but the contact starts and ends
    // between steps (a kink in the force history), which costs an O(dt)-sized, phase-dependent energy
    // error: measured 7.6e-5 here at 0.05 dt_crit and 1.2e-5 at 0.0125 dt_crit.
    CHECK(std::abs(sim.kinetic_energy() - e0) / e0 < 5e-4);
    CHECK(sim.particles().vx[0] == Approx(-1.0).epsilon(5e-4));
}
