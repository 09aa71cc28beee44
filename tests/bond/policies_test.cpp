// The open choices of the bond law (spec sections 3 and 4): thickness at formation and what a
// failed bond carries. Each against numbers derived by hand for the two-disc rig (r = 3 mm,
// common radius r = 3 mm, B = beta_b r = 3 mm, round_bond(): E = 300 MPa, sigma_c = 6 MPa,
// sigma_t = 5 MPa, so R_cb = 18000 N, R_tb = 15000 N).
#include <array>
#include <cmath>
#include <numbers>

#include <catch2/catch.hpp>

#include "bond/bond_rig.hpp"

using namespace bond_test;
using mhbs::contact::bond_thickness;
using mhbs::contact::bridge_thickness;
using mhbs::contact::post_failure;

// --- thickness -------------------------------------------------------------------------------

TEST_CASE("the Eq. 7 bridge thickness t0 = A / B", "[bond][policy][thickness]") {
    // beta = 1: t0 / r = 2 - sqrt(3/4) - 2 asin(1/2) = 2 - 0.8660254 - 1.0471976 = 0.0867770.
    CHECK(bridge_thickness(3e-3, 1.0) == Approx(bridge_t0_3mm).epsilon(1e-9));
    CHECK(bridge_thickness(1.0, 1.0) == Approx(0.0867770450).epsilon(1e-9));
    // The spec's range: 0.26-0.39 mm for the 6.0-8.9 mm discs (r = 3.0 to 4.45 mm).
    CHECK(bridge_thickness(3.0e-3, 1.0) == Approx(2.603e-4).epsilon(1e-3));
    CHECK(bridge_thickness(4.45e-3, 1.0) == Approx(3.862e-4).epsilon(1e-3));
    // t0 is Eq. 7's bridge area over its width, for any beta in (0, 2).
    for (double beta : {0.25, 0.5, 1.0, 1.5, 1.9}) {
        const double r = 3e-3;
        const double area = 2 * beta * r * r - 2 * r * r * std::asin(beta / 2) - beta * r * r * std::sqrt(1 - beta * beta / 4);
        CAPTURE(beta);
        CHECK(bridge_thickness(r, beta) == Approx(area / (beta * r)).epsilon(1e-12));
    }
    // beta -> 2: t0 = r (2 - 0 - 2 (pi/2) / 2) = r (2 - pi/2) = 0.4292 r.
    CHECK(bridge_thickness(1.0, 2.0) == Approx(2.0 - std::numbers::pi / 2).epsilon(1e-12));
    // beta -> 0: t0 -> r beta^2 / 12 (series of sqrt and asin), still positive.
    CHECK(bridge_thickness(1.0, 1e-2) == Approx(1e-4 / 12).epsilon(1e-4));
    CHECK(bridge_thickness(1.0, 1e-2) > 0);
    // Both sides of the series switch at beta = 1e-3 agree: beta^2 / 12 + beta^4 / 320.
    CHECK(bridge_thickness(1.0, 0.999e-3) == Approx(0.999e-3 * 0.999e-3 / 12).epsilon(1e-6));
    CHECK(bridge_thickness(1.0, 1.001e-3) == Approx(1.001e-3 * 1.001e-3 / 12).epsilon(1e-6));
    CHECK(bridge_thickness(1.0, 1e-8) == Approx(1e-16 / 12).epsilon(1e-12));
}

