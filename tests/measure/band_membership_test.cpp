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
