// Two bonded discs driven to failure along each loading path (spec sections 3, 4; Eq. 5, 6, 8, 9).
//
// Numbers used throughout (round_bond(), two discs r = 3 mm touching at formation):
//   r_common = 2 r r / (r + r) = 3 mm, B = beta_b r = 3 mm, l_b = l_min = 0.06 mm,
//   kn_b = B E / l_b = 3e-3 * 3e8 / 6e-5 = 1.5e10 N/m, ks_b = kn_b / 1.5 = 1e10 N/m,
//   km_b = kn_b B^2 / 12 = 11250 N m/rad (Eq. 6),
//   R_tb = B sigma_t = 15000 N, R_cb = B sigma_c = 18000 N (Eq. 9a, 9b),
//   R_sb(0) = mu_b R_cb x (1 + g_s ln(1/x)^f_s), x = R_tb / (R_cb + R_tb) = 0.4545 (Eq. 9c),
//   with the l_cr = 0.6 mm envelope g_s = 2.1394, f_s = 0.9746, g_r = 3.0543, f_r = 0.7611.
#include <cmath>
#include <cstdint>

#include <catch2/catch.hpp>

#include "bond/bond_rig.hpp"

using namespace bond_test;

namespace {

constexpr double du = 4.9e-9;  // displacement per step (m); kn_b du = 73.5 N, ks_b du = 49 N

/// Ramps disc 1 along the x axis from the formation distance to an extra normal displacement
/// `extra` (> 0 apart, < 0 together) in 30 steps. Returns the centre distance reached.
double ramp_normal(pair_rig<>& rig, double extra) {
    const int n = 30;
    for (int k = 1; k <= n; ++k) rig.step_normal(rig.d0() + extra * k / n, extra / n / fixed_dt);
    REQUIRE(rig.state() == bond_state::intact);
    return rig.d0() + extra;
}

/// Bond part of the normal force: the total (Eq. 2) minus the particle part kn_p u_n (u_n >= 0).
double bond_fn(const pair_rig<>& rig, double un) { return rig.fn() - (un >= 0 ? kn_p * un : 0.0); }

}  // namespace

TEST_CASE("derived bond numbers of the test rig", "[bond][failure]") {
    const auto N = numbers(round_bond(), 0.0);
    CHECK(N.B == Approx(3e-3));
    CHECK(N.kn == Approx(1.5e10));
    CHECK(N.ks == Approx(1.0e10));
    CHECK(N.km == Approx(11250.0));
    CHECK(N.R_tb == Approx(15000.0));
    CHECK(N.R_cb == Approx(18000.0));
    // Eq. 9c/9d at Fn_b = 0: x = 15/33; ln(1/x) = 0.78846.
    // R_sb = 9000 * 0.45455 * (1 + 2.1394 * 0.78846^0.97459) = 9000 * 0.45455 * 2.6970 = 11033 N;
    // R_rb = (3e-3 * 18000 / 6) * 0.45455 * (1 + 3.0543 * 0.78846^0.76108) = 14.516 N m.
    CHECK(N.R_sb(0.0) == Approx(11033.2).epsilon(2e-4));
    CHECK(N.R_rb(0.0) == Approx(14.516).epsilon(2e-4));
    // Ends of the envelope: R_sb(R_cb) = mu_b R_cb, R_rb(R_cb) = B R_cb / 6.
    CHECK(N.R_sb(N.R_cb) == Approx(9000.0));
    CHECK(N.R_rb(N.R_cb) == Approx(9.0));
}