TEST_CASE("bond thickness policies set kn_b = B E / l_b at formation", "[bond][policy][thickness]") {
    // B E = 3e-3 * 3e8 = 9e5 N.
    const double BE = 9e5;
    SECTION("bridge: l_b = max(gap, t0)") {
        const auto p = round_bond(post_failure::eq5a, bond_thickness::bridge);
        // touching: l_b = t0 = 2.6033e-4 m, kn_b = 9e5 / 2.6033e-4 = 3.4571e9 N/m (5.8 kn_p, not 25 kn_p)
        pair_rig touching(p, 0.0);
        CHECK(touching.column(hb::kn) == Approx(BE / bridge_t0_3mm).epsilon(1e-9));
        CHECK(touching.column(hb::kn) == Approx(3.4571e9).epsilon(1e-4));
        // a gap below t0 (0.1 mm) still takes t0; a gap above it (0.4 mm) takes the gap: 2.25e9 N/m
        pair_rig small_gap(p, 1e-4);
        CHECK(small_gap.column(hb::kn) == Approx(BE / bridge_t0_3mm).epsilon(1e-9));
        pair_rig wide_gap(p, 4e-4);
        CHECK(wide_gap.column(hb::kn) == Approx(2.25e9).epsilon(1e-9));
        // an overlap at formation counts as no gap
        pair_rig overlap(p, -2e-6);
        CHECK(overlap.column(hb::kn) == Approx(BE / bridge_t0_3mm).epsilon(1e-9));
    }
    SECTION("gap_plus_bridge: l_b = gap + t0") {
        const auto p = round_bond(post_failure::eq5a, bond_thickness::gap_plus_bridge);
        // 0.3 mm gap: l_b = 3e-4 + 2.6033e-4 = 5.6033e-4 m, kn_b = 1.6062e9 N/m
        pair_rig rig(p, 3e-4);
        CHECK(rig.column(hb::kn) == Approx(BE / (3e-4 + bridge_t0_3mm)).epsilon(1e-9));
        CHECK(rig.column(hb::kn) == Approx(1.6062e9).epsilon(1e-4));
        pair_rig touching(p, 0.0);
        CHECK(touching.column(hb::kn) == Approx(BE / bridge_t0_3mm).epsilon(1e-9));
    }
    SECTION("constant: l_b = max(gap, l_min), l_min = 0.06 mm") {
        const auto p = round_bond(post_failure::eq5a, bond_thickness::constant);
        pair_rig touching(p, 0.0);
        CHECK(touching.column(hb::kn) == Approx(1.5e10).epsilon(1e-9));  // 9e5 / 6e-5
        pair_rig gap(p, 3e-4);
        CHECK(gap.column(hb::kn) == Approx(3e9).epsilon(1e-9));
    }
    SECTION("the numbers() helper of the rig agrees with the kernel for every policy") {
        for (auto t : {bond_thickness::bridge, bond_thickness::constant, bond_thickness::gap_plus_bridge})
            for (double gap : {0.0, 1e-4, 3e-4, 5e-4}) {
                const auto p = round_bond(post_failure::eq5a, t);
                pair_rig rig(p, gap);
                CAPTURE(mhbs::contact::to_string(t), gap);
                CHECK(rig.column(hb::kn) == Approx(numbers(p, gap).kn).epsilon(1e-9));
            }
    }
}

TEST_CASE("bond policies: names parse and bad values are refused", "[bond][policy]") {
    CHECK(mhbs::contact::post_failure_from("eq5a") == post_failure::eq5a);
    CHECK(mhbs::contact::post_failure_from("residual_caps") == post_failure::residual_caps);
    CHECK(mhbs::contact::post_failure_from("stiff_debris") == post_failure::stiff_debris);
    CHECK(mhbs::contact::bond_thickness_from("gap_plus_bridge") == bond_thickness::gap_plus_bridge);
    CHECK_THROWS_AS(mhbs::contact::post_failure_from("debris"), mhbs::invalid_parameter);
    CHECK_THROWS_WITH(mhbs::contact::bond_thickness_from("thin", "--thickness"),
                      Catch::Contains("--thickness") && Catch::Contains("thin") && Catch::Contains("bridge"));
    auto p = round_bond();
    p.after = post_failure(7);
    CHECK_THROWS_WITH(p.validate(), Catch::Contains("bond.after"));
    // The defaults the calibration study chose (docs/calibration.md): stiff_debris and bridge.
    const hb::parameters d;
    CHECK(d.after == post_failure::stiff_debris);
    CHECK(d.thickness == bond_thickness::bridge);
}

