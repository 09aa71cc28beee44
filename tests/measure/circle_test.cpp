// Measurement circles: exact lens areas, lattice porosity, coordination, hydrostatic stress, APR.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>
#include <random>

#include "measure/measure_support.hpp"
#include "mhbs/measure/average_stress.hpp"
#include "mhbs/measure/circle_porosity.hpp"
#include "mhbs/measure/coordination.hpp"
#include "mhbs/measure/pure_rotation.hpp"

using namespace measure_test;
namespace m = mhbs::measure;
constexpr double pi = std::numbers::pi;

TEST_CASE("circle intersection area: limits and the equal-circle lens", "[measure][porosity]") {
    CHECK(m::circle_intersection_area(3.0, 1.0, 2.0) == 0.0);               // touching from outside
    CHECK(m::circle_intersection_area(0.5, 1.0, 2.0) == Approx(pi));        // small one inside
    CHECK(m::circle_intersection_area(1.0, 1.0, 2.0) == Approx(pi));        // internally tangent
    // Equal circles of radius r at distance d: 2 r^2 acos(d / 2r) - (d/2) sqrt(4 r^2 - d^2).
    for (double d : {0.1, 0.7, 1.0, 1.5, 1.99}) {
        const double expected = 2 * std::acos(d / 2) - 0.5 * d * std::sqrt(4 - d * d);
        CHECK(m::circle_intersection_area(d, 1.0, 1.0) == Approx(expected).epsilon(1e-9));
    }
    // Against a Monte Carlo estimate for unequal circles (r = 1, R = 1.7, d = 1.9).
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    long hits = 0;
    const long n = 400000;
    for (long k = 0; k < n; ++k) {
        const double x = u(rng), y = u(rng);
        if (x * x + y * y <= 1 && (x - 1.9) * (x - 1.9) + y * y <= 1.7 * 1.7) ++hits;
    }
    CHECK(m::circle_intersection_area(1.9, 1.0, 1.7) == Approx(4.0 * double(hits) / double(n)).epsilon(0.01));
}

TEST_CASE("square and hexagonal packings give the analytic porosity", "[measure][porosity]") {
    // A circle of radius R = 25 r over a periodic packing: with exact lens areas the error is the
    // lattice-point discrepancy of an area integral, under 1 % of n here (0.7 % at worst, R = 20 r centred on a disc) (checked at several
    // circle centres, lattice orientations and radii).
    const double r = 0.004;
    const auto sq = square_lattice(70, r);
    const auto hx = hexagonal_lattice(40, r);
    const double n_square = 1 - pi / 4;                        // 0.2146
    const double n_hex = 1 - pi / (2 * std::sqrt(3.0));        // 0.0931
    for (double R : {20 * r, 25 * r, 31.3 * r})
        for (double ox : {0.0, 0.37 * r, 1.1 * r}) {
            const m::measurement_circle c{ox, 0.6 * ox, R};
            const auto ps = m::circle_porosity(c, sq);
            const auto ph = m::circle_porosity(c, hx);
            INFO("R/r = " << R / r << ", offset " << ox / r << " r: square n = " << ps.porosity << ", hex n = "
                          << ph.porosity);
            CHECK(ps.porosity == Approx(n_square).epsilon(0.01));
            CHECK(ph.porosity == Approx(n_hex).epsilon(0.01));
            CHECK(ps.void_ratio == Approx(ps.porosity / (1 - ps.porosity)));
        }
    // Rotated lattice, same porosity.
    const auto sq_rot = square_lattice(70, r, 0.3);
    CHECK(m::circle_porosity(m::measurement_circle{0.001, 0.002, 25 * r}, sq_rot).porosity ==
          Approx(n_square).epsilon(0.005));
}

TEST_CASE("coordination number of lattices and the force-carrying rule", "[measure][coordination]") {
    const double r = 0.004;
    auto hx = hexagonal_lattice(15, r);
    auto c = touching_pairs(hx, 2.01 * r);
    set_forces(c, hx, 10.0);
    const m::measurement_circle circle{0, 0, 8 * r};
    const auto z = m::coordination_number(circle, hx, c);
    CHECK(z.discs > 40);
    CHECK(z.number == Approx(6.0));
    // A contact without force does not count.
    for (std::size_t k = 0; k < c.size(); ++k) c.fn[k] = c.fs[k] = 0;
    CHECK(m::coordination_number(circle, hx, c).number == 0.0);

    auto sq = square_lattice(20, r);
    auto cs = touching_pairs(sq, 2.01 * r);
    set_forces(cs, sq, 5.0);
    CHECK(m::coordination_number(circle, sq, cs).number == Approx(4.0));
}