TEST_CASE("pure tension breaks at Fn_b = -R_tb and deletes the bond", "[bond][failure]") {
    const auto p = round_bond();
    const auto N = numbers(p, 0.0);
    pair_rig rig(p, 0.0);
    REQUIRE(rig.formed() == 1);
    REQUIRE(rig.sim().bonds().formed == 1);
    // Disc 1 moves away by du per step: un_b = -k du, Fn_b = -kn_b k du (Eq. 5a, 5d), no particle
    // part (u_n < 0). -kn_b k du passes -R_tb = -15000 N between k = 204 (-14994 N) and k = 205
    // (-15067.5 N).
    const int k_fail = int(std::floor(N.R_tb / (N.kn * du))) + 1;
    REQUIRE(k_fail == 205);
    for (int k = 1; k < k_fail; ++k) {
        rig.step_normal(rig.d0() + k * du, du / fixed_dt);
        REQUIRE(rig.state() == bond_state::intact);
        REQUIRE(rig.fn() == Approx(-N.kn * k * du).epsilon(1e-8));
        REQUIRE(rig.fs() == 0.0);
        REQUIRE(rig.m() == 0.0);
    }
    // The last intact force lies within one increment of the resistance: -R_tb <= Fn_b < -R_tb + kn_b du.
    CHECK(rig.fn() >= -N.R_tb);
    CHECK(rig.fn() < -N.R_tb + N.kn * du);
    CHECK(rig.sim().bonds().events.empty());

    const auto failing_step = rig.sim().step_count();
    rig.step_normal(rig.d0() + k_fail * du, du / fixed_dt);
    const auto& log = rig.sim().bonds();
    REQUIRE(log.events.size() == 1);
    const auto& e = log.events[0];
    CHECK(e.i == 0);
    CHECK(e.j == 1);
    CHECK(e.mode == bond_failure::tension);
    CHECK(e.step == failing_step);
    CHECK(e.tag == Approx(double(failing_step) * 1e-3 + 0.5));  // the tag set before that step
    CHECK(e.time == Approx(double(failing_step) * fixed_dt));
    CHECK(log.broken[std::size_t(bond_failure::tension)] == 1);
    CHECK(log.broken_total() == 1);
    CHECK(rig.sim().intact_bonds() == 0);
    // A tension failure deletes the bond in the same step: no force at all from then on.
    CHECK(rig.state() == bond_state::none);
    CHECK(rig.fn() == 0.0);
    for (int k = 1; k <= 20; ++k) {
        rig.step_normal(rig.d0() + (k_fail - k) * du, -du / fixed_dt);  // back towards contact
        REQUIRE(rig.fn() == 0.0);
        REQUIRE(rig.state() == bond_state::none);
    }
    // Pushed into a 1 um overlap, only the particle part acts: Fn = kn_p u_n = 6e8 * 1e-6 = 600 N.
    rig.step_normal(rig.d0() - 1e-6);
    CHECK(rig.fn() == Approx(600.0).epsilon(1e-8));
    CHECK(rig.state() == bond_state::none);
    CHECK(rig.sim().bonds().events.size() == 1);
}

TEST_CASE("pure compression breaks at Fn_b = R_cb; the debris carries compression only", "[bond][failure]") {
    const auto p = round_bond();
    const auto N = numbers(p, 0.0);
    pair_rig rig(p, 0.0);
    // Disc 1 pushed in by du per step: u_n = un_b = k du (u_n0 = 0); total Fn = kn_p u_n + kn_b un_b
    // (Eq. 2, 4a, 5a). Fn_b = kn_b k du passes R_cb = 18000 N between k = 244 (17934 N) and 245
    // (18007.5 N).
    const int k_fail = int(std::floor(N.R_cb / (N.kn * du))) + 1;
    REQUIRE(k_fail == 245);
    for (int k = 1; k < k_fail; ++k) {
        const double un = rig.step_normal(rig.d0() - k * du, -du / fixed_dt);
        REQUIRE(rig.state() == bond_state::intact);
        REQUIRE(rig.fn() == Approx((kn_p + N.kn) * k * du).epsilon(1e-8));
        REQUIRE(bond_fn(rig, un) <= N.R_cb);
    }
    const auto failing_step = rig.sim().step_count();
    double un = rig.step_normal(rig.d0() - k_fail * du, -du / fixed_dt);
    REQUIRE(rig.sim().bonds().events.size() == 1);
    CHECK(rig.sim().bonds().events[0].mode == bond_failure::compression);
    CHECK(rig.sim().bonds().events[0].step == failing_step);
    CHECK(rig.sim().bonds().broken[std::size_t(bond_failure::compression)] == 1);
    CHECK(rig.state() == bond_state::debris);
    // The typed view of the row: the failure mode stays recorded (bonds never re-form on it).
    CHECK(rig.sim().bond_at(0).state == bond_state::debris);
    CHECK(rig.sim().bond_at(0).mode == bond_failure::compression);
    // Debris (spec choice): Fn_b = max(0, kn_b un_b), so the failure step still carries 18007.5 N.
    CHECK(bond_fn(rig, un) == Approx(N.kn * k_fail * du).epsilon(1e-8));
    // Further compression: the debris has no normal cap.
    for (int k = k_fail + 1; k <= k_fail + 20; ++k) {
        un = rig.step_normal(rig.d0() - k * du, -du / fixed_dt);
        REQUIRE(rig.state() == bond_state::debris);
        REQUIRE(rig.fn() == Approx((kn_p + N.kn) * k * du).epsilon(1e-8));
    }
    CHECK(bond_fn(rig, un) > N.R_cb);
    // Unloading back to u_n = un_b = 0: compression while un_b > 0, deleted at un_b <= 0.
    for (int k = k_fail + 19; k >= 1; --k) {
        rig.step_normal(rig.d0() - k * du, du / fixed_dt);
        REQUIRE(rig.state() == bond_state::debris);
        REQUIRE(rig.fn() == Approx((kn_p + N.kn) * k * du).epsilon(1e-8));
    }
    rig.step_normal(rig.d0());
    CHECK(rig.state() == bond_state::none);
    CHECK(rig.fn() == 0.0);
    // Deleted for good: pressing again gives the particle part alone, kn_p * 10 du.
    rig.step_normal(rig.d0() - 10 * du);
    CHECK(rig.state() == bond_state::none);
    CHECK(rig.fn() == Approx(kn_p * 10 * du).epsilon(1e-8));
    CHECK(rig.sim().bonds().events.size() == 1);
}

