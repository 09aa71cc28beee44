// Evolution inside and outside a shear band (measure/band_evolution.hpp) on synthetic frame series
// whose void ratio and pure rotation are known in closed form, circle placement beside a band, and
// the refusal of bad input.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstddef>
#include <numbers>
#include <vector>

#include "mhbs/measure/band_evolution.hpp"

namespace m = mhbs::measure;

namespace {

constexpr double r = 1e-3;  // disc radius (m)
constexpr int columns = 60, half_rows = 45, band_rows = 14;

/// A square lattice of discs of radius r, columns at x = r + 2 r a, rows m = -45..45. Rows with
/// |m| <= 14 form a horizontal band whose vertical spacing is stretched to 2 r s (a dilating band);
/// the rows outside keep spacing 2 r and move apart rigidly. Band discs carry rotation `spin`.
m::disc_state dilated_lattice(double s, double spin) {
    m::disc_state d;
    for (int row = -half_rows; row <= half_rows; ++row) {
        const int a = std::abs(row);
        const double y_abs = a <= band_rows ? 2 * r * s * a : 2 * r * s * band_rows + 2 * r * (a - band_rows);
        for (int col = 0; col < columns; ++col) {
            d.x.push_back(r + 2 * r * col);
            d.y.push_back(row < 0 ? -y_abs : y_abs);
            d.r.push_back(r);
            d.rotation.push_back(a <= band_rows ? spin : 0.0);
        }
    }
    return d;
}

constexpr double stretch_per_frame = 0.05, spin_per_frame = 0.02, eps_per_frame = 0.01;
constexpr int frame_count = 5;

std::vector<m::disc_frame> dilating_series() {
    std::vector<m::disc_frame> frames;
    for (int f = 0; f < frame_count; ++f)
        frames.push_back({eps_per_frame * f, dilated_lattice(1 + stretch_per_frame * f, spin_per_frame * f)});
    return frames;
}

}  // namespace

TEST_CASE("band evolution recovers void ratio and Omega of a dilating, spinning band", "[measure][band_evolution]") {
    // Derivation. A square lattice of discs of radius r with spacings a_x by a_y has one disc per
    // cell a_x a_y, so n = 1 - pi r^2 / (a_x a_y) and e = n / (1 - n) = a_x a_y / (pi r^2) - 1.
    // Inside the band a_x = 2 r, a_y = 2 r s: e_in = 4 s / pi - 1 (0.2732 at s = 1, 0.5279 at
    // s = 1.2). Outside a_y = 2 r: e_out = 4 / pi - 1 = 0.2732 for ever. A circle of radius 16 r
    // samples the lattice with a discrepancy of its area integral (the cells its rim cuts): computed
    // at most 0.9 % of e for these five stretches, so the tolerance is 1.5 %. The outside circles
    // follow their discs, which only translate, so they see the same configuration each frame.
    //
    // Omega: in the band every disc turns by w = 0.02 rad per frame; its contacts in the circle are
    // the horizontal pairs (vertical neighbours are a gap 2 r (s - 1) >= 1 % of 2 r apart from frame
    // 1 on, no geometric contact), whose branch vectors do not turn. Per interval each contributes
    // ((w - 0) r + (w - 0) r) / r = 2 w, so Omega = 2 w f at frame f. Outside nothing spins and the
    // rows only translate: Omega = 0.
    const auto frames = dilating_series();
    const std::size_t reference = frame_count - 1;  // circles placed at the last frame, like state E
    const double s_ref = 1 + stretch_per_frame * reference;
    const double y_out = 2 * r * s_ref * band_rows + 2 * r * 16;  // row 30 at the reference frame
    const std::vector<m::evolution_circle> circles{
        {{60 * r, 0.0, 16 * r}, true}, {{60 * r, y_out, 16 * r}, false}, {{60 * r, -y_out, 16 * r}, false}};
    const auto rows = m::band_evolution(frames, reference, circles);
    REQUIRE(rows.size() == frames.size() * circles.size());

    const double e_out = 4 / std::numbers::pi - 1;
    double first_outside = 0;
    for (const auto& p : rows) {
        const int f = int(std::lround(p.eps_a / eps_per_frame));
        const double s = 1 + stretch_per_frame * f;
        INFO("frame " << f << " circle " << p.circle);
        CHECK(p.r == 16 * r);
        if (p.inside) {
            CHECK(p.void_ratio == Approx(4 * s / std::numbers::pi - 1).epsilon(0.015));
            CHECK(p.omega == Approx(2 * spin_per_frame * f).margin(1e-12));
            CHECK(p.y == Approx(0).margin(1e-12));  // the band's discs are symmetric about y = 0
            if (f > 0) CHECK(p.contacts > 100);
        } else {
            CHECK(p.void_ratio == Approx(e_out).epsilon(0.015));
            if (p.circle == 1 && f == 0) first_outside = p.void_ratio;
            // Same configuration up to rounding of the mean displacement (1e-17 m); a disc tangent to
            // the rim turns that into sqrt-sized changes of its lens area, hence 1e-6, not 1e-12.
            if (p.circle == 1) CHECK(p.void_ratio == Approx(first_outside).epsilon(1e-6));
            CHECK(p.omega == Approx(0).margin(1e-12));
            // The outside rows move by 2 r (s - s_ref) band_rows; the circle moves with them.
            const double shift = 2 * r * (s - s_ref) * band_rows;
            CHECK(std::abs(p.y) == Approx(y_out + shift).epsilon(1e-12));
        }
    }
    // The void ratio inside rose by (4 / pi) (1.2 - 1) = 0.255; outside it stayed.
    const auto& last_in = rows[rows.size() - 3];
    CHECK(last_in.void_ratio - rows[0].void_ratio == Approx(4 / std::numbers::pi * 0.2).epsilon(0.03));
}

