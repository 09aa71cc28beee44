// The flexible membrane's chains (spec section 7): non-neighbouring chain discs repel, so a chain
// shortened by axial strain cannot fold through itself into a loop.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

#include "mhbs/boundary/flexible_membrane.hpp"
#include "mhbs/core/particle_store.hpp"

TEST_CASE("non-neighbouring discs of a membrane chain repel, neighbours do not", "[protocol][membrane]") {
    mhbs::boundary::membrane_settings s;
    s.confining = 0;  // isolate the chain's own forces
    mhbs::boundary::flexible_membrane m(s, 0.0, 0.0, 0.1, 0.2);
    mhbs::particle_store<double> p;
    p.add(0.05, 0.1, 3e-3, 2600);  // one specimen disc, far from both chains
    const double rc = s.disc_radius;
    auto& left = m.chains()[0];
    // Fold disc 10 of the left chain back next to disc 2: 1.5 rc apart, overlap 0.5 rc. Disc 2's
    // neighbours 1 and 3 stay at rest length (slack springs) and are 2.5 rc from disc 10.
    left.x[10] = left.x[2] + 1.5 * rc;
    left.y[10] = left.y[2];
    m.rebuild(p, 1e-3);
    m.apply(p);
    // Disc 2 feels only the repulsion of disc 10: k (2 rc - d) = 6e8 N/m x 1.5e-3 m = 9e5 N, to -x.
    CHECK(left.fx[2] == Approx(-s.contact_stiffness * 0.5 * rc).epsilon(1e-12));
    CHECK(std::abs(left.fy[2]) < 1e-6);
    // Neighbours that overlap (a chain under compression) get no contact force: disc 3 is moved
    // onto disc 4 (0.5 rc apart); the slack spring 3-4 gives nothing, the stretched 2-3 pulls down.
    auto fresh = mhbs::boundary::flexible_membrane(s, 0.0, 0.0, 0.1, 0.2);
    auto& c = fresh.chains()[0];
    const double y4 = c.y[4];
    c.y[3] = y4 - 0.5 * rc;
    fresh.rebuild(p, 1e-3);
    fresh.apply(p);
    // Disc 4: the 3-4 spring is compressed (no force), 4-5 at rest: no force at all.
    CHECK(std::abs(c.fx[4]) < 1e-9);
    CHECK(std::abs(c.fy[4]) < 1e-9);
}

TEST_CASE("a membrane under a known pressure: forces and the first step by hand", "[protocol][membrane]") {
    // Box 0.1 x 0.2 m, chain discs of radius 2.5 mm: n = ceil(0.2 / 0.005) + 1 = 41 discs per side,
    // 5 mm apart. sigma_3 = 1 MPa acts on each disc over half the chord to its neighbours:
    // interior discs 1e6 x 0.01 / 2 = 5000 N, end discs 1e6 x 0.005 / 2 = 2500 N, inward (+x on the
    // left chain, -x on the right); per side 1e6 x 0.2 = 2e5 N. The springs are at rest length.
    mhbs::boundary::membrane_settings s;
    s.confining = 1e6;
    s.disc_radius = 2.5e-3;
    s.density = 2600;
    s.density_scaling = 1;
    mhbs::boundary::flexible_membrane m(s, 0.0, 0.0, 0.1, 0.2);
    mhbs::particle_store<double> p;
    p.add(0.05, 0.1, 3e-3, 2600);  // one specimen disc, far from both chains
    m.rebuild(p, 1e-3);
    m.apply(p);
    const auto& left = m.chains()[0];
    const auto& right = m.chains()[1];
    REQUIRE(left.x.size() == 41);
    CHECK(left.fx[20] == Approx(5000.0).epsilon(1e-12));
    CHECK(right.fx[20] == Approx(-5000.0).epsilon(1e-12));
    CHECK(left.fx[0] == Approx(2500.0).epsilon(1e-12));
    CHECK(std::abs(left.fy[20]) < 1e-9);
    CHECK(m.confining_force(0) == Approx(2e5).epsilon(1e-12));
    // One step of dt from rest: local damping is zero at v = 0, so v = F dt / m with
    // m = 2600 pi 2.5e-3^2 = 0.0510509 kg: 5000 x 1e-7 / 0.0510509 = 9.7942e-3 m/s, x moves by v dt.
    const double mass = 2600 * std::numbers::pi * 2.5e-3 * 2.5e-3, dt = 1e-7;
    const double x0 = left.x[20];
    m.advance(p, dt);
    CHECK(left.vx[20] == Approx(5000.0 * dt / mass).epsilon(1e-12));
    CHECK(left.vx[20] == Approx(9.7942e-3).epsilon(1e-4));
    CHECK(left.x[20] - x0 == Approx(5000.0 * dt / mass * dt).epsilon(1e-9));
    CHECK(right.vx[20] == Approx(-5000.0 * dt / mass).epsilon(1e-12));
}