TEST_CASE("debris: residual shear |Fs_b| <= mu_b Fn_b and moment |M_b| <= Fn_b B / 6", "[bond][failure]") {
    const auto p = round_bond();
    const auto N = numbers(p, 0.0);
    pair_rig rig(p, 0.0);
    // Break in compression with one big step to un_b = 1.3e-6 m: Fn_b = 19500 N > R_cb.
    const double un_b = 1.3e-6, fn_b = N.kn * un_b;
    const double d = rig.d0() - un_b;
    rig.step_normal(d);
    REQUIRE(rig.sim().bonds().events.size() == 1);
    REQUIRE(rig.sim().bonds().events[0].mode == bond_failure::compression);
    REQUIRE(rig.state() == bond_state::debris);
    // Shear by orbiting disc 1 around disc 0 at constant distance: Fs_b <- Fs_b + ks_b du_s (Eq. 5b)
    // then capped at mu_b Fn_b = 9750 N; ks_b du = 49 N per step, so the cap is reached at step 199.
    const double cap_s = N.mu_b * fn_b;
    double phi = 0;
    for (int k = 1; k <= 260; ++k) {
        phi += du / d;
        rig.step_orbit(d, phi, du);
        REQUIRE(rig.state() == bond_state::debris);
        REQUIRE(bond_fn(rig, un_b) == Approx(fn_b).epsilon(1e-8));
        REQUIRE(rig.fs_b() == Approx(std::min(N.ks * k * du, cap_s)).epsilon(1e-8));
        REQUIRE(rig.fs_b() <= cap_s * (1 + 1e-12));
    }
    CHECK(rig.fs_b() == Approx(cap_s).epsilon(1e-12));
    // Counter-rotation w0 = -w1 = w: du_s = -(w r - w r) dt = 0, dtheta = 2 w dt (Eq. 1);
    // M_b <- M_b - km_b dtheta (Eq. 5c), capped at Fn_b B / 6 = 19500 * 3e-3 / 6 = 9.75 N m.
    const double dtheta = 1e-5, w = dtheta / (2 * fixed_dt);
    const double cap_m = fn_b * N.B / 6.0;
    CHECK(cap_m == Approx(9.75));
    for (int k = 1; k <= 120; ++k) {
        rig.step_orbit(d, phi, 0.0, w, -w);
        REQUIRE(rig.state() == bond_state::debris);
        REQUIRE(rig.m_b() == Approx(-std::min(N.km * k * dtheta, cap_m)).epsilon(1e-8));
        REQUIRE(std::abs(rig.m_b()) <= cap_m * (1 + 1e-12));
        REQUIRE(rig.fs_b() == Approx(cap_s).epsilon(1e-12));  // no shear increment
    }
    CHECK(rig.m_b() == Approx(-cap_m).epsilon(1e-12));
    // Separation deletes the debris.
    rig.step_normal(rig.d0() + du);
    CHECK(rig.state() == bond_state::none);
    CHECK(rig.fn() == 0.0);
    CHECK(rig.sim().bonds().events.size() == 1);
}

