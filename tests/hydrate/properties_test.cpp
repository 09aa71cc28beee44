// Eq. 11: bond properties from (T, sigma_w, rho*), the implicit sigma_t, and the paper warning.
#include <cmath>
#include <initializer_list>
#include <limits>
#include <string>
#include <string_view>
#include <vector>

#include <catch2/catch.hpp>

#include "mhbs/hydrate/properties.hpp"
#include "hydrate/check_invalid.hpp"

using mhbs::paper_phase;
using mhbs::phase_region;
using mhbs::signed_phase;

namespace {

constexpr double p_a = 101325.0;

struct check_row {
    double T, sigma_w_MPa;
    const char* policy;  // "paper", "signed" or "both"
    double L, E_MPa, sigma_c_MPa, sigma_t_MPa;
};

// The spec's check table (section 5), literally; p_a = 101325 Pa, rho* = 0.9, region III throughout.
constexpr check_row table[] = {
    {274, 5, "paper", 0.020555, 306.93, 4.9747, 4.1065},
    {274, 5, "signed", 0.020555, 306.93, 4.9747, 2.6232},
    {274, 10, "both", 0.032271, 316.24, 5.8235, 4.9784},
    {274, 20, "both", 0.055703, 334.85, 7.5212, 6.4297},
    {278, 10, "both", 0.015810, 303.16, 4.6310, 3.9589},
    {283, 10, "paper", 0.004766, 294.39, 3.8308, 4.6141},
    {283, 10, "signed", -0.004766, 0, 0, 0},
};

// Relative 1e-4 against the printed value; a printed 0 must be exactly 0.
void check_value(double computed, double expected) {
    if (expected == 0.0)
        CHECK(computed == 0.0);
    else
        CHECK(computed == Approx(expected).epsilon(1e-4));
}

void check_against(const mhbs::mh_properties& m, const check_row& row) {
    CHECK(m.region == phase_region::III);
    check_value(m.L, row.L);
    check_value(m.E / 1e6, row.E_MPa);
    check_value(m.sigma_c / 1e6, row.sigma_c_MPa);
    check_value(m.sigma_t / 1e6, row.sigma_t_MPa);
}

const auto quiet = [](std::string_view) {};

}  // namespace

TEST_CASE("Eq. 11 reproduces the spec's check table, both policies", "[hydrate][properties]") {
    mhbs::scoped_warning_sink silence{quiet};  // 283 K / 10 MPa under paper warns
    for (const auto& row : table) {
        const std::string policy = row.policy;
        INFO(row.T << " K, " << row.sigma_w_MPa << " MPa, " << policy);
        if (policy != "signed")
            check_against(mhbs::hydrate_properties<paper_phase>(row.T, row.sigma_w_MPa * 1e6, 0.9), row);
        if (policy != "paper")
            check_against(mhbs::hydrate_properties<signed_phase>(row.T, row.sigma_w_MPa * 1e6, 0.9), row);
    }
}

TEST_CASE("Eq. 11a, 11b at 274 K / 5 MPa by hand", "[hydrate][properties]") {
    // L = 0.0205552 (Eq. 12, region III); E = p_a (7840 L + 8620 * 0.9 - 4890) = 306.929 MPa,
    // sigma_c = p_a (715 L + 186 * 0.9 - 133) = 4.97475 MPa. rho* defaults to 0.9.
    const auto m = mhbs::hydrate_properties<signed_phase>(274.0, 5e6);
    const double L = (484.9765 + 5.0 - 426.7615 * 274.0 / 243.0) / 426.7627;
    CHECK(m.L == Approx(L).epsilon(1e-14));
    CHECK(m.E == Approx(p_a * (7840 * L + 8620 * 0.9 - 4890)).epsilon(1e-14));
    CHECK(m.sigma_c == Approx(p_a * (715 * L + 186 * 0.9 - 133)).epsilon(1e-14));
    CHECK(m.rho_star == 0.9);
    CHECK(m.policy == "signed");
    CHECK_FALSE(m.beyond_equilibrium);
    // 5 MPa is above P_eq(274 K) = 2.377 MPa: the state is 274 - T_eq(5 MPa) K inside.
    CHECK(m.margin_beyond_equilibrium_K < 0.0);
    CHECK(m.T_eq == Approx(mhbs::equilibrium_temperature(5e6)));
}

