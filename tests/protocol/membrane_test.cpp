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

TEST_CASE("a chain disc pushed past a platen line is held by the platen, and the platen feels it",
          "[protocol][membrane]") {
    // Found on two 1,500-disc runs at 1 MPa: a chain crowded by 13.6 % axial strain sagged below the
    // bottom platen and the specimen left through the corner. Box 0.1 x 0.2 m, no pressure, so only
    // the chain-platen contact acts: disc 1 of the left chain (interior) moved 0.4 mm below the
    // bottom line gets k d = 6e8 N/m x 4e-4 m = 2.4e5 N upward, and the bottom platen reads the same
    // 2.4e5 N more compression. Disc 33 of the right chain (interior, one below the top end) moved
    // 0.1 mm above the top line gets 6e4 N downward, and the top platen reads 6e4 N.
    mhbs::boundary::membrane_settings s;
    s.confining = 0;
    mhbs::boundary::flexible_membrane m(s, 0.0, 0.0, 0.1, 0.2);
    mhbs::particle_store<double> p;
    p.add(0.05, 0.1, 3e-3, 2600);  // one specimen disc, far from both chains
    m.rebuild(p, 1e-3);
    m.apply(p);
    const double bottom_at_rest = m.bottom_load(), top_at_rest = m.top_load();
    CHECK(std::abs(bottom_at_rest) < 1e-9);
    auto& left = m.chains()[0];
    auto& right = m.chains()[1];
    const std::size_t n = right.x.size();
    REQUIRE(n == 35);  // ceil(0.2 / 0.006) + 1
    left.y[1] = -4e-4;
    right.y[n - 2] = 0.2 + 1e-4;
    m.rebuild(p, 1e-3);
    m.apply(p);
    // The chain's own springs (6e6 N/m, tension only, rest length l = 0.2 / 34 = 5.88235 mm): the
    // link to the end disc is now shorter than l (slack); the link to the other neighbour, 2 l away
    // at rest, is now 2 l + 0.4 mm (resp. 0.1 mm) long, stretched by l + 0.4 mm: 6e6 x 6.28235e-3 =
    // 37694.1 N pulling disc 1 up, and 6e6 x 5.98235e-3 = 35894.1 N pulling disc 33 down. They are
    // internal to the chain, so the platens read the contact alone.
    const double l = 0.2 / 34;
    CHECK(left.fy[1] == Approx(2.4e5 + 6e6 * (l + 4e-4)).epsilon(1e-9));
    CHECK(left.fy[1] == Approx(277694.1).epsilon(1e-6));
    CHECK(right.fy[n - 2] == Approx(-6e4 - 6e6 * (l + 1e-4)).epsilon(1e-9));
    CHECK(m.bottom_load() - bottom_at_rest == Approx(2.4e5).epsilon(1e-9));
    CHECK(m.top_load() - top_at_rest == Approx(6e4).epsilon(1e-9));
    // Disc 2, inside the platens, feels only the stretched spring to disc 1, downward.
    CHECK(left.fy[2] == Approx(-6e6 * (l + 4e-4)).epsilon(1e-9));
}

TEST_CASE("the specimen area of a membrane: straight sides by hand, a kink adds only its triangle", "[protocol][membrane]") {
    mhbs::boundary::membrane_settings s;
    mhbs::boundary::flexible_membrane m(s, 0.0, 0.0, 0.1, 0.2);
    auto& left = m.chains()[0];
    const auto& right = m.chains()[1];
    const double rc = s.disc_radius;
    // Straight chains: the rectangle between the discs' inner edges, (x_R - x_L - 2 rc) times the
    // height between the end discs' centres.
    const double width = right.x[0] - left.x[0] - 2 * rc, height = left.y.back() - left.y.front();
    CHECK(m.specimen_area() == Approx(width * height).epsilon(1e-12));
    // Disc 10 of the left chain pushed out by d (a bulge): the centres' polygon gains two
    // triangles of base d, d (y11 - y9) / 2, and the chain grows by 2 (sqrt(s^2 + d^2) - s) for a
    // spacing s, which takes rc times that off the strip.
    const double d = 3e-3, spacing = left.y[10] - left.y[9];
    const double gain = d * (left.y[11] - left.y[9]) / 2 - rc * 2 * (std::hypot(spacing, d) - spacing);
    left.x[10] -= d;
    CHECK(m.specimen_area() == Approx(width * height + gain).epsilon(1e-12));
    // Folded back onto disc 9 (a kink, whose own normal points anywhere): the centres' polygon
    // runs 9, 9, 11 and is straight again, and the chain is as long as before, so the area is the
    // straight chain's.
    left.x[10] = left.x[9];
    left.y[10] = left.y[9];
    CHECK(m.specimen_area() == Approx(width * height).epsilon(1e-12));
}
