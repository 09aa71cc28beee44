// The parts the biaxial protocol is made of, each on hand-computed values: the initial-yield rule
// (state A), the boundary contract both side-boundary models satisfy, and the containment check.
#include <catch2/catch.hpp>

#include <limits>

#include "mhbs/boundary/concepts.hpp"
#include "mhbs/boundary/flexible_membrane.hpp"
#include "mhbs/boundary/rigid_walls.hpp"
#include "mhbs/boundary/servo_walls.hpp"
#include "mhbs/protocol/biaxial_protocol.hpp"
#include "mhbs/protocol/initial_yield.hpp"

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
