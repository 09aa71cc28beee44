// Cross-band profiles (band_profile.hpp): cells binned by their distance to the band's centre line,
// the stress tensor turned into the band frame.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

#include "mhbs/measure/band_profile.hpp"

namespace m = mhbs::measure;

TEST_CASE("a band profile bins cells by distance to the centre line and turns the stress into its frame",
          "[measure][band]") {
    // 0.4 x 0.8 m of 5 mm cells; a 45-degree band through the centre, 40 mm thick, with void ratio
    // 0.3 inside and 0.2 outside. Uniform stress sigma_xx = 1, sigma_yy = 3, sigma_xy = 0 MPa. In the
    // band frame t = (1, 1)/sqrt2, n = (-1, 1)/sqrt2:
    //   sigma_nn = (1 + 3)/2 = 2, sigma_tt = (1 + 3)/2 = 2, sigma_nt = (-1 + 3)/2 = 1 MPa,
    // and sigma_1 points along y (90 deg).
    const auto g = m::grid_layout::covering(0, 0, 0.4, 0.8, 0.005, 0.01);
    m::field_set f(g);
    m::band b;
    b.angle_deg = 45;
    b.cx = 0.2;
    b.cy = 0.4;
    b.length = 0.5;
    const double s = 1 / std::numbers::sqrt2;
    for (std::size_t k = 0; k < g.size(); ++k) {
        const double dx = g.cx(g.ix(k)) - b.cx, dy = g.cy(g.iy(k)) - b.cy;
        const double across = -s * dx + s * dy;
        f.void_ratio[k] = std::abs(across) < 0.02 ? 0.3 : 0.2;
        f.sigma_xx[k] = 1e6;
        f.sigma_yy[k] = 3e6;
        f.sigma_xy[k] = 0;
    }
    const double bin = 0.01;
    const auto p = m::band_profile(f, nullptr, b, bin, 0.06);
    REQUIRE(p.size() == 12);
    for (const auto& o : p) {
        INFO("offset " << o.offset);
        REQUIRE(o.cells > 0);
        // Bins inside |offset| < 0.02 m are wholly in the band, the others wholly outside.
        CHECK(o.void_ratio == Approx(std::abs(o.offset) < 0.02 ? 0.3 : 0.2));
        CHECK(o.sigma_nn == Approx(2e6));
        CHECK(o.sigma_tt == Approx(2e6));
        CHECK(o.sigma_nt == Approx(1e6));
        CHECK(o.sigma_1_angle_deg == Approx(90));
        CHECK(std::isnan(o.shear_strain));  // no deformation field given
    }
    CHECK(p.front().offset == Approx(-0.055));
    CHECK(p.back().offset == Approx(0.055));
    // Only the middle 80 % of the extent counts: a band of length 0 takes no cell.
    b.length = 0;
    for (const auto& o : m::band_profile(f, nullptr, b, bin, 0.06)) CHECK(o.cells == 0);
}
