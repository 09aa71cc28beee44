// A small bonded cluster run twice, and with 1 and 2 threads, gives the same bond event log and the
// same final state, bit for bit (spec section 4 log; style: results independent of thread count).
#include <array>
#include <cstdint>
#include <vector>

#include <catch2/catch.hpp>

#include "mhbs/core/core.hpp"
#include "mhbs/scene/scene.hpp"

namespace {

using hb = mhbs::contact::hydrate_bond;
using scene = mhbs::mh_bonded_scene<double>;  // damped leapfrog, Verlet list, rigid walls

struct run_result {
    std::vector<mhbs::contact::bond_event> events;
    std::array<std::int64_t, 5> broken{};
    std::size_t formed = 0, intact = 0;
    std::uint64_t hash = 0;
};

/// An n x n hexagonal cluster, spacing 7.2 mm, radii 3.5 mm +- 0.1 mm (fixed LCG): every neighbour
/// gap is in [0, 0.4] mm < l_cr, so every neighbour pair bonds. The discs are then thrown about
/// with velocities up to 3 m/s inside a box, breaking bonds in several modes.
run_result run_cluster(int n, int steps, int threads) {
    std::uint64_t seed = 12345;
    auto uniform = [&seed] {
        seed = seed * 6364136223846793005ull + 1442695040888963407ull;
        return double(seed >> 11) * (1.0 / 9007199254740992.0);
    };
    mhbs::packing d;
    const double a = 7.2e-3;
    for (int row = 0; row < n; ++row)
        for (int col = 0; col < n; ++col)
            d.add(0.05 + a * (col + 0.5 * (row % 2)), 0.05 + a * 0.8660254037844386 * row,
                  3.5e-3 + 0.1e-3 * (2 * uniform() - 1));
    scene::settings s;
    s.contact.bond = hb::parameters::from(mhbs::hydrate_properties<mhbs::signed_phase>(274, 10e6));
    s.threads = threads;
    s.parallel_min_items = 0;  // every loop on the team, so two threads really share the work
    scene sim(s, mhbs::boundary::rigid_walls::box(0.0, 0.0, 0.1 + a * n, 0.1 + a * n), d);
    sim.form_bonds();
    auto& p = sim.particles();
    for (std::size_t k = 0; k < p.size(); ++k) {
        p.vx[k] = 3.0 * (2 * uniform() - 1);
        p.vy[k] = 3.0 * (2 * uniform() - 1);
        p.w[k] = 300.0 * (2 * uniform() - 1);
    }
    for (int k = 0; k < steps; ++k) {
        sim.set_bond_tag(1e-4 * k);
        sim.step();
    }
    run_result r;
    r.events = sim.bonds().events;
    r.broken = sim.bonds().broken;
    r.formed = sim.bonds().formed;
    r.intact = sim.intact_bonds();
    r.hash = mhbs::state_hash(sim.particles());
    return r;
}

void require_same(const run_result& a, const run_result& b) {
    REQUIRE(a.formed == b.formed);
    REQUIRE(a.intact == b.intact);
    REQUIRE(a.broken == b.broken);
    REQUIRE(a.events.size() == b.events.size());
    for (std::size_t k = 0; k < a.events.size(); ++k) {
        CAPTURE(k);
        REQUIRE(a.events[k].i == b.events[k].i);
        REQUIRE(a.events[k].j == b.events[k].j);
        REQUIRE(a.events[k].mode == b.events[k].mode);
        REQUIRE(a.events[k].step == b.events[k].step);
        REQUIRE(a.events[k].time == b.events[k].time);
        REQUIRE(a.events[k].tag == b.events[k].tag);
    }
    REQUIRE(a.hash == b.hash);
}

}  // namespace

TEST_CASE("a bonded cluster gives identical bond event logs run after run", "[bond][determinism]") {
    const auto first = run_cluster(6, 3000, 1);
    // 6 x 6 hexagonal cluster: 5 * 6 row bonds + 5 * 11 bonds between rows = 85 bonds.
    CHECK(first.formed == 85);
    REQUIRE(first.events.size() >= 5);
    CHECK(std::int64_t(first.formed) == first.broken[1] + first.broken[2] + first.broken[3] + first.broken[4] +
                                            std::int64_t(first.intact));
    // Events are logged in step order, and within a step in contact (pair) order.
    for (std::size_t k = 1; k < first.events.size(); ++k) {
        const auto& e0 = first.events[k - 1];
        const auto& e1 = first.events[k];
        REQUIRE((e0.step < e1.step || (e0.step == e1.step && (e0.i < e1.i || (e0.i == e1.i && e0.j < e1.j)))));
        REQUIRE(e1.tag == Approx(1e-4 * double(e1.step)));
    }
    require_same(first, run_cluster(6, 3000, 1));
}

TEST_CASE("a bonded cluster gives the same bond events with 1 and 2 threads", "[bond][determinism]") {
    // 48 x 48 discs, about 6,700 contact rows; run_cluster sets parallel_min_items = 0 so the force
    // loops really run on two threads.
    const auto one = run_cluster(48, 200, 1);
    CHECK(one.formed == 47 * 48 + 47 * 95);
    REQUIRE(one.events.size() >= 100);
    require_same(one, run_cluster(48, 200, 2));
}
