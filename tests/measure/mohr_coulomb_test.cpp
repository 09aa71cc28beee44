// Mohr-Coulomb fit: synthetic failure states of known c and phi are recovered to 1e-9.
#include <catch2/catch.hpp>

#include <vector>

#include "mhbs/core/error.hpp"
#include "mhbs/measure/mohr_coulomb.hpp"

namespace m = mhbs::measure;

TEST_CASE("synthetic Mohr circles of known c and phi are recovered exactly", "[measure][envelope]") {
    for (auto [c, phi] : {std::pair{1.2e6, 31.0}, std::pair{0.0, 24.5}, std::pair{3.4e5, 42.0}}) {
        std::vector<double> s1, s3;
        for (double confining : {0.5e6, 1.0e6, 2.0e6}) {
            s3.push_back(confining);
            s1.push_back(m::failure_sigma_1(c, phi, confining));
        }
        const auto f = m::fit_mohr_coulomb(s1, s3);
        CHECK(f.phi_deg == Approx(phi).epsilon(1e-12).margin(1e-9));
        CHECK(std::abs(f.cohesion - c) <= 1e-9 * std::max(1.0, c));  // relative 1e-9 (absolute when c = 0)
        CHECK(f.r_squared == Approx(1.0).epsilon(1e-12));
        CHECK(f.points == 3);
    }
}

TEST_CASE("a scattered envelope has R^2 below 1; bad input is refused", "[measure][envelope]") {
    const std::vector<double> s3{0.5e6, 1e6, 2e6, 1.5e6};
    std::vector<double> s1;
    for (double v : s3) s1.push_back(m::failure_sigma_1(1e6, 30, v));
    s1[3] *= 1.05;
    const auto f = m::fit_mohr_coulomb(s1, s3);
    CHECK(f.r_squared < 1.0);
    CHECK(f.r_squared > 0.9);
    CHECK(f.phi_deg == Approx(30).margin(3));
    CHECK_THROWS_AS(m::fit_mohr_coulomb(std::vector<double>{1e6}, std::vector<double>{0.5e6}), mhbs::invalid_parameter);
    // t = s: slope 1, sin(phi) = 1 is not an angle of friction.
    CHECK_THROWS_AS(m::fit_mohr_coulomb(std::vector<double>{2e6, 4e6}, std::vector<double>{0, 0}),
                    mhbs::invalid_parameter);
    CHECK_THROWS_AS(m::fit_mohr_coulomb(std::vector<double>{2e6, 2e6}, std::vector<double>{1e6, 1e6}),
                    mhbs::invalid_parameter);
}
