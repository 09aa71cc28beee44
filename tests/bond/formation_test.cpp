// Bond formation (spec section 3): bonds across a gap below l_cr, none at or beyond it, bonds on
// touching and overlapping pairs (Eq. 2, 5d, 6); and the history layout of laws with and without
// the bond part.
#include <cmath>
#include <cstddef>
#include <type_traits>

#include <catch2/catch.hpp>

#include "bond/bond_rig.hpp"

using namespace bond_test;

// --- layout: a scene without the bond policy has no bond columns --------------------------------

using mhbs::contact::frictional_law;
using mhbs::contact::rolling_law;
static_assert(frictional_law::history_size == 1, "frictional law keeps Fs_p only");
static_assert(rolling_law::history_size == 2, "rolling law keeps Fs_p and M_p");
static_assert(bonded_law::history_size == 2 + hb::history_size, "bonded law adds exactly the bond columns");
static_assert(hb::history_size == 8, "state, un0, kn, width, fs, m, mode, step event");
static_assert(hb::columns[0].name == "bond_state" && hb::columns[0].type == mhbs::contact::column_type::code);
static_assert(bonded_law::columns.size() == 10 && bonded_law::columns[0].name == "fs_p" && bonded_law::columns[1].name == "m_p" &&
              bonded_law::columns[2].name == "bond_state");
static_assert(bonded_law::bond_offset == 2);
static_assert(!frictional_law::has_bond && !rolling_law::has_bond && bonded_law::has_bond);
static_assert(!frictional_law::has_rolling && rolling_law::has_rolling && bonded_law::has_rolling);
static_assert(sizeof(mhbs::contact_store<double, frictional_law::history_size>) <
                  sizeof(mhbs::contact_store<double, bonded_law::history_size>),
              "bond columns cost storage only where the law has a bond part");
static_assert(std::is_same_v<mhbs::frictional_scene<double>::contacts_type,
                             mhbs::contact_store<double, 1>>);
static_assert(std::is_same_v<mhbs::mh_bonded_scene<double>::contacts_type,
                             mhbs::contact_store<double, bonded_law::history_size>>);
// The empty bond slot's parameters take no room ([[no_unique_address]]).
static_assert(sizeof(rolling_law::parameters) < sizeof(bonded_law::parameters));

TEST_CASE("laws without a bond part have no bond columns", "[bond][layout]") {
    // Runtime mirror of the static_asserts above, so the numbers appear in the test report.
    CHECK(frictional_law::history_size == 1);
    CHECK(rolling_law::history_size == 2);
    CHECK(bonded_law::history_size == 10);
    CHECK_FALSE(frictional_law::has_bond);
    CHECK(bonded_law::has_bond);
    mhbs::frictional_scene<double>::contacts_type plain;
    CHECK(plain.history.size() == 1);
}

// --- formation --------------------------------------------------------------------------------

TEST_CASE("a bond across a gap carries tension and compression before the discs touch", "[bond][formation]") {
    const auto p = round_bond();
    const double gap = 3e-4;  // 0.3 mm < l_cr = 0.6 mm
    const auto N = numbers(p, gap);
    // l_b = gap = 0.3 mm: kn_b = 3e-3 * 3e8 / 3e-4 = 3e9 N/m (Eq. 6a).
    CHECK(N.kn == Approx(3e9));
    pair_rig rig(p, gap);
    REQUIRE(rig.formed() == 1);
    CHECK(rig.sim().bonds().formed == 1);
    CHECK(rig.sim().intact_bonds() == 1);
    CHECK(rig.state() == bond_state::intact);
    CHECK(rig.column(hb::un0) == Approx(-gap).epsilon(1e-10));  // u_n0 = -gap (Eq. 5d)
    CHECK(rig.column(hb::kn) == Approx(N.kn).epsilon(1e-10));
    CHECK(rig.column(hb::width) == Approx(N.B).epsilon(1e-12));
    // Tension: pulled 2 um further apart, un_b = -2e-6, Fn = kn_b un_b = -6000 N (> -R_tb = -15000).
    rig.step_normal(rig.d0() + 2e-6);
    CHECK(rig.fn() == Approx(-6000.0).epsilon(1e-7));
    // Compression: pushed 4 um closer, still 0.296 mm apart (u_n < 0, no particle part):
    // Fn = kn_b * 4e-6 = 12000 N < R_cb = 18000 N.
    const double un = rig.step_normal(rig.d0() - 4e-6);
    REQUIRE(un < 0);
    CHECK(rig.fn() == Approx(12000.0).epsilon(1e-7));
    CHECK(rig.state() == bond_state::intact);
    CHECK(rig.sim().bonds().events.empty());
    // The bonded pair keeps its contact row although it is far outside the (zero) search margin.
    CHECK(rig.has_row());
}

TEST_CASE("no bond forms across a gap at or beyond l_cr", "[bond][formation]") {
    const auto p = round_bond();
    SECTION("gap 0.61 mm > l_cr") {
        pair_rig rig(p, 6.1e-4);
        CHECK(rig.formed() == 0);
        CHECK(rig.sim().bonds().formed == 0);
        CHECK(rig.sim().intact_bonds() == 0);
        rig.step_normal(rig.d0() + 1e-6);
        CHECK(rig.fn() == 0.0);
        CHECK(!rig.has_row());  // nothing keeps the far pair alive
    }
    SECTION("gap 0.59 mm < l_cr: bonded, l_b = gap") {
        pair_rig rig(p, 5.9e-4);
        CHECK(rig.formed() == 1);
        CHECK(rig.column(hb::kn) == Approx(numbers(p, 5.9e-4).kn).epsilon(1e-10));
    }
}

