// Eq. 12: regions, phase distance under both policies, equilibrium curve, input checks.
#include <cmath>
#include <initializer_list>
#include <limits>

#include <catch2/catch.hpp>

#include "mhbs/hydrate/phase_distance.hpp"
#include "hydrate/check_invalid.hpp"

using mhbs::paper_phase;
using mhbs::phase_region;
using mhbs::signed_phase;

static_assert(mhbs::PhasePolicy<paper_phase>);
static_assert(mhbs::PhasePolicy<signed_phase>);
static_assert(!mhbs::PhasePolicy<int>);

namespace {

// Region boundaries at temperature T, solved from the region conditions of Eq. 12 for P (Pa).
double boundary_I_II(double T) { return (0.9881 - 0.083894 * T / 243.0) * 1e6; }
double boundary_II_III(double T) { return (1079.5990 - 17.8560 * T / 243.0) / 414.8010 * 1e6; }

template <class Phase>
double jump_at(double T, double P_boundary) {
    // Step 1e-9 relative to either side of the boundary: far above rounding, far below any slope.
    return Phase::distance(T, P_boundary * (1.0 + 1e-9)) - Phase::distance(T, P_boundary * (1.0 - 1e-9));
}

}  // namespace

TEST_CASE("Eq. 12 regions of the check states", "[hydrate][phase]") {
    // Every row of the spec's check table is region III (P* above 2.6027 - 0.043047 T*).
    for (const double T : {274.0, 278.0, 283.0})
        for (const double P : {5e6, 10e6, 20e6}) CHECK(mhbs::phase_region_at(T, P) == phase_region::III);
    // 274 K: I below P* = 0.9881 - 0.083894 * 274/243 = 0.8935, II below 2.5542.
    CHECK(mhbs::phase_region_at(274.0, 0.5e6) == phase_region::I);
    CHECK(mhbs::phase_region_at(274.0, 2.0e6) == phase_region::II);
    CHECK(mhbs::to_string(phase_region::II) == "II");
}

TEST_CASE("Eq. 12 phase distance at 274 K / 5 MPa", "[hydrate][phase]") {
    // Region III: v = (426.7615 * 274/243 - 5 - 484.9765) / 426.7627 = -0.020555; L = |v| = -v.
    const double v = (426.7615 * 274.0 / 243.0 - 5.0 - 484.9765) / 426.7627;
    CHECK(mhbs::phase_distance<paper_phase>(274.0, 5e6) == Approx(-v).epsilon(1e-14));
    CHECK(mhbs::phase_distance<signed_phase>(274.0, 5e6) == Approx(-v).epsilon(1e-14));
    CHECK(-v == Approx(0.020555).epsilon(1e-4));
    // Region I (274 K, 0.5 MPa): L = 2 - sqrt((T* + 0.989)^2 + (P* - 1.0711)^2), same in both.
    const double t = 274.0 / 243.0;
    const double L1 = 2.0 - std::hypot(t + 0.9890, 0.5 - 1.0711);
    CHECK(mhbs::phase_distance<paper_phase>(274.0, 0.5e6) == Approx(L1).epsilon(1e-14));
    CHECK(mhbs::phase_distance<signed_phase>(274.0, 0.5e6) == Approx(L1).epsilon(1e-14));
}

TEST_CASE("signed L is continuous across the I/II and II/III boundaries", "[hydrate][phase]") {
    // The three pieces of the fit meet within ~3e-6 in L; the check asks for 1e-3.
    for (const double T : {200.0, 230.0, 250.0, 274.0, 283.0, 300.0, 330.0}) {
        INFO("T = " << T);
        const double p12 = boundary_I_II(T);
        const double p23 = boundary_II_III(T);
        REQUIRE(mhbs::phase_region_at(T, p12 * (1 - 1e-9)) == phase_region::I);
        REQUIRE(mhbs::phase_region_at(T, p12 * (1 + 1e-9)) == phase_region::II);
        REQUIRE(mhbs::phase_region_at(T, p23 * (1 - 1e-9)) == phase_region::II);
        REQUIRE(mhbs::phase_region_at(T, p23 * (1 + 1e-9)) == phase_region::III);
        CHECK(std::abs(jump_at<signed_phase>(T, p12)) < 1e-3);
        CHECK(std::abs(jump_at<signed_phase>(T, p23)) < 1e-3);
        // II and III are both |v| under paper, so paper is continuous there too.
        CHECK(std::abs(jump_at<paper_phase>(T, p23)) < 1e-3);
    }
}

TEST_CASE("paper L is continuous at I/II only where hydrate is stable", "[hydrate][phase]") {
    // 200 K: signed L = +0.18 at the boundary, so |v| = -v there and paper equals signed.
    CHECK(std::abs(jump_at<paper_phase>(200.0, boundary_I_II(200.0))) < 1e-3);
    // 274 K: signed L = -0.124 at the boundary; region I keeps the sign, region II takes |v|, so
    // paper jumps by 2 * 0.124. This jump is where the paper sigma_t of 274 K / 5 MPa sits.
    const double signed_L = signed_phase::distance(274.0, boundary_I_II(274.0) * (1 - 1e-9));
    CHECK(jump_at<paper_phase>(274.0, boundary_I_II(274.0)) == Approx(-2.0 * signed_L).epsilon(1e-4));
}