// --- after failure ---------------------------------------------------------------------------

namespace {

// Compression failure in one step from formation (touching, constant thickness so kn_b = 1.5e10):
// un_b = u_n = 1.3e-6 m gives Fn_b = 19500 N > R_cb = 18000 N; the particle part is
// Fn_p = kn_p u_n = 6e8 * 1.3e-6 = 780 N.
constexpr double crush = 1.3e-6;
constexpr double fn_p_crushed = 780.0;

void break_in_compression(pair_rig<>& rig) {
    rig.step_normal(rig.d0() - crush);
    REQUIRE(rig.sim().bonds().events.size() == 1);
    REQUIRE(rig.sim().bonds().events[0].mode == bond_failure::compression);
}

}  // namespace

TEST_CASE("eq5a: a failed bond carries nothing; the contact goes on with its particle part", "[bond][policy][failure]") {
    const auto p = round_bond(post_failure::eq5a, bond_thickness::constant);
    SECTION("compression failure") {
        pair_rig rig(p, 0.0);
        break_in_compression(rig);
        // Fn_b = 0 from the failing step on (Eq. 5a): only kn_p u_n = 780 N (stiff debris: 20280 N).
        CHECK(rig.fn() == Approx(fn_p_crushed).epsilon(1e-9));
        CHECK(rig.state() == bond_state::none);
        CHECK(rig.sim().intact_bonds() == 0);
        // Further compression: kn_p u_n alone, 6e8 * 2.6e-6 = 1560 N.
        rig.step_normal(rig.d0() - 2 * crush);
        CHECK(rig.fn() == Approx(2 * fn_p_crushed).epsilon(1e-9));
        // Pulled apart: no tension, no force.
        rig.step_normal(rig.d0() + 1e-6);
        CHECK(rig.fn() == 0.0);
        CHECK(rig.sim().bonds().events.size() == 1);
    }
    SECTION("shear failure (Eq. 8b, pass 2) leaves the particle part's Coulomb cap") {
        pair_rig rig(p, 0.0);
        // At u_n = 1e-6 (Fn_b = 15000 N, Fn_p = 600 N) a shear increment of 2e-6 m gives
        // Fs_b = 1e10 * 2e-6 = 20000 N, beyond R_sb(15000 N): x = 30000 / 33000 = 0.90909,
        // R_sb = 9000 * 0.90909 * (1 + 2.1394 * 0.09531^0.9746) = 9955 N (Eq. 9c), so Eq. 8b fails.
        // Fs_p trial = ks_p du_s = 800 N, capped at mu_p Fn_p = 300 N.
        rig.step_orbit(rig.d0() - 1e-6, 0.0, 2e-6);
        REQUIRE(rig.sim().bonds().events.size() == 1);
        CHECK(rig.sim().bonds().events[0].mode == bond_failure::shear_compression);
        CHECK(rig.state() == bond_state::none);
        CHECK(rig.fn() == Approx(600.0).epsilon(1e-9));
        CHECK(rig.fs() == Approx(300.0).epsilon(1e-9));
    }
    SECTION("tension failure deletes the bond as in every policy") {
        pair_rig rig(p, 0.0);
        // un_b = -1.1e-6: Fn_b = -16500 N < -R_tb = -15000 N.
        rig.step_normal(rig.d0() + 1.1e-6);
        REQUIRE(rig.sim().bonds().events.size() == 1);
        CHECK(rig.sim().bonds().events[0].mode == bond_failure::tension);
        CHECK(rig.state() == bond_state::none);
        CHECK(rig.fn() == 0.0);
    }
}