TEST_CASE("principal stresses and direction of a rotated tensor", "[measure][stress]") {
    const double s1 = 3e6, s3 = 1e6;
    for (double deg : {0.0, 25.0, 60.0, 90.0, -40.0}) {
        const double a = deg * pi / 180, c = std::cos(a), s = std::sin(a);
        const m::stress_tensor t{s1 * c * c + s3 * s * s, (s1 - s3) * c * s, (s1 - s3) * c * s,
                                 s1 * s * s + s3 * c * c};
        const auto p = m::principal(t);
        CHECK(p.sigma_1 == Approx(s1));
        CHECK(p.sigma_3 == Approx(s3));
        const double expected = deg == -90 ? 90 : deg;
        CHECK(p.angle_deg == Approx(expected).margin(1e-9));
    }
}

TEST_CASE("hydrostatically loaded hexagonal assembly: sigma_xx = sigma_yy = p, no shear", "[measure][stress]") {
    // A touching hexagonal lattice under pressure p: each disc has 6 contacts at 60 degrees, each
    // carrying normal force F. Per disc, sum_c (x_c - x_p) (x) F = -r F sum n n^T = -3 r F I, and a
    // disc stands for the hexagonal cell 2 sqrt(3) r^2, so sigma = 3 r F / (2 sqrt(3) r^2) and the
    // force that equilibrates p is F = 2 p r / sqrt(3) = p d / sqrt(3) (d = 2r, unit thickness).
    const double r = 0.004, p = 1.0e6;
    const double F = 2 * p * r / std::sqrt(3.0);
    for (double angle : {0.0, 0.21, 0.7}) {
        auto hx = hexagonal_lattice(40, r, angle);
        auto c = touching_pairs(hx, 2.01 * r);
        set_forces(c, hx, F);
        for (double R : {0.08, 0.06}) {
            const auto s = m::average_stress(m::measurement_circle{0.0013, -0.0021, R}, hx, c);
            INFO("angle " << angle << ", R = " << R << ": sxx = " << s.sigma.xx << ", syy = " << s.sigma.yy
                          << ", sxy = " << s.sigma.xy);
            CHECK(s.sigma.xx == Approx(p).epsilon(0.02));
            CHECK(s.sigma.yy == Approx(p).epsilon(0.02));
            CHECK(std::abs(s.sigma.xy) < 1e-3 * p);
            CHECK(std::abs(s.sigma.yx) < 1e-3 * p);
            CHECK(s.principal.sigma_1 == Approx(p).epsilon(0.02));
            CHECK(s.principal.sigma_3 == Approx(p).epsilon(0.02));
        }
    }
    // Tension (a bonded assembly pulled) comes out negative.
    auto hx = hexagonal_lattice(30, r);
    auto c = touching_pairs(hx, 2.01 * r);
    set_forces(c, hx, -F);
    const auto s = m::average_stress(m::measurement_circle{0, 0, 0.06}, hx, c);
    CHECK(s.sigma.xx == Approx(-p).epsilon(0.02));
}

TEST_CASE("square assembly under biaxial load recovers both stresses", "[measure][stress]") {
    // Square lattice, horizontal contacts carry Fx, vertical Fy: per disc sum = -r (2 Fx ex ex +
    // 2 Fy ey ey), cell 4 r^2, so sigma_xx = Fx / (2 r), sigma_yy = Fy / (2 r).
    const double r = 0.004, sx = 2e6, sy = 0.5e6;
    auto sq = square_lattice(50, r);
    auto c = touching_pairs(sq, 2.01 * r);
    set_forces(c, sq, 1.0);
    for (std::size_t k = 0; k < c.size(); ++k) {
        const bool horizontal = std::abs(sq.y[c.j[k]] - sq.y[c.i[k]]) < 1e-9;
        const double f = horizontal ? sx * 2 * r : sy * 2 * r;
        c.fn[k] = f;
        c.fx[k] *= f;
        c.fy[k] *= f;
    }
    const auto s = m::average_stress(m::measurement_circle{0.0007, 0.0011, 0.07}, sq, c);
    CHECK(s.sigma.xx == Approx(sx).epsilon(0.02));
    CHECK(s.sigma.yy == Approx(sy).epsilon(0.02));
    CHECK(s.principal.sigma_1 == Approx(sx).epsilon(0.02));
    CHECK(s.principal.angle_deg == Approx(0).margin(1e-6));
}

