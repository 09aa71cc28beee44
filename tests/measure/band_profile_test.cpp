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
        // On the left side only (offset 0.02 to 0.04 m), sigma_xy = 1 MPa: there
        //   sigma_nn = 2 + 2 (1)(-s)(s) = 1, sigma_tt = 2 + 2 (1)(s)(s) = 3, sigma_nt = 1 + (1)(-s^2 + s^2) = 1 MPa,
        //   sigma_1 at 0.5 atan2(2, 1 - 3) = 67.5 deg.
        f.sigma_xy[k] = across >= 0.02 && across < 0.04 ? 1e6 : 0.0;
    }
    const double bin = 0.01;
    const auto p = m::band_profile(f, nullptr, b, bin, 0.06);
    REQUIRE(p.size() == 12);
    for (const auto& o : p) {
        INFO("offset " << o.offset);
        REQUIRE(o.cells > 0);
        // Bins inside |offset| < 0.02 m are wholly in the band, the others wholly outside.
        CHECK(o.void_ratio == Approx(std::abs(o.offset) < 0.02 ? 0.3 : 0.2));
        const bool sheared = o.offset > 0.02 && o.offset < 0.04;
        CHECK(o.sigma_nn == Approx(sheared ? 1e6 : 2e6));
        CHECK(o.sigma_tt == Approx(sheared ? 3e6 : 2e6));
        CHECK(o.sigma_nt == Approx(1e6));
        CHECK(o.sigma_1_angle_deg == Approx(sheared ? 67.5 : 90));
        CHECK(std::isnan(o.shear_strain));  // no deformation field given
    }
    CHECK(p.front().offset == Approx(-0.055));
    CHECK(p.back().offset == Approx(0.055));
    // Only the middle 80 % of the extent counts (|along| <= 0.4 length): half the length, half the cells.
    auto cells = [&](double length) {
        b.length = length;
        std::size_t n = 0;
        for (const auto& o : m::band_profile(f, nullptr, b, bin, 0.06)) n += o.cells;
        return double(n);
    };
    const double full = cells(0.5);
    CHECK(full == Approx(0.8 * 0.5 * 0.12 / (0.005 * 0.005)).epsilon(0.03));  // strip area / cell area
    CHECK(cells(0.25) == Approx(0.5 * full).epsilon(0.03));
    CHECK(cells(0) == 0);
}
