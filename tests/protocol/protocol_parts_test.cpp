// The parts the biaxial protocol is made of, each on hand-computed values: the initial-yield rule
// (state A), the boundary contract both side-boundary models satisfy, the containment check, and the
// quasi-static check over seeds.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

#include "mhbs/boundary/concepts.hpp"
#include "mhbs/boundary/flexible_membrane.hpp"
#include "mhbs/boundary/rigid_walls.hpp"
#include "mhbs/boundary/servo_walls.hpp"
#include "mhbs/protocol/biaxial_protocol.hpp"
#include "mhbs/protocol/initial_yield.hpp"
#include "mhbs/measure/residual_strength.hpp"
#include "mhbs/protocol/seed_check.hpp"

static_assert(mhbs::boundary::BiaxialBoundary<mhbs::boundary::flexible_membrane>);
static_assert(mhbs::boundary::BiaxialBoundary<mhbs::boundary::servo_walls>);
// Plain walls have no stress-controlled sides: the protocol refuses them at compile time.
static_assert(!mhbs::boundary::BiaxialBoundary<mhbs::boundary::rigid_walls>);

TEST_CASE("initial yield is the first row past the early interval whose secant modulus is below 70 %",
          "[protocol][yield]") {
    // Early interval 0.1 % strain. Rows (eps_a, q in Pa) and their secant q / eps_a:
    //   (0.0005, 500) 1e6, (0.001, 1000) 1e6 -> initial modulus 1e6 (largest in the early interval)
    //   (0.002, 1500) 7.5e5 >= 7e5: not yet
    //   (0.003, 2000) 6.67e5 < 7e5: yield here
    //   (0.004, 2100) 5.25e5: already found, not reported again
    mhbs::protocol::initial_yield a(0.001);
    CHECK_FALSE(a.add(0.0005, 500));
    CHECK_FALSE(a.add(0.001, 1000));
    CHECK(a.initial_modulus() == Approx(1e6).epsilon(1e-12));
    CHECK_FALSE(a.add(0.002, 1500));
    CHECK_FALSE(a.found());
    CHECK(a.add(0.003, 2000));
    CHECK(a.found());
    CHECK_FALSE(a.add(0.004, 2100));
}

TEST_CASE("initial yield: a row inside the early interval never yields, and a rising modulus raises the bar",
          "[protocol][yield]") {
    // Inside the interval the secant can drop (a start-up wiggle) without counting: (0.0004, 400) 1e6,
    // then (0.0008, 400) 5e5 is still early. The bar is 0.7 x 1e6 = 7e5, and (0.0012, 900) has
    // 7.5e5: no yield; (0.0016, 1100) has 6.875e5: yield.
    mhbs::protocol::initial_yield a(0.001);
    CHECK_FALSE(a.add(0.0004, 400));
    CHECK_FALSE(a.add(0.0008, 400));
    CHECK(a.initial_modulus() == Approx(1e6).epsilon(1e-12));
    CHECK_FALSE(a.add(0.0012, 900));
    CHECK(a.add(0.0016, 1100));
    // A specimen whose curve never bends never yields; q = 0 rows (eps_a = 0) are ignored.
    mhbs::protocol::initial_yield straight(0.001);
    CHECK_FALSE(straight.add(0.0, 0.0));
    for (int k = 1; k <= 50; ++k) CHECK_FALSE(straight.add(0.0002 * k, 2e8 * 0.0002 * k));
    CHECK_FALSE(straight.found());
}

TEST_CASE("a row whose specimen left its boundary stops the run and names the row", "[protocol][membrane]") {
    using mhbs::protocol::detail::check_contained;
    mhbs::protocol::biaxial_sample m;
    m.step = 1683772;
    m.eps_a = 0.1198;
    m.q = -116572.7;
    m.sigma_3 = 1.088e6;
    // The burst run of the study (500 discs, 274 K, 5 MPa, 2 MPa): one row before, held.
    m.eps_v = 0.023;
    CHECK_NOTHROW(check_contained(m, 2e6));
    m.eps_v = -0.5;  // the bound itself is still held
    CHECK_NOTHROW(check_contained(m, 2e6));
    m.eps_v = 0.5000001;
    CHECK_THROWS_AS(check_contained(m, 2e6), mhbs::simulation_error);
    m.eps_v = 2.5582e25;  // the row that burst
    CHECK_THROWS_WITH(check_contained(m, 2e6), Catch::Matchers::StartsWith("step 1683772: the specimen left its "
                                                                           "boundary at eps_a = 11.98 %: volume "
                                                                           "strain 2.56e+25"));
    CHECK_THROWS_WITH(check_contained(m, 2e6), Catch::Matchers::Contains("measured sigma_3 = 1.088e+06 Pa against 2e+06 Pa"));
    m.eps_v = 0.01;
    m.q = std::numeric_limits<double>::quiet_NaN();
    CHECK_THROWS_AS(check_contained(m, 2e6), mhbs::simulation_error);
    m.q = 1e6;
    m.eps_v = std::numeric_limits<double>::infinity();
    CHECK_THROWS_AS(check_contained(m, 2e6), mhbs::simulation_error);
}

namespace {
/// A halving whose peaks, residuals (Pa) and broken shares are given.
mhbs::protocol::halving_result pair_of(double peak, double peak_half, double residual, double residual_half,
                                       double broken_1, double broken_1_half) {
    mhbs::protocol::halving_result h;
    h.peak_fast = peak, h.peak_slow = peak_half;
    h.residual_fast = residual, h.residual_slow = residual_half;
    h.broken_fast = {broken_1, NAN};
    h.broken_slow = {broken_1_half, NAN};
    return h;
}
}  // namespace

