// Shear-band detection on synthetic fields of known angle and thickness: one band, two crossing
// bands, profiles of different shapes, noise, and the band type.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "mhbs/measure/shear_band.hpp"

namespace m = mhbs::measure;

namespace {

constexpr double pi = std::numbers::pi;

enum class shape { top_hat, gaussian };

struct synthetic_band {
    double px, py;        // a point on the centre line
    double angle_deg;     // direction from +x
    double fwhm;          // thickness (full width at half maximum)
    shape profile = shape::top_hat;
    double amplitude = 1;
    double t_min = -1e9, t_max = 1e9;  // extent along the line from (px, py)
};

double band_value(const synthetic_band& b, double x, double y) {
    const double a = b.angle_deg * pi / 180, ux = std::cos(a), uy = std::sin(a);
    const double t = (x - b.px) * ux + (y - b.py) * uy, d = -(x - b.px) * uy + (y - b.py) * ux;
    if (t < b.t_min || t > b.t_max) return 0;
    if (b.profile == shape::top_hat) return std::abs(d) < 0.5 * b.fwhm ? b.amplitude : 0.0;
    const double sigma = b.fwhm / (2 * std::sqrt(2 * std::log(2.0)));
    return b.amplitude * std::exp(-0.5 * d * d / (sigma * sigma));
}

/// A 400 x 800 mm specimen on a 5 mm grid (80 x 160 cells); D50 = 7.6 mm.
m::scalar_field synthetic(const std::vector<synthetic_band>& bands, double noise = 0, std::uint64_t seed = 1) {
    const auto g = m::grid_layout::covering(0, 0, 0.4, 0.8, 0.005, 0.01);
    auto f = m::make_field(g);
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u(-1, 1);
    for (int iy = 0; iy < g.ny; ++iy)
        for (int ix = 0; ix < g.nx; ++ix) {
            double v = 0.1;  // background
            for (const auto& b : bands) v = std::max(v, 0.1 + band_value(b, g.cx(ix), g.cy(iy)));
            f.at(ix, iy) = v + noise * u(rng);
        }
    return f;
}

double angle_error(double found, double expected) {
    double d = std::fmod(std::abs(found - expected), 180.0);
    return std::min(d, 180 - d);
}

const m::band* closest(const m::band_analysis& a, double angle) {
    const m::band* best = nullptr;
    for (const auto& b : a.bands)
        if (!best || angle_error(b.angle_deg, angle) < angle_error(best->angle_deg, angle)) best = &b;
    return best;
}

}  // namespace

TEST_CASE("one band of known angle and thickness is recovered", "[measure][band]") {
    const double d50 = 0.0076;
    m::band_options o;
    o.d50 = d50;
    o.max_bands = 1;
    struct example {
        double angle, fwhm;
        shape s;
        double noise;
    };
    const std::vector<example> cases{{55, 0.03, shape::top_hat, 0},    {55, 0.03, shape::gaussian, 0},
                                     {62.5, 0.045, shape::gaussian, 0.05}, {121, 0.025, shape::top_hat, 0.05},
                                     {48, 0.06, shape::gaussian, 0.08},  {90, 0.03, shape::top_hat, 0},
                                     {137.3, 0.02, shape::top_hat, 0.02}};
    for (const auto& c : cases) {
        const auto f = synthetic({{0.2, 0.4, c.angle, c.fwhm, c.s}}, c.noise);
        const auto a = m::detect_bands(f, o);
        REQUIRE(a.bands.size() == 1);
        const auto& b = a.bands[0];
        const double ea = angle_error(b.angle_deg, c.angle), et = std::abs(b.thickness - c.fwhm) / c.fwhm;
        INFO("angle " << c.angle << " found " << b.angle_deg << " (error " << ea << " deg), thickness " << c.fwhm
                      << " found " << b.thickness << " (error " << 100 * et << " %)");
        CHECK(ea < 1.0);
        CHECK(et < 0.10);
        CHECK(b.thickness_d50 == Approx(b.thickness / d50));
        CHECK(b.inclination_deg == Approx(c.angle <= 90 ? c.angle : 180 - c.angle).margin(1.0));
    }
}

TEST_CASE("two crossing bands are both recovered", "[measure][band]") {
    m::band_options o;
    o.d50 = 0.0076;
    struct example {
        double a1, w1, a2, w2;
        shape s;
        double noise, amp2;
    };
    const std::vector<example> cases{{55, 0.03, 125, 0.04, shape::top_hat, 0, 1},
                                     {58, 0.035, 122, 0.03, shape::gaussian, 0.05, 0.8},
                                     {50, 0.025, 133, 0.05, shape::gaussian, 0.03, 0.6}};
    for (const auto& c : cases) {
        const auto f = synthetic({{0.2, 0.4, c.a1, c.w1, c.s}, {0.2, 0.35, c.a2, c.w2, c.s, c.amp2}}, c.noise, 3);
        const auto a = m::detect_bands(f, o);
        REQUIRE(a.bands.size() == 2);
        for (auto [angle, w] : {std::pair{c.a1, c.w1}, std::pair{c.a2, c.w2}}) {
            const auto* b = closest(a, angle);
            const double ea = angle_error(b->angle_deg, angle), et = std::abs(b->thickness - w) / w;
            INFO("angle " << angle << " found " << b->angle_deg << " (error " << ea << " deg), thickness " << w
                          << " found " << b->thickness << " (error " << 100 * et << " %)");
            CHECK(ea < 1.0);
            CHECK(et < 0.10);
        }
        CHECK(angle_error(a.bands[0].angle_deg, a.bands[1].angle_deg) > 30);
    }
}

TEST_CASE("a field without a second band reports one band; a flat field none", "[measure][band]") {
    const auto one = m::detect_bands(synthetic({{0.2, 0.4, 60, 0.03, shape::gaussian}}, 0.03, 9));
    CHECK(one.bands.size() == 1);
    const auto none = m::detect_bands(synthetic({}, 0.0));
    CHECK(none.bands.empty());
    CHECK(none.type == 0);
}

TEST_CASE("band type from where the bands end", "[measure][band]") {
    // Type 1: two bands from the lower platen (an X whose lower legs reach y = 0): lines through
    // (0.2, 0.1) at 60 and 120 degrees reach the bottom at x = 0.2 -+ 0.058.
    {
        const auto f = synthetic({{0.2, 0.1, 60, 0.03, shape::top_hat, 1, -0.2, 0.8},
                                  {0.2, 0.1, 120, 0.03, shape::top_hat, 1, -0.2, 0.8}});
        const auto a = m::detect_bands(f);
        REQUIRE(a.bands.size() == 2);
        CHECK(a.bands[0].reaches_bottom);
        CHECK(a.bands[1].reaches_bottom);
        CHECK(a.type == 1);
    }
    // Type 2: one band from the top platen to the right side.
    {
        const auto f = synthetic({{0.1, 0.8, -55 + 180, 0.03, shape::gaussian, 1, -1, 0}});
        const auto a = m::detect_bands(f);
        REQUIRE(a.bands.size() >= 1);
        CHECK(a.bands[0].reaches_top);
        CHECK_FALSE(a.bands[0].reaches_bottom);
        CHECK(a.type == 2);
    }
    // Type 3: a band across mid-height from side to side.
    {
        const auto f = synthetic({{0.2, 0.4, 35, 0.03, shape::top_hat}});
        const auto a = m::detect_bands(f);
        REQUIRE(a.bands.size() == 1);
        CHECK_FALSE(a.bands[0].reaches_bottom);
        CHECK_FALSE(a.bands[0].reaches_top);
        CHECK(a.type == 3);
    }
}