TEST_CASE("signed sigma_t sits at the jump: sigma_w - P_eq(T)", "[hydrate][properties]") {
    // With signed L, f(P) = 0 below P_eq(274 K) = (11.9198 * 274/243 - 11.0636) MPa = 2.37683 MPa
    // and f >= 3.49 MPa above it, while s < 2.62 MPa there: g = s - f(5 MPa - s) first reaches 0 where
    // f drops, at s = 5 MPa - P_eq.
    const auto m = mhbs::hydrate_properties<signed_phase>(274.0, 5e6);
    const double P_eq = mhbs::equilibrium_pressure(274.0);
    CHECK(P_eq == Approx((11.9198 * 274.0 / 243.0 - 11.0636) * 1e6).epsilon(1e-14));
    CHECK(m.sigma_t == Approx(5e6 - P_eq).epsilon(1e-10));
}

TEST_CASE("paper sigma_t at 274 K / 5 MPa sits at the I/II boundary", "[hydrate][properties]") {
    // Under paper, f stays positive below P_eq (|v| grows again in region II) and drops to zero only
    // in region I, where L is signed and negative at 274 K. The smallest root is where f drops:
    // P = 0.9881 - 0.083894 * 274/243 MPa = 0.893503 MPa, so sigma_t = 5 - 0.893503 = 4.106497 MPa.
    mhbs::scoped_warning_sink silence{quiet};
    const auto m = mhbs::hydrate_properties<paper_phase>(274.0, 5e6);
    CHECK(m.sigma_t == Approx(5e6 - (0.9881 - 0.083894 * 274.0 / 243.0) * 1e6).epsilon(1e-10));
}

TEST_CASE("Eq. 11c: sigma_t solves its own equation where g is continuous", "[hydrate][properties]") {
    // 274 K / 20 MPa: the root lies in region III where f is continuous, so s = f(sigma_w - s).
    const auto m = mhbs::hydrate_properties<signed_phase>(274.0, 20e6);
    const double L_t = mhbs::phase_distance<signed_phase>(274.0, 20e6 - m.sigma_t);
    CHECK(m.sigma_t == Approx(p_a * (715 * L_t + 186 * 0.9 - 133)).epsilon(1e-11));
}

TEST_CASE("Eq. 11 at and just above L = 0", "[hydrate][properties]") {
    // The density terms of Eq. 11 remain as L -> 0+: E -> p_a (8620 * 0.9 - 4890) = 2868 p_a,
    // sigma_c -> p_a (186 * 0.9 - 133) = 34.4 p_a; at L = 0 and below everything is 0.
    const double E0 = p_a * (8620 * 0.9 - 4890);
    const double s0 = p_a * (186 * 0.9 - 133);
    CHECK(mhbs::hydrate_modulus(0.0, 0.9) == 0.0);
    CHECK(mhbs::hydrate_strength(0.0, 0.9) == 0.0);
    CHECK(mhbs::hydrate_strength(-1e-300, 0.9) == 0.0);
    CHECK(mhbs::hydrate_strength(std::numeric_limits<double>::quiet_NaN(), 0.9) == 0.0);
    CHECK(mhbs::hydrate_modulus(std::numeric_limits<double>::denorm_min(), 0.9) == Approx(E0).epsilon(1e-15));
    CHECK(mhbs::hydrate_strength(std::numeric_limits<double>::denorm_min(), 0.9) == Approx(s0).epsilon(1e-15));

    // Through the full path: a state 1e-9 relative above P_eq(274 K) has L ~ 2e-10.
    const double P_eq = mhbs::equilibrium_pressure(274.0);
    const auto above = mhbs::hydrate_properties<signed_phase>(274.0, P_eq * (1 + 1e-9));
    CHECK(above.L > 0.0);
    CHECK(above.L < 1e-9);
    CHECK(above.E == Approx(E0).epsilon(1e-8));
    CHECK(above.sigma_c == Approx(s0).epsilon(1e-8));
    // sigma_t = sigma_w - P_eq = 2.4e-3 Pa: the jump is right below sigma_w.
    CHECK(std::isfinite(above.sigma_t));
    CHECK(above.sigma_t == Approx(P_eq * 1e-9).epsilon(1e-4));

    const auto below = mhbs::hydrate_properties<signed_phase>(274.0, P_eq * (1 - 1e-9));
    CHECK(below.L < 0.0);
    CHECK(below.E == 0.0);
    CHECK(below.sigma_c == 0.0);
    CHECK(below.sigma_t == 0.0);
    CHECK(below.beyond_equilibrium);
}