TEST_CASE("residual_caps: a failed bond roughens its contact while the discs touch", "[bond][policy][failure]") {
    auto p = round_bond(post_failure::residual_caps, bond_thickness::constant);
    p.mu_b = 0.3;  // differs from mu_p = 0.5 so the cap shows which coefficient acts
    p.validate();
    pair_rig rig(p, 0.0);
    // With mu_b = 0.3, R_sb shrinks with mu_b but Eq. 8a does not depend on it: still a
    // compression failure at Fn_b = 19500 N > 18000 N.
    break_in_compression(rig);
    CHECK(rig.state() == bond_state::roughened);
    CHECK(rig.fn() == Approx(fn_p_crushed).epsilon(1e-9));  // no bond normal force, as eq5a
    CHECK(rig.sim().intact_bonds() == 0);

    SECTION("shear cap mu_b Fn instead of mu_p Fn") {
        // du_s = 1e-5 m: trial ks_p du_s = 4000 N, capped at mu_b Fn_p = 0.3 * 780 = 234 N (mu_p: 390 N).
        rig.step_orbit(rig.d0() - crush, 0.0, 1e-5);
        CHECK(rig.fn() == Approx(fn_p_crushed).epsilon(1e-9));
        CHECK(rig.fs() == Approx(0.3 * fn_p_crushed).epsilon(1e-9));
    }
    SECTION("moment cap Fn beta_b r / 6 instead of Fn beta_p r / 6") {
        // Counter-rotation w0 = -w1 = w: du_s = 0, dtheta = 2 w dt = 0.02 rad; trial
        // M = -km_p dtheta = -112.5 * 0.02 = -2.25 N m, capped at 780 * 1.0 * 3e-3 / 6 = 0.39 N m
        // (beta_p = 0.5: 0.195 N m).
        const double w = 0.01 / fixed_dt;
        rig.step_polar(rig.d0() - crush, 0.0, 0.0, 0.0, w, -w);
        CHECK(rig.m() == Approx(-0.39).epsilon(1e-9));
    }
    SECTION("separation ends it: touching again gives the particle caps") {
        rig.step_normal(rig.d0() + 1e-6);
        CHECK(rig.state() == bond_state::none);
        CHECK(rig.fn() == 0.0);
        rig.step_normal(rig.d0() - crush);
        const double w = 0.01 / fixed_dt;
        rig.step_polar(rig.d0() - crush, 0.0, 0.0, 0.0, w, -w);
        CHECK(rig.m() == Approx(-0.195).epsilon(1e-9));  // beta_p = 0.5 again
        CHECK(rig.sim().bonds().events.size() == 1);
    }
    SECTION("a roughened contact adds no bond stiffness to the time-step bound") {
        std::array<const double*, hb::history_size> cols{};
        for (std::size_t k = 0; k < hb::history_size; ++k)
            cols[k] = rig.sim().contacts().history[bonded_law::bond_offset + k].data();
        const auto k = hb::stiffness(p, cols.data(), 0);
        CHECK(k.kn == 0.0);
        CHECK(k.ks == 0.0);
        CHECK(k.km == 0.0);
    }
}

TEST_CASE("stiff_debris keeps the first rule: the crushed bond is a strut at kn_b", "[bond][policy][failure]") {
    const auto p = round_bond(post_failure::stiff_debris, bond_thickness::constant);
    pair_rig rig(p, 0.0);
    break_in_compression(rig);
    CHECK(rig.state() == bond_state::debris);
    // Fn = kn_p u_n + kn_b un_b = 780 + 19500 N.
    CHECK(rig.fn() == Approx(fn_p_crushed + 19500.0).epsilon(1e-9));
    // and keeps its stiffness in the time-step bound: kn_b = 1.5e10, ks_b = 1e10, km_b = 11250 (Eq. 6).
    std::array<const double*, hb::history_size> cols{};
    for (std::size_t k = 0; k < hb::history_size; ++k)
        cols[k] = rig.sim().contacts().history[bonded_law::bond_offset + k].data();
    const auto k = hb::stiffness(p, cols.data(), 0);
    CHECK(k.kn == Approx(1.5e10));
    CHECK(k.km == Approx(11250.0));
}
