// The flexible membrane's chains (spec section 7): non-neighbouring chain discs repel, so a chain
// shortened by axial strain cannot fold through itself into a loop.
#include <catch2/catch.hpp>

#include <cmath>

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