TEST_CASE("pure shear breaks at R_sb of the current Fn_b", "[bond][failure]") {
    const auto p = round_bond();
    const auto N = numbers(p, 0.0);

    SECTION("under pre-tension: shear-moment under tension, then deleted") {
        pair_rig rig(p, 0.0);
        // Pre-tension un_b = -3e-7 m: Fn_b = -4500 N = -0.3 R_tb (Eq. 5a).
        const double d = ramp_normal(rig, 3e-7);
        const double fn_b = rig.fn();
        REQUIRE(fn_b == Approx(-4500.0).epsilon(1e-8));
        // x = (Fn_b + R_tb) / (R_cb + R_tb) = 10500 / 33000 = 0.31818 (Eq. 9c):
        // R_sb = 9000 * 0.31818 * (1 + 2.1394 * 1.14513^0.97459) = 9857 N.
        const double R_sb = N.R_sb(fn_b);
        CHECK(R_sb == Approx(9857.0).epsilon(1e-3));
        // Orbiting at constant distance: Fs_b = ks_b k du (Eq. 5b), Fn_b unchanged, M_b = 0.
        // (b) fails at the first k with (ks_b k du)^2 >= R_sb^2, k = ceil(R_sb / 49 N) = 202.
        const int k_fail = int(std::ceil(R_sb / (N.ks * du)));
        REQUIRE(N.ks * (k_fail - 1) * du < R_sb * (1 - 1e-6));
        REQUIRE(N.ks * k_fail * du > R_sb * (1 + 1e-6));
        double phi = 0;
        for (int k = 1; k < k_fail; ++k) {
            phi += du / d;
            rig.step_orbit(d, phi, du);
            REQUIRE(rig.state() == bond_state::intact);
            REQUIRE(rig.fn() == Approx(fn_b).epsilon(1e-8));
            // j moves along +t and drags i with it: Fs > 0 on i (section 1 sign convention).
            REQUIRE(rig.fs() == Approx(N.ks * k * du).epsilon(1e-8));
            REQUIRE(rig.fs_b() == rig.fs());
            REQUIRE(rig.m() == 0.0);
        }
        phi += du / d;
        rig.step_orbit(d, phi, du);
        const auto& log = rig.sim().bonds();
        REQUIRE(log.events.size() == 1);
        CHECK(log.events[0].mode == bond_failure::shear_tension);
        CHECK(log.broken[std::size_t(bond_failure::shear_tension)] == 1);
        // Fn_b < 0 means un_b < 0: the debris is already separated, so the bond is deleted.
        CHECK(rig.state() == bond_state::none);
        CHECK(rig.fn() == 0.0);
        CHECK(rig.fs() == 0.0);
    }

    SECTION("under pre-compression: shear-moment under compression, then residual friction") {
        pair_rig rig(p, 0.0);
        // Pre-compression un_b = 3.6e-7 m: Fn_b = 5400 N = 0.3 R_cb; particle part kn_p u_n = 216 N.
        const double un = 3.6e-7;
        const double d = ramp_normal(rig, -un);
        const double fn_b = bond_fn(rig, un);
        REQUIRE(fn_b == Approx(5400.0).epsilon(1e-8));
        // x = 20400 / 33000 = 0.61818: R_sb = 9000 * 0.61818 * (1 + 2.1394 * 0.48097^0.97459) = 11391 N.
        const double R_sb = N.R_sb(fn_b);
        CHECK(R_sb == Approx(11391.0).epsilon(1e-3));
        const int k_fail = int(std::ceil(R_sb / (N.ks * du)));
        REQUIRE(N.ks * (k_fail - 1) * du < R_sb * (1 - 1e-6));
        REQUIRE(N.ks * k_fail * du > R_sb * (1 + 1e-6));
        double phi = 0;
        for (int k = 1; k < k_fail; ++k) {
            phi += du / d;
            rig.step_orbit(d, phi, du);
            REQUIRE(rig.state() == bond_state::intact);
            REQUIRE(rig.fs_b() == Approx(N.ks * k * du).epsilon(1e-8));
            REQUIRE(bond_fn(rig, un) == Approx(fn_b).epsilon(1e-8));
        }
        phi += du / d;
        rig.step_orbit(d, phi, du);
        const auto& log = rig.sim().bonds();
        REQUIRE(log.events.size() == 1);
        CHECK(log.events[0].mode == bond_failure::shear_compression);
        CHECK(log.broken[std::size_t(bond_failure::shear_compression)] == 1);
        CHECK(rig.state() == bond_state::debris);
        // Residual: |Fs_b| <= mu_b Fn_b = 2700 N, reached at once (the trial was above it).
        for (int k = 0; k < 20; ++k) {
            REQUIRE(rig.fs_b() == Approx(N.mu_b * fn_b).epsilon(1e-10));
            REQUIRE(bond_fn(rig, un) == Approx(fn_b).epsilon(1e-8));
            phi += du / d;
            rig.step_orbit(d, phi, du);
        }
    }
}