TEST_CASE("the check over seeds judges the change of the seed means and gives its standard error",
          "[protocol][rate]") {
    using mhbs::protocol::seed_check;
    // Two specimens whose residuals swap: 1.2 against 1.0 MPa, then 0.8 against 1.0 MPa. Each pair
    // alone moves by 20 % (fails the 10 % bound); the means are 1.0 and 1.0: change 0. Paired
    // differences +0.2 and -0.2 MPa: mean 0, sample sd sqrt((0.04 + 0.04) / 1) = 0.2828, standard
    // error 0.2828 / sqrt(2) = 0.2 MPa, 20 % of the half's mean 1.0 MPa: not resolved (2 x 20 > 10).
    // Peaks 2.0 / 1.9 and 2.25 / 2.1 MPa: means 2.125 and 2.0, change 0.125 / 2.0 = 6.25 %: fails;
    // differences 0.1 and 0.15: sd 0.035355, standard error 0.025 MPa = 1.25 % (resolved).
    // Broken at 1 %: 0.30 / 0.28 and 0.40 / 0.36: means 0.35 / 0.32, change 0.03 (3 points, passes);
    // differences 0.02 and 0.04: mean 0.03, sd sqrt(2 x 0.01^2) = 0.014142, standard error 0.01.
    const auto r = seed_check({pair_of(2.0e6, 1.9e6, 1.2e6, 1.0e6, 0.30, 0.28), pair_of(2.25e6, 2.1e6, 0.8e6, 1.0e6, 0.40, 0.36)});
    CHECK(r.seeds == 2);
    CHECK(r.residual.mean == Approx(1.0e6));
    CHECK(r.residual.mean_half == Approx(1.0e6));
    CHECK(r.residual.change == Approx(0.0).margin(1e-12));
    CHECK(r.residual.standard_error == Approx(0.2));
    CHECK(r.residual.per_seed[0] == Approx(0.2));
    CHECK(r.residual.per_seed[1] == Approx(-0.2));
    CHECK(r.residual.passes());
    CHECK_FALSE(r.residual.resolved());
    CHECK(r.peak.change == Approx(0.0625));
    CHECK(r.peak.standard_error == Approx(0.0125));
    CHECK(r.peak.resolved());
    CHECK(r.broken[0].change == Approx(0.03));
    CHECK(r.broken[0].standard_error == Approx(0.01));
    CHECK(r.broken[0].passes());
    // The peak fails, so the whole check does.
    CHECK_FALSE(r.peak.passes());
    CHECK_FALSE(r.passes());
    // Broken at 5 % not reached by either pair: no value, no verdict against it.
    CHECK(std::isnan(r.broken[1].change));
    CHECK(r.broken[1].passes());

    // One pair: the plain halving's changes, no standard error.
    const auto one = seed_check({pair_of(2.0e6, 1.9e6, 1.2e6, 1.0e6, 0.30, 0.28)});
    CHECK(one.residual.change == Approx(0.2));
    CHECK(std::isnan(one.residual.standard_error));
    CHECK_FALSE(one.residual.resolved());
    CHECK_THROWS_AS(seed_check({}), mhbs::invalid_parameter);
}

TEST_CASE("the residual is the mean q over the second half of the strain, with its deviation", "[protocol][residual]") {
    // Rows every 1 % of strain to 10 %, q (kPa): 0, 3000 at the peak (1 %), then 1000 and 1400
    // alternating from 2 % (1000 at even, 1400 at odd per cent). Second half: 5-10 %, six rows
    // 1400, 1000, 1400, 1000, 1400, 1000 (5 % odd): mean 1200 kPa, every row 200 kPa off it, so the
    // population deviation is 200 kPa. The last 2 % (8, 9, 10 %) would give 1133.3: a window of
    // three teeth measures the saw, not the material.
    std::vector<mhbs::protocol::biaxial_sample> rows;
    for (int k = 0; k <= 10; ++k) {
        mhbs::protocol::biaxial_sample s;
        s.eps_a = 0.01 * k;
        s.q = k == 0 ? 0.0 : k == 1 ? 3.0e6 : (k % 2 == 0 ? 1.0e6 : 1.4e6);
        rows.push_back(s);
    }
    const auto r = mhbs::measure::residual_of(rows);
    CHECK(r.from == Approx(0.05));
    CHECK(r.to == Approx(0.10));
    CHECK(r.rows == 6);
    CHECK(r.mean == Approx(1.2e6));
    CHECK(r.standard_deviation == Approx(2.0e5));
    // Up to 6 %: the window is 3-6 % (1400, 1000, 1400, 1000): mean 1200 kPa again, four rows.
    const auto cut = mhbs::measure::residual_of(rows, 0.06);
    CHECK(cut.rows == 4);
    CHECK(cut.mean == Approx(1.2e6));
    // A row landing 1e-10 below its mark (the driver's rounding) still counts.
    rows[5].eps_a = 0.05 - 1e-10;
    CHECK(mhbs::measure::residual_of(rows).rows == 6);
    // No rows: nothing to average.
    CHECK(std::isnan(mhbs::measure::residual_of(std::vector<mhbs::protocol::biaxial_sample>{}).mean));
}