TEST_CASE("a rigid rotation of the whole assembly gives no pure rotation", "[measure][band_evolution]") {
    // Rotating every centre by W about the origin and adding W to every disc's rotation turns each
    // branch vector by W too: theta = Delta rot - Delta alpha = 0 for every contact (spec section 9).
    std::vector<m::disc_frame> frames;
    const double W = 0.03;
    for (int f = 0; f < 4; ++f) {
        auto d = dilated_lattice(1.0, 0.0);
        const double c = std::cos(W * f), s = std::sin(W * f);
        for (std::size_t k = 0; k < d.size(); ++k) {
            const double x = d.x[k] - 60 * r, y = d.y[k];
            d.x[k] = c * x - s * y;
            d.y[k] = s * x + c * y;
            d.rotation[k] = W * f;
        }
        frames.push_back({0.01 * f, d});
    }
    const auto rows = m::band_evolution(frames, 0, {{{0, 0, 16 * r}, true}, {{0, 50 * r, 12 * r}, false}});
    for (const auto& p : rows) {
        CHECK(p.omega == Approx(0).margin(1e-12));
        if (p.eps_a > 0) CHECK(p.contacts > 0);  // Omega = 0 from contacts, not from an empty circle
    }
    // The outside circle's centre turned with its discs: (0, 50 r) rotated by 3 W.
    CHECK(rows.back().x == Approx(-50 * r * std::sin(3 * W)).margin(0.02 * r));
    CHECK(rows.back().y == Approx(50 * r * std::cos(3 * W)).margin(0.02 * r));
}

TEST_CASE("circles are placed on a band and clear of it beside it", "[measure][band_evolution]") {
    const auto frames = dilating_series();
    const auto& ref = frames.back().discs;
    const double d50 = 2 * r;
    const auto outline = m::outline_of(ref, d50);
    // A band inclined at 60 degrees through the middle of the lattice, 8 d50 thick.
    m::band b;
    b.thickness = 8 * d50;
    b.start_x = 60 * r - 50 * r * std::cos(std::numbers::pi / 3);
    b.start_y = -50 * r * std::sin(std::numbers::pi / 3);
    b.end_x = 60 * r + 50 * r * std::cos(std::numbers::pi / 3);
    b.end_y = 50 * r * std::sin(std::numbers::pi / 3);
    m::circle_placement cp;
    cp.per_band = 3;
    cp.d50 = d50;
    const auto circles = m::place_circles({b}, outline, cp);
    int inside = 0, outside = 0;
    for (const auto& c : circles) {
        const double R = c.circle.radius;
        CHECK(R == Approx(3 * d50));  // half the thickness (4 d50) clamped to [2, 3] d50
        CHECK(outline.inside_area(c.circle) >= 0.98 * c.circle.area());
        const double dist = m::distance_to_band(b, c.circle.x, c.circle.y);
        if (c.inside) {
            ++inside;
            CHECK(dist == Approx(0).margin(1e-12));
            CHECK(m::inside_bands({b}, c.circle.x, c.circle.y));
        } else {
            ++outside;
            CHECK(dist >= 0.5 * b.thickness + R - 1e-12);  // the circle does not reach into the strip
            CHECK(dist <= 0.5 * b.thickness + R + 0.5 * d50 + 2 * d50);  // and stays near its target
            CHECK_FALSE(m::inside_bands({b}, c.circle.x, c.circle.y));
        }
    }
    CHECK(inside == 3);
    CHECK(outside == 3);
    // Outside circles do not overlap each other.
    for (std::size_t a = 0; a < circles.size(); ++a)
        for (std::size_t c = a + 1; c < circles.size(); ++c)
            if (!circles[a].inside && !circles[c].inside)
                CHECK(std::hypot(circles[a].circle.x - circles[c].circle.x, circles[a].circle.y - circles[c].circle.y) >=
                      2 * circles[a].circle.radius - 1e-12);
    CHECK(m::place_circles({}, outline, cp).empty());
}

TEST_CASE("band evolution refuses bad input with the value and the valid range", "[measure][band_evolution]") {
    auto frames = dilating_series();
    const std::vector<m::evolution_circle> one{{{60 * r, 0, 16 * r}, true}};
    CHECK_THROWS_AS(m::band_evolution({}, 0, one), mhbs::invalid_parameter);
    try {
        (void)m::band_evolution(frames, 7, one);
        FAIL("no exception");
    } catch (const mhbs::invalid_parameter& e) {
        CHECK(std::string(e.what()).find("[0, 4]") != std::string::npos);
    }
    CHECK_THROWS_AS(m::band_evolution(frames, 0, {{{60 * r, 0, 0.0}, true}}), mhbs::invalid_parameter);
    CHECK_THROWS_AS(m::band_evolution(frames, 0, {{{1.0, 1.0, r}, true}}), mhbs::invalid_parameter);  // holds no disc
    frames[2].discs.x.pop_back();
    CHECK_THROWS_AS(m::band_evolution(frames, 0, one), mhbs::invalid_parameter);
    m::circle_placement cp;  // d50 not set
    CHECK_THROWS_AS(m::place_circles({m::band{}}, m::specimen_outline{}, cp), mhbs::invalid_parameter);
}