TEST_CASE("pure relative rotation breaks at R_rb", "[bond][failure]") {
    const auto p = round_bond();
    const auto N = numbers(p, 0.0);
    pair_rig rig(p, 0.0);
    // Counter-rotation w0 = -w1 = w with fixed centres: du_s = 0, dtheta = 2 w dt per step (Eq. 1);
    // M_b = -km_b k dtheta (Eq. 5c). Fn_b = 0 (u_n = un_b = 0), so R_rb = 14.516 N m and (b) fails
    // at k = ceil(R_rb / (km_b dtheta)) = ceil(14.516 / 0.073125) = 199.
    const double dtheta = 6.5e-6, w = dtheta / (2 * fixed_dt);
    const double R_rb = N.R_rb(0.0);
    const int k_fail = int(std::ceil(R_rb / (N.km * dtheta)));
    REQUIRE(N.km * (k_fail - 1) * dtheta < R_rb * (1 - 1e-6));
    REQUIRE(N.km * k_fail * dtheta > R_rb * (1 + 1e-6));
    for (int k = 1; k < k_fail; ++k) {
        rig.step_orbit(rig.d0(), 0.0, 0.0, w, -w);
        REQUIRE(rig.state() == bond_state::intact);
        REQUIRE(rig.m_b() == Approx(-N.km * k * dtheta).epsilon(1e-8));
        REQUIRE(rig.m() == rig.m_b());  // M_p = 0: its cap Fn_p beta_p r / 6 is zero at u_n = 0
        // du_s = -(w r - w r) dt vanishes up to the rounding of a fused multiply-add (~1e-20 m).
        REQUIRE(rig.fs() == Approx(0.0).margin(1e-6));
        REQUIRE(rig.fn() == 0.0);
    }
    rig.step_orbit(rig.d0(), 0.0, 0.0, w, -w);
    const auto& log = rig.sim().bonds();
    REQUIRE(log.events.size() == 1);
    // Criterion (b) with Fn_b = 0 >= 0: shear-moment under compression (spec section 4); the debris
    // has un_b = 0 <= 0 and is deleted at once.
    CHECK(log.events[0].mode == bond_failure::shear_compression);
    CHECK(rig.state() == bond_state::none);
    CHECK(rig.m() == 0.0);
}

TEST_CASE("combined shear and moment fail on the ellipse Fs^2/R_sb^2 + M^2/R_rb^2 = 1", "[bond][failure]") {
    const auto p = round_bond();
    const auto N = numbers(p, 0.0);
    struct path {
        double angle_deg;    // direction in the (Fs/R_sb, |M|/R_rb) plane
        double extra;        // normal pre-displacement of disc 1 (> 0 apart)
        bond_failure mode;
    };
    // (Fn_b = 0 exactly is left to the pure-rotation test: on an orbit the sign of un_b ~ 1e-18 m
    // is rounding, and it decides between debris and deletion.)
    const auto c = GENERATE(path{30.0, 2e-7, bond_failure::shear_tension},         // Fn_b = -3000 N
                            path{45.0, -1e-7, bond_failure::shear_compression},    // Fn_b = 1500 N
                            path{70.0, -2.4e-7, bond_failure::shear_compression});  // Fn_b = 3600 N
    CAPTURE(c.angle_deg, c.extra);
    pair_rig rig(p, 0.0);
    const double d = ramp_normal(rig, c.extra);
    const double un = 2 * radius - d;
    const double fn_b = bond_fn(rig, un);
    REQUIRE(fn_b == Approx(-N.kn * c.extra).margin(1e-6));
    const double R_sb = N.R_sb(fn_b), R_rb = N.R_rb(fn_b);
    // Per step the point (Fs_b/R_sb, |M_b|/R_rb) advances 1/200.5 along the chosen direction:
    // du_s = R_sb cos(a) / (200.5 ks_b) by orbiting, dtheta = R_rb sin(a) / (200.5 km_b) by
    // counter-rotation. The ellipse is crossed between k = 200 (radius 0.9975) and 201 (1.0025).
    const double a = c.angle_deg * 3.14159265358979323846 / 180.0;
    const double dus = R_sb * std::cos(a) / (200.5 * N.ks);
    const double dtheta = R_rb * std::sin(a) / (200.5 * N.km);
    const double w = dtheta / (2 * fixed_dt);
    double phi = 0, e = 0;
    for (int k = 1; k <= 200; ++k) {
        phi += dus / d;
        rig.step_orbit(d, phi, dus, w, -w);
        REQUIRE(rig.state() == bond_state::intact);
        REQUIRE(rig.fs_b() == Approx(N.ks * k * dus).epsilon(1e-8));
        REQUIRE(rig.m_b() == Approx(-N.km * k * dtheta).epsilon(1e-8));
        e = std::pow(rig.fs_b() / R_sb, 2) + std::pow(rig.m_b() / R_rb, 2);
        REQUIRE(e == Approx(std::pow(k / 200.5, 2)).epsilon(1e-7));
    }
    CHECK(e < 1.0);
    CHECK(e > 0.99);
    phi += dus / d;
    rig.step_orbit(d, phi, dus, w, -w);
    const auto& log = rig.sim().bonds();
    REQUIRE(log.events.size() == 1);
    CHECK(log.events[0].mode == c.mode);
    CHECK(log.broken[std::size_t(c.mode)] == 1);
    CHECK(rig.state() == (fn_b > 0 ? bond_state::debris : bond_state::none));
}