namespace {

store random_assembly(std::uint64_t seed) {
    // A loose random arrangement of unequal discs; contacts are all pairs within reach.
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    store p;
    for (int a = 0; a < 20; ++a)
        for (int b = 0; b < 20; ++b)
            p.add(0.008 * a + 0.001 * u(rng), 0.008 * b + 0.001 * u(rng), 0.003 + 0.0008 * u(rng), 2600);
    return p;
}

}  // namespace

TEST_CASE("rigid rotation of the assembly gives APR = 0", "[measure][rotation]") {
    auto p = random_assembly(3);
    auto c = touching_pairs(p, 0.0095);
    set_forces(c, p, 1.0, 0.3);
    const double W = 0.37, cx = 0.05, cy = 0.09, Vx = 0.02, Vy = -0.01;  // any centre, plus a translation
    for (std::size_t q = 0; q < p.size(); ++q) {
        p.vx[q] = Vx - W * (p.y[q] - cy);
        p.vy[q] = Vy + W * (p.x[q] - cx);
        p.w[q] = W;
    }
    const auto a = m::average_pure_rotation_rate(m::measurement_circle{0.08, 0.08, 0.05}, p, c);
    CHECK(a.contacts > 50);
    CHECK(std::abs(a.apr) < 1e-12);
}

TEST_CASE("uniform spin with fixed centres gives APR = 2 w; a sign flip flips APR", "[measure][rotation]") {
    // theta_p = w (alpha_dot = 0), so each contact gives (w r1 + w r2) / ((r1 + r2) / 2) = 2 w,
    // whatever the radii.
    auto p = random_assembly(5);
    auto c = touching_pairs(p, 0.0095);
    set_forces(c, p, 1.0);
    const double w = 1.3;
    for (std::size_t q = 0; q < p.size(); ++q) p.w[q] = w;
    const m::measurement_circle circle{0.08, 0.08, 0.05};
    CHECK(m::average_pure_rotation_rate(circle, p, c).apr == Approx(2 * w));
    for (std::size_t q = 0; q < p.size(); ++q) p.w[q] = -w;
    CHECK(m::average_pure_rotation_rate(circle, p, c).apr == Approx(-2 * w));
    // Gear-like counter-rotation of equal discs at a contact: theta_1 r + theta_2 r = 0.
    CHECK(m::contact_pure_rotation(1, 0, 0, 0, 2.0, -2.0, 1, 1) == Approx(0).margin(1e-15));
}

TEST_CASE("Omega integrates APR over time", "[measure][rotation]") {
    m::pure_rotation_value omega;
    // APR = 2 t from 0 to 3: integral 9 (trapezoid exact for a linear rate).
    for (int k = 0; k <= 30; ++k) omega.sample(0.1 * k, 0.2 * k);
    CHECK(omega.value() == Approx(9.0));
    m::pure_rotation_value steps;
    for (int k = 0; k < 100; ++k) steps.add(0.5, 0.01);
    CHECK(steps.value() == Approx(0.5));
}

TEST_CASE("one void-ratio convention: over the area that holds the discs, none without solid", "[measure][porosity]") {
    // Solid 0.25 m^2 over 1 m^2: n = 0.75, e = 0.75 / 0.25 = 3.
    const auto full = m::porosity_from_solid(0.25, 1.0);
    CHECK(full.porosity == 0.75);
    CHECK(full.void_ratio == 3.0);
    // The same solid in a circle half outside the specimen, over its 0.5 m^2 inside: n = 0.5, e = 1.
    const auto clipped = m::porosity_from_solid(0.25, 0.5);
    CHECK(clipped.porosity == 0.5);
    CHECK(clipped.void_ratio == 1.0);
    // No solid: n = 1 and no void ratio (NaN: "no data" in fields and pictures), not infinity.
    const auto empty = m::porosity_from_solid(0.0, 1.0);
    CHECK(empty.porosity == 1.0);
    CHECK(std::isnan(empty.void_ratio));
}