TEST_CASE("L <= 0 gives zero properties", "[hydrate][properties]") {
    mhbs::scoped_warning_sink silence{quiet};
    // 283 K / 10 MPa signed: L = -0.004766 (table). 300 K / 0.5 MPa: region I, L < 0 in both policies.
    for (const auto& m : {mhbs::hydrate_properties<signed_phase>(283.0, 10e6),
                          mhbs::hydrate_properties<signed_phase>(300.0, 0.5e6),
                          mhbs::hydrate_properties<paper_phase>(300.0, 0.5e6)}) {
        CHECK(m.L <= 0.0);
        CHECK(m.E == 0.0);
        CHECK(m.sigma_c == 0.0);
        CHECK(m.sigma_t == 0.0);
        CHECK(m.beyond_equilibrium);
        CHECK(m.margin_beyond_equilibrium_K > 0.0);
    }
}

TEST_CASE("sigma_w = 0 gives no hydrate and no NaN", "[hydrate][properties]") {
    // At P = 0 every T >= 200 K lies outside the region I circle: L(200 K, 0) = -0.105.
    for (const double T : {200.0, 274.0, 330.0}) {
        const auto p = mhbs::hydrate_properties<paper_phase>(T, 0.0);
        const auto s = mhbs::hydrate_properties<signed_phase>(T, 0.0);
        for (const auto& m : {p, s}) {
            CHECK(m.region == phase_region::I);
            CHECK(m.L < 0.0);
            CHECK(m.E == 0.0);
            CHECK(m.sigma_c == 0.0);
            CHECK(m.sigma_t == 0.0);
        }
    }
}

TEST_CASE("low-density hydrate: Eq. 11 clamped at zero (our choice)", "[hydrate][properties]") {
    // rho* = 0.5 and L = 1e-3: 715e-3 + 93 - 133 < 0 and 7.84 + 4310 - 4890 < 0; a negative
    // strength or modulus is not a bond, so both are clamped to 0.
    CHECK(mhbs::hydrate_strength(1e-3, 0.5) == 0.0);
    CHECK(mhbs::hydrate_modulus(1e-3, 0.5) == 0.0);
    const auto m = mhbs::hydrate_properties<signed_phase>(274.0, 5e6, 0.5);
    CHECK(m.sigma_c == 0.0);
    CHECK(m.sigma_t == 0.0);
    CHECK(m.E == 0.0);
    // rho* = 1.2 (the upper end): 34.4 p_a -> (223.2 - 133) p_a = 90.2 p_a density term.
    const auto h = mhbs::hydrate_properties<signed_phase>(274.0, 5e6, 1.2);
    CHECK(h.sigma_c == Approx(p_a * (715 * h.L + 186 * 1.2 - 133)).epsilon(1e-14));
}