TEST_CASE("a bond on touching discs carries both parts (Eq. 2)", "[bond][formation]") {
    const auto p = round_bond();
    const auto N = numbers(p, 0.0);
    SECTION("touching at formation: l_b = l_min, u_n0 = 0") {
        pair_rig rig(p, 0.0);
        REQUIRE(rig.formed() == 1);
        CHECK(rig.column(hb::un0) == 0.0);
        CHECK(rig.column(hb::kn) == Approx(1.5e10));  // B E / l_min
        // Overlap 1 um: Fn = kn_p u_n + kn_b un_b = 600 + 15000 = 15600 N; the bond part (15000 N) is below R_cb.
        rig.step_normal(rig.d0() - 1e-6);
        CHECK(rig.fn() == Approx(kn_p * 1e-6 + N.kn * 1e-6).epsilon(1e-8));
        CHECK(rig.state() == bond_state::intact);
    }
    SECTION("overlapping at formation: the bond is stress-free at u_n0 = 2 um") {
        const double overlap0 = 2e-6;
        pair_rig rig(p, -overlap0);
        REQUIRE(rig.formed() == 1);
        CHECK(rig.column(hb::un0) == Approx(overlap0).epsilon(1e-8));
        CHECK(rig.column(hb::kn) == Approx(1.5e10));  // l_b = max(-2 um, l_min) = l_min
        // At the formation distance only the particle part: kn_p u_n = 1200 N.
        rig.step_normal(rig.d0());
        CHECK(rig.fn() == Approx(kn_p * overlap0).epsilon(1e-8));
        // 0.5 um further in: 6e8 * 2.5e-6 + 1.5e10 * 0.5e-6 = 1500 + 7500 = 9000 N.
        rig.step_normal(rig.d0() - 0.5e-6);
        CHECK(rig.fn() == Approx(9000.0).epsilon(1e-7));
        // Back to u_n = 0.5 um: 300 N particle + 1.5e10 * (-1.5e-6) = -22500 N bond tension,
        // beyond R_tb: breaks in tension; the particle part stays.
        rig.step_normal(rig.d0() + 1.5e-6);
        REQUIRE(rig.sim().bonds().events.size() == 1);
        CHECK(rig.sim().bonds().events[0].mode == bond_failure::tension);
        CHECK(rig.fn() == Approx(kn_p * 0.5e-6).epsilon(1e-7));
    }
}

TEST_CASE("form_bonds bonds every pair below l_cr in a small cluster", "[bond][formation]") {
    // Three discs on a line: 0-1 touching, 1-2 a 0.2 mm gap, 0-2 far apart (6.2 mm gap).
    // Two bonds form; the far pair is never bonded.
    mhbs::packing d;
    d.add(0.0, 0.0, radius);
    d.add(2 * radius, 0.0, radius);
    d.add(4 * radius + 2e-4, 0.0, radius);
    bonded_sim<double>::settings s;
    s.contact.bond = round_bond();
    bonded_sim<double> sim(s, {}, d);
    CHECK(sim.form_bonds() == 2);
    CHECK(sim.bonds().formed == 2);
    CHECK(sim.intact_bonds() == 2);
    // The bonded gap pair survives later rebuilds with zero margin; the far pair has no row.
    sim.run(3);
    REQUIRE(sim.contacts().size() == 2);
    CHECK(sim.contacts().pair(0) == mhbs::particle_pair{0, 1});
    CHECK(sim.contacts().pair(1) == mhbs::particle_pair{1, 2});
}

TEST_CASE("bonds form once: a second form_bonds() is refused and changes nothing", "[bond][formation]") {
    const auto p = round_bond();
    const auto N = numbers(p, 0.0);
    SECTION("an intact, loaded bond keeps its u_n0 (no reset of its deformation)") {
        pair_rig rig(p, 0.0);
        rig.step_normal(rig.d0() + 1e-7);  // un_b = -1e-7: Fn_b = -1500 N
        REQUIRE(rig.fn() == Approx(-1500.0).epsilon(1e-7));
        CHECK_THROWS_AS(rig.sim().form_bonds(), mhbs::simulation_error);  // once per run
        CHECK(rig.sim().bonds().formed == 1);
        CHECK(rig.column(hb::un0) == 0.0);
        rig.step_normal(rig.d0() + 1e-7);
        CHECK(rig.fn() == Approx(-1500.0).epsilon(1e-7));  // a re-formed bond would carry 0 N here
    }
    SECTION("debris is not healed") {
        pair_rig rig(p, 0.0);
        rig.step_normal(rig.d0() - 1.3e-6);  // Fn_b = 19500 N > R_cb
        REQUIRE(rig.state() == bond_state::debris);
        CHECK_THROWS_AS(rig.sim().form_bonds(), mhbs::simulation_error);  // once per run
        CHECK(rig.state() == bond_state::debris);
        CHECK(rig.sim().bonds().formed == 1);
        rig.check_log_invariant();
    }
    SECTION("a failed bond whose row survived is not re-formed") {
        // Overlapping by 2 um at formation: a tension failure leaves the discs touching, so the row
        // (with its logged failure mode) survives.
        pair_rig rig(p, -2e-6);
        rig.step_normal(rig.d0() + 1.5e-6);  // Fn_b = -22500 N < -R_tb; u_n = 0.5 um
        REQUIRE(rig.sim().bonds().events.size() == 1);
        REQUIRE(rig.has_row());
        CHECK_THROWS_AS(rig.sim().form_bonds(), mhbs::simulation_error);  // once per run
        CHECK(rig.state() == bond_state::none);
        rig.step_normal(rig.d0() + 1.5e-6);
        CHECK(rig.fn() == Approx(kn_p * 0.5e-6).epsilon(1e-7));
        rig.check_log_invariant();
    }
    (void)N;
}
