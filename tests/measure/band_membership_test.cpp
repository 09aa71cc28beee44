// Points inside a shear band (measure/band_membership.hpp).
#include <catch2/catch.hpp>

#include "mhbs/measure/band_membership.hpp"

namespace m = mhbs::measure;

namespace {
m::band band_from(double x0, double y0, double x1, double y1, double thickness) {
    m::band b;
    b.start_x = x0;
    b.start_y = y0;
    b.end_x = x1;
    b.end_y = y1;
    b.thickness = thickness;
    return b;
}
}  // namespace

TEST_CASE("a point is inside a band within half its thickness of the centre line", "[measure][band]") {
    // A 45-degree band from (0, 0) to (1, 1), 0.1 m thick: the centre line is y = x.
    m::band b = band_from(0, 0, 1, 1, 0.1);
    // (0.5, 0.5 + h): perpendicular distance h / sqrt(2). h = 0.07 -> 0.0495 <= 0.05 inside;
    // h = 0.072 -> 0.0509 outside.
    CHECK(m::inside_band(b, 0.5, 0.57));
    CHECK_FALSE(m::inside_band(b, 0.5, 0.572));
    CHECK(m::inside_band(b, 0.5, 0.43));
    // Along the line: beyond the end by more than half the thickness is outside.
    CHECK(m::inside_band(b, 1.03, 1.03));   // 0.042 past the end
    CHECK_FALSE(m::inside_band(b, 1.1, 1.1));  // 0.141 past the end
    // A band without thickness holds nothing.
    b.thickness = 0;
    CHECK_FALSE(m::inside_band(b, 0.5, 0.5));
}

TEST_CASE("breakage inside bands counts only the bonds broken after a state", "[measure][band]") {
    const m::band horizontal = band_from(0, 0.5, 1, 0.5, 0.2);  // 0.4 <= y <= 0.6
    // Five failures in order; the first two happened before the reference state.
    const std::vector<m::broken_bond> broken{{0.5, 0.5, 1}, {0.5, 0.9, 2}, {0.2, 0.45, 3}, {0.8, 0.1, 4}, {0.9, 0.59, 4}};
    const auto s = m::breakage_inside_bands(broken, 2, {horizontal});
    CHECK(s.total == 3);
    CHECK(s.inside == 2);  // (0.2, 0.45) and (0.9, 0.59); (0.8, 0.1) is outside
    CHECK(s.fraction() == Approx(2.0 / 3.0));
    // A second band catches the third: inside any band counts once.
    const m::band low = band_from(0, 0.1, 1, 0.1, 0.2);
    CHECK(m::breakage_inside_bands(broken, 2, {horizontal, low}).inside == 3);
    CHECK(m::breakage_inside_bands(broken, 2, {horizontal, horizontal}).inside == 2);
    CHECK(m::breakage_inside_bands(broken, 5, {horizontal}).fraction() == 0.0);
}

TEST_CASE("the share of points inside bands: what uniform breakage would put there", "[measure][band]") {
    // A 10 x 10 grid of points at (i + 0.5) / 10, i = 0..9, in the unit square; a horizontal band
    // from (0, 0.5) to (1, 0.5), 0.2 m thick, holds the rows at y = 0.45 and 0.55 (distance 0.05
    // <= 0.1) but not those at 0.35 and 0.65 (0.15): 20 of 100 points, its area share 0.2.
    std::vector<double> x, y;
    for (int i = 0; i < 10; ++i)
        for (int j = 0; j < 10; ++j) {
            x.push_back((i + 0.5) / 10);
            y.push_back((j + 0.5) / 10);
        }
    const m::band horizontal = band_from(0, 0.5, 1, 0.5, 0.2);
    const auto s = m::points_inside_bands(x, y, {horizontal});
    CHECK(s.total == 100);
    CHECK(s.inside == 20);
    CHECK(s.fraction() == Approx(0.2));
    // A vertical band x in [0.4, 0.6] overlaps it in 4 points: 20 + 20 - 4 = 36 inside either.
    CHECK(m::points_inside_bands(x, y, {horizontal, band_from(0.5, 0, 0.5, 1, 0.2)}).inside == 36);
    CHECK(m::points_inside_bands(x, y, {}).inside == 0);
    CHECK(m::points_inside_bands({}, {}, {horizontal}).fraction() == 0.0);
}

TEST_CASE("one band geometry: a strip with round ends, and the outline drawn from it", "[measure][band]") {
    // Horizontal band from (0, 0.5) to (1, 0.5), 0.2 m thick (h = 0.1).
    const m::band b = band_from(0, 0.5, 1, 0.5, 0.2);
    CHECK(m::distance_to_band(b, 0.3, 0.58) == Approx(0.08).epsilon(1e-12));   // beside the segment
    CHECK(m::distance_to_band(b, 1.06, 0.58) == Approx(0.1).epsilon(1e-12));   // from the end: hypot(0.06, 0.08)
    // Past the end, a corner of the square strip is outside the round end: (1.09, 0.59) is
    // hypot(0.09, 0.09) = 0.127 > 0.1 from the end point.
    CHECK(m::inside_band(b, 1.05, 0.58));  // hypot(0.05, 0.08) = 0.094
    CHECK_FALSE(m::inside_band(b, 1.09, 0.59));
    CHECK(m::inside_bands({band_from(0, 0, 1, 0, 0.2), b}, 0.5, 0.45));
    CHECK_FALSE(m::inside_bands({band_from(0, 0, 1, 0, 0.2), b}, 0.5, 0.25));
    // Outline: edges 0.1 either side of the centre line (the normal of a left-to-right band is +y).
    const auto o = m::band_edges(b);
    REQUIRE(o);
    CHECK(o->lower.y0 == Approx(0.4).epsilon(1e-12));
    CHECK(o->upper.y1 == Approx(0.6).epsilon(1e-12));
    CHECK(o->centre.x1 == 1.0);
    CHECK(o->centre.y0 == 0.5);
    CHECK_FALSE(m::band_edges(band_from(0.5, 0.5, 0.5, 0.5, 0.2)));  // no extent, nothing to draw
}