TEST_CASE("a sweep of the domain gives finite, ordered properties", "[hydrate][properties]") {
    mhbs::scoped_warning_sink silence{quiet};
    for (double T = 200.0; T <= 330.0; T += 13.0) {
        for (double P = 0.0; P <= 100e6; P += 7.5e6) {
            INFO(T << " K, " << P << " Pa");
            const auto s = mhbs::hydrate_properties<signed_phase>(T, P);
            const auto p = mhbs::hydrate_properties<paper_phase>(T, P);
            for (const auto& m : {s, p}) {
                CHECK(std::isfinite(m.E));
                CHECK(std::isfinite(m.sigma_c));
                CHECK(m.sigma_t >= 0.0);
                CHECK(m.sigma_t <= P);
            }
            // Signed g is non-decreasing: sigma_t never exceeds sigma_c (s = f(P - s) <= f(P)).
            CHECK(s.sigma_t <= s.sigma_c * (1 + 1e-12));
        }
    }
}

TEST_CASE("paper policy beyond equilibrium warns once, naming the margin", "[hydrate][properties][warning]") {
    // 283 K / 10 MPa: T_eq(10 MPa) = 281.842 K, so the state is 1.158 K beyond the line.
    std::vector<std::string> messages;
    mhbs::scoped_warning_sink capture{[&](std::string_view m) { messages.emplace_back(m); }};
    mhbs::reset_warnings();
    const auto m = mhbs::hydrate_properties<paper_phase>(283.0, 10e6);
    (void)mhbs::hydrate_properties<paper_phase>(283.0, 10e6);
    (void)mhbs::hydrate_properties<paper_phase>(285.0, 12e6);  // also beyond; already warned
    REQUIRE(messages.size() == 1);
    CHECK_THAT(messages[0], Catch::Matchers::Contains("1.16 K") && Catch::Matchers::Contains("paper"));
    CHECK(m.beyond_equilibrium);
    CHECK(m.margin_beyond_equilibrium_K == Approx(283.0 - (10 + 484.9765) / 426.7615 * 243.0).epsilon(1e-10));
    CHECK(m.margin_beyond_equilibrium_K == Approx(1.158).margin(1e-3));

    // Stable states, and the signed policy (which reports no bond there), never warn.
    mhbs::reset_warnings();
    (void)mhbs::hydrate_properties<paper_phase>(274.0, 10e6);
    (void)mhbs::hydrate_properties<signed_phase>(283.0, 10e6);
    (void)mhbs::hydrate_properties<paper_phase>(300.0, 0.5e6);  // region I: paper gives L < 0 too
    CHECK(messages.size() == 1);
    mhbs::reset_warnings();
}

TEST_CASE("property inputs outside the domain are refused", "[hydrate][properties][validation]") {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    CHECK_INVALID(mhbs::hydrate_properties<paper_phase>(10.0, 5e6), "temperature T");
    CHECK_INVALID(mhbs::hydrate_properties<paper_phase>(10.0, 5e6), "Celsius");
    CHECK_INVALID(mhbs::hydrate_properties<signed_phase>(331.0, 5e6), "temperature T");
    CHECK_INVALID(mhbs::hydrate_properties<signed_phase>(274.0, -5e6), "sigma_w");
    CHECK_INVALID(mhbs::hydrate_properties<signed_phase>(274.0, 1e9), "sigma_w");
    CHECK_INVALID(mhbs::hydrate_properties<signed_phase>(274.0, 5e6, 0.0), "rho*");
    CHECK_INVALID(mhbs::hydrate_properties<signed_phase>(274.0, 5e6, -0.9), "rho*");
    CHECK_INVALID(mhbs::hydrate_properties<signed_phase>(274.0, 5e6, 1.21), "rho*");
    CHECK_INVALID(mhbs::hydrate_properties<signed_phase>(274.0, 5e6, 900.0), "rho*");
    CHECK_INVALID(mhbs::hydrate_properties<signed_phase>(274.0, 5e6, nan), "rho*");
    CHECK_NOTHROW(mhbs::hydrate_properties<signed_phase>(274.0, 5e6, 1.2));
}