TEST_CASE("normal and shear-moment failure in the same step record the normal mode", "[bond][failure]") {
    const auto p = round_bond();
    const auto N = numbers(p, 0.0);
    pair_rig rig(p, 0.0);
    // Pre-shear to Fs_b = 0.5 R_sb(0) at Fn_b = 0 in 100 orbit steps.
    const double d = rig.d0();
    const double dus = 0.5 * N.R_sb(0.0) / (100 * N.ks);
    double phi = 0;
    for (int k = 1; k <= 100; ++k) {
        phi += dus / d;
        rig.step_orbit(d, phi, dus);
    }
    REQUIRE(rig.state() == bond_state::intact);
    REQUIRE(rig.fs_b() == Approx(0.5 * N.R_sb(0.0)).epsilon(1e-8));

    SECTION("tension and shear: mode tension") {
        // One step to un_b = -1.2 R_tb / kn_b (Fn_b = -18000 N < -R_tb) with a shear increment that
        // takes the trial Fs_b to 1.5 R_sb(0), far outside the envelope at any Fn_b >= -R_tb.
        const double jump = (1.5 * N.R_sb(0.0) - rig.fs_b()) / N.ks;  // du_s of this step
        phi += jump / d;
        rig.step_orbit(d + 1.2 * N.R_tb / N.kn, phi, jump);
        const auto& log = rig.sim().bonds();
        REQUIRE(log.events.size() == 1);
        CHECK(log.events[0].mode == bond_failure::tension);
        CHECK(log.broken[std::size_t(bond_failure::tension)] == 1);
        CHECK(log.broken[std::size_t(bond_failure::shear_tension)] == 0);
        CHECK(rig.state() == bond_state::none);
    }
    SECTION("compression and shear: mode compression") {
        // un_b = 1.2 R_cb / kn_b (Fn_b = 21600 N > R_cb) and a trial Fs_b = 1.2 mu_b R_cb = 10800 N,
        // beyond R_sb at the clamped Fn_b = R_cb, which is mu_b R_cb = 9000 N: (b) fails as well.
        const double fs_trial = 1.2 * N.mu_b * N.R_cb;
        REQUIRE(fs_trial > N.R_sb(N.R_cb));
        const double jump = (fs_trial - rig.fs_b()) / N.ks;
        phi += jump / d;
        rig.step_orbit(d - 1.2 * N.R_cb / N.kn, phi, jump);
        const auto& log = rig.sim().bonds();
        REQUIRE(log.events.size() == 1);
        CHECK(log.events[0].mode == bond_failure::compression);
        CHECK(log.broken[std::size_t(bond_failure::compression)] == 1);
        CHECK(log.broken[std::size_t(bond_failure::shear_compression)] == 0);
        CHECK(rig.state() == bond_state::debris);
        // The debris caps the shear at once: mu_b Fn_b = 0.5 * 21600 = 10800 N (= the trial here).
        CHECK(std::abs(rig.fs_b()) <= N.mu_b * 1.2 * N.R_cb * (1 + 1e-9));
    }
}
