// Eq. 7: hydrate saturation from bond areas.
#include <cmath>
#include <numbers>
#include <vector>

#include <catch2/catch.hpp>

#include "mhbs/hydrate/saturation.hpp"
#include "hydrate/check_invalid.hpp"

TEST_CASE("Eq. 7 bond area by hand", "[hydrate][saturation]") {
    // beta_b = 1: 2 - 2 asin(1/2) - sqrt(3/4) = 2 - pi/3 - sqrt(3)/2 = 0.0867770 (times r^2).
    const double k1 = 2.0 - std::numbers::pi / 3.0 - std::sqrt(3.0) / 2.0;
    CHECK(k1 == Approx(0.086777045).epsilon(1e-8));
    CHECK(mhbs::bond_hydrate_area(1.0, 1.0) == Approx(k1).epsilon(1e-14));
    CHECK(mhbs::bond_hydrate_area(3e-3, 1.0) == Approx(9e-6 * k1).epsilon(1e-14));
    // beta_b -> 2: the strip is 2r x 2r and the discs fill two half discs: 4 - pi.
    CHECK(mhbs::bond_hydrate_area(1.0, 2.0 - 1e-12) == Approx(4.0 - std::numbers::pi).epsilon(1e-5));
    // Small beta_b: the gap between two circles is ~ y^2 / r wide, so the area ~ 2 (B/2)^3 / (3 r^2)
    // = beta_b^3 / 12 r^2.
    CHECK(mhbs::bond_hydrate_area(1.0, 1e-2) == Approx(1e-6 / 12).epsilon(1e-3));
}

TEST_CASE("Eq. 7 saturation of three bonds", "[hydrate][saturation]") {
    // r = 3, 4, 3.5 mm, beta_b = 1: sum r^2 = (9 + 16 + 12.25) mm^2 = 37.25e-6 m^2, area =
    // 37.25e-6 * 0.0867770 = 3.23244e-6 m^2; with V_v = 1e-5 m^2: S = 0.323244 + 0.264 = 0.587244.
    const std::vector<double> radii{3e-3, 4e-3, 3.5e-3};
    const double k1 = 2.0 - std::numbers::pi / 3.0 - std::sqrt(3.0) / 2.0;
    CHECK(mhbs::hydrate_saturation(radii, 1.0, 1e-5) == Approx(37.25e-6 * k1 / 1e-5 + 0.264).epsilon(1e-13));
    CHECK(mhbs::hydrate_saturation(radii, 1.0, 1e-5) == Approx(0.587244).epsilon(1e-6));
    // No bonds: only the spec's constant remains.
    CHECK(mhbs::hydrate_saturation({}, 1.0, 1e-5) == 0.264);
}

TEST_CASE("Eq. 7 inputs are validated", "[hydrate][saturation][validation]") {
    const std::vector<double> radii{3e-3};
    CHECK_INVALID(mhbs::hydrate_saturation(radii, 0.0, 1e-5), "beta_b");
    CHECK_INVALID(mhbs::hydrate_saturation(radii, 2.0, 1e-5), "beta_b");
    CHECK_INVALID(mhbs::hydrate_saturation(radii, -1.0, 1e-5), "beta_b");
    CHECK_INVALID(mhbs::bond_hydrate_area(3e-3, 2.5), "beta_b");
    CHECK_INVALID(mhbs::hydrate_saturation(radii, 1.0, 0.0), "void area V_v");
    CHECK_INVALID(mhbs::bond_hydrate_area(-1e-3, 1.0), "common radius r");
}