TEST_CASE("signed L changes sign across each region's line, paper does not", "[hydrate][phase]") {
    // Points on the line of each region, from its closed form: I at 0.5 MPa (circle),
    // II at 2 MPa (T* = (2 + 11.0636)/11.9198), III at 10 MPa (T* = (10 + 484.9765)/426.7615).
    struct line_point {
        double P;
        double T_eq;
        phase_region region;
    };
    const line_point points[] = {
        {0.5e6, (std::sqrt(4.0 - (0.5 - 1.0711) * (0.5 - 1.0711)) - 0.9890) * 243.0, phase_region::I},
        {2e6, (2.0 + 11.0636) / 11.9198 * 243.0, phase_region::II},
        {10e6, (10.0 + 484.9765) / 426.7615 * 243.0, phase_region::III},
    };
    for (const auto& q : points) {
        INFO("P = " << q.P << ", T_eq = " << q.T_eq);
        REQUIRE(mhbs::phase_region_at(q.T_eq, q.P) == q.region);
        CHECK(mhbs::equilibrium_temperature(q.P) == Approx(q.T_eq).epsilon(1e-12));
        CHECK(std::abs(signed_phase::distance(q.T_eq, q.P)) < 1e-12);
        // Colder is stable (L > 0), warmer dissociates (L < 0).
        CHECK(mhbs::phase_distance<signed_phase>(q.T_eq - 0.5, q.P) > 0.0);
        CHECK(mhbs::phase_distance<signed_phase>(q.T_eq + 0.5, q.P) < 0.0);
        const double warm = mhbs::phase_distance<paper_phase>(q.T_eq + 0.5, q.P);
        if (q.region == phase_region::I)
            CHECK(warm < 0.0);  // region I is signed in both policies
        else
            CHECK(warm == Approx(-signed_phase::distance(q.T_eq + 0.5, q.P)));  // |v|
        CHECK(mhbs::phase_distance<paper_phase>(q.T_eq - 0.5, q.P) ==
              mhbs::phase_distance<signed_phase>(q.T_eq - 0.5, q.P));
    }
}

TEST_CASE("equilibrium temperature at 10 MPa and the inverse pair", "[hydrate][phase]") {
    // Region III line: T* = (10 + 484.9765) / 426.7615 -> 281.842 K; 283 K is 1.158 K beyond.
    CHECK(mhbs::equilibrium_temperature(10e6) == Approx(281.84194).epsilon(1e-7));
    // P_eq(274 K) on the region II line: P* = 11.9198 * 274/243 - 11.0636 = 2.37683.
    CHECK(mhbs::equilibrium_pressure(274.0) == Approx((11.9198 * 274.0 / 243.0 - 11.0636) * 1e6).epsilon(1e-14));
    for (double T = 200.0; T <= 330.0; T += 2.5) {
        INFO("T = " << T);
        const double P = mhbs::equilibrium_pressure(T);
        CHECK(std::abs(signed_phase::distance(T, P)) < 1e-12);
        CHECK(mhbs::equilibrium_temperature(P) == Approx(T).epsilon(1e-10));
        // The bisection fallback finds the same points as the closed forms.
        CHECK(mhbs::detail::equilibrium_pressure_bisect(T) == Approx(P).epsilon(1e-10));
        CHECK(mhbs::detail::equilibrium_temperature_bisect(P) == Approx(T).epsilon(1e-10));
    }
    // At P = 0 the equilibrium lies below the fit's domain (circle: T* = sqrt(4 - 1.0711^2) - 0.989).
    CHECK(mhbs::equilibrium_temperature(0.0) == Approx((std::sqrt(4.0 - 1.0711 * 1.0711) - 0.989) * 243.0));
}

TEST_CASE("phase inputs outside the fit's domain are refused", "[hydrate][phase][validation]") {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    // A temperature in Celsius is the likely mistake below 200 K.
    CHECK_INVALID(mhbs::phase_distance<signed_phase>(10.0, 5e6), "temperature T");
    CHECK_INVALID(mhbs::phase_distance<signed_phase>(10.0, 5e6), "Celsius");
    CHECK_INVALID(mhbs::phase_distance<signed_phase>(199.99, 5e6), "temperature T");
    CHECK_INVALID(mhbs::phase_distance<signed_phase>(330.01, 5e6), "temperature T");
    CHECK_INVALID(mhbs::phase_distance<signed_phase>(nan, 5e6), "temperature T");
    CHECK_INVALID(mhbs::phase_region_at(350.0, 5e6), "temperature T");
    CHECK_INVALID(mhbs::equilibrium_pressure(150.0), "temperature T");
    CHECK_INVALID(mhbs::phase_distance<paper_phase>(274.0, -1.0), "sigma_w");
    CHECK_INVALID(mhbs::phase_distance<paper_phase>(274.0, 100e6 + 1.0), "sigma_w");
    CHECK_INVALID(mhbs::phase_distance<paper_phase>(274.0, nan), "sigma_w");
    CHECK_INVALID(mhbs::phase_region_at(274.0, -1.0), "sigma_w");
    CHECK_INVALID(mhbs::equilibrium_temperature(2e8), "sigma_w");
    // The ends of the domain are valid.
    CHECK_NOTHROW(mhbs::phase_distance<paper_phase>(200.0, 0.0));
    CHECK_NOTHROW(mhbs::phase_distance<paper_phase>(330.0, 100e6));
}
