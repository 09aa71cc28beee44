// Eq. 9, 10: bond resistances and the fitted envelope parameters.
#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include <catch2/catch.hpp>

#include "mhbs/hydrate/envelope.hpp"
#include "hydrate/check_invalid.hpp"

namespace {

// A bond of width B = 3.8 mm with the 274 K / 5 MPa paper strengths (sigma_c = 4.9747 MPa,
// sigma_t = 4.1065 MPa) and the l_cr = 0.6 mm envelope.
constexpr double B = 3.8e-3;
constexpr double mu_b = 0.5;
const double R_cb = mhbs::compressive_resistance(B, 4.9747e6);
const double R_tb = mhbs::tensile_resistance(B, 4.1065e6);
const mhbs::envelope_parameters shape = mhbs::envelope_parameters_from_lcr(6e-4);

template <class S>
S shear(double Fn) {
    return mhbs::bond_shear_resistance<S>(S(Fn), S(R_tb), S(R_cb), S(mu_b), S(shape.g_s), S(shape.f_s));
}
template <class S>
S rolling(double Fn) {
    return mhbs::bond_rolling_resistance<S>(S(Fn), S(R_tb), S(R_cb), S(B), S(shape.g_r), S(shape.f_r));
}

}  // namespace

TEST_CASE("Eq. 10 reproduces the fitted envelope parameters", "[hydrate][envelope]") {
    // Printed fits (spec section 4) at l_cr = 0.6, 1.0, 1.5 mm. f_s, f_r and g_r agree to half a unit
    // of the last printed digit (g_r at 1.5 mm is 2.2405, a tie, hence the 1e-9 slack). g_s agrees
    // to one unit only (2.1394/1.4203/1.4595 against 2.140/1.421/1.459): the rounding of the four
    // printed Eq. 10 coefficients, not a different formula.
    struct fitted {
        double l_cr, g_s, f_s, g_r, f_r;
    };
    const fitted rows[] = {{0.6e-3, 2.140, 0.975, 3.054, 0.761},
                           {1.0e-3, 1.421, 1.181, 2.079, 1.048},
                           {1.5e-3, 1.459, 0.997, 2.241, 0.867}};
    for (const auto& r : rows) {
        INFO("l_cr = " << r.l_cr);
        const auto p = mhbs::envelope_parameters_from_lcr(r.l_cr);
        CHECK(p.f_s == Approx(r.f_s).margin(5e-4 + 1e-9));
        CHECK(p.f_r == Approx(r.f_r).margin(5e-4 + 1e-9));
        CHECK(p.g_r == Approx(r.g_r).margin(5e-4 + 1e-9));
        CHECK(p.g_s == Approx(r.g_s).margin(1e-3));
    }
    // Eq. 10 by hand at 1 mm: g_r = 3.068 - 7.347 + 6.358 = 2.079, f_r = 1/(2.719 - 3.207 + 1.442).
    const auto p = mhbs::envelope_parameters_from_lcr(1e-3);
    CHECK(p.g_r == Approx(2.079).epsilon(1e-12));
    CHECK(p.f_r == Approx(1.0 / 0.954).epsilon(1e-12));
}

TEST_CASE("Eq. 9a, 9b: R = B sigma", "[hydrate][envelope]") {
    CHECK(R_cb == Approx(3.8e-3 * 4.9747e6));  // 18.904 kN per metre of thickness
    CHECK(R_tb == Approx(3.8e-3 * 4.1065e6));
    CHECK(mhbs::tensile_resistance(2.0f, 3.0f) == 6.0f);
}

TEMPLATE_TEST_CASE("Eq. 9c, 9d at the ends of the normal range", "[hydrate][envelope]", float, double) {
    using S = TestType;
    // Fn_b = R_cb: x = 1, ln(1/x) = 0, so R_sb = mu_b R_cb and R_rb = B R_cb / 6 (r beta_b = B).
    CHECK(shear<S>(R_cb) == Approx(mu_b * R_cb).epsilon(1e-6));
    CHECK(rolling<S>(R_cb) == Approx(B * R_cb / 6).epsilon(1e-6));
    // Fn_b = -R_tb: x = 0, x (ln 1/x)^f -> 0; the clamp at the smallest normal gives ~1e-35 or less.
    CHECK(shear<S>(-R_tb) >= S(0));
    CHECK(shear<S>(-R_tb) < S(1e-30) * S(R_cb));
    CHECK(rolling<S>(-R_tb) >= S(0));
    CHECK(rolling<S>(-R_tb) < S(1e-30) * S(R_cb));
    // Approaching -R_tb the resistances fall towards 0: x = 1e-2, 1e-4, 1e-6.
    const double span = R_tb + R_cb;
    S previous_s = shear<S>(-R_tb + 1e-2 * span);
    S previous_r = rolling<S>(-R_tb + 1e-2 * span);
    for (const double x : {1e-4, 1e-6}) {
        const S s = shear<S>(-R_tb + x * span);
        const S r = rolling<S>(-R_tb + x * span);
        CHECK(s < previous_s);
        CHECK(r < previous_r);
        previous_s = s;
        previous_r = r;
    }
    // At x = 1e-6: mu_b R_cb 1e-6 (1 + g_s 13.8^f_s) is below 1e-4 mu_b R_cb.
    CHECK(previous_s < S(1e-4 * mu_b * R_cb));
}

TEST_CASE("Eq. 9c, 9d exactly at x = 1 in double", "[hydrate][envelope]") {
    // (R_cb + R_tb) / (R_cb + R_tb) is exactly 1 in IEEE arithmetic, so no rounding enters.
    CHECK(shear<double>(R_cb) == Approx(mu_b * R_cb).epsilon(1e-15));
    CHECK(rolling<double>(R_cb) == Approx(B * R_cb / 6).epsilon(1e-15));
    // A value in the middle by hand: Fn_b = 0, x = R_tb / (R_tb + R_cb).
    const double x = R_tb / (R_tb + R_cb);
    CHECK(shear<double>(0.0) ==
          Approx(mu_b * R_cb * x * (1 + shape.g_s * std::pow(std::log(1 / x), shape.f_s))).epsilon(1e-13));
    CHECK(rolling<double>(0.0) ==
          Approx(B * R_cb / 6 * x * (1 + shape.g_r * std::pow(std::log(1 / x), shape.f_r))).epsilon(1e-13));
}

TEST_CASE("envelope sweep: finite everywhere, float agrees with double", "[hydrate][envelope]") {
    // 20001 points from -R_tb to R_cb inclusive, plus points beyond each end (clamped to x in
    // [tiny, 1]); float and double agree to a few float ulps of the envelope's scale.
    constexpr int n = 20000;
    double max_s = 0.0;
    double max_r = 0.0;
    double worst_s = 0.0;
    double worst_r = 0.0;
    for (int i = -100; i <= n + 100; ++i) {
        const double Fn = i <= 0 ? -R_tb * (1.0 - 0.01 * i)                        // at and beyond -R_tb
                          : i >= n ? R_cb * (1.0 + 0.01 * (i - n))                   // at and beyond R_cb
                                   : -R_tb + (R_tb + R_cb) * (double(i) / n);
        const double sd = shear<double>(Fn);
        const double rd = rolling<double>(Fn);
        const float sf = shear<float>(Fn);
        const float rf = rolling<float>(Fn);
        REQUIRE(std::isfinite(sd));
        REQUIRE(std::isfinite(rd));
        REQUIRE(std::isfinite(sf));
        REQUIRE(std::isfinite(rf));
        REQUIRE(sd >= 0.0);
        REQUIRE(rd >= 0.0);
        max_s = std::max(max_s, sd);
        max_r = std::max(max_r, rd);
        worst_s = std::max(worst_s, std::abs(sf - sd));
        worst_r = std::max(worst_r, std::abs(rf - rd));
    }
    // Beyond R_cb x is clamped to 1: the envelope stays at its end value there.
    CHECK(shear<double>(2 * R_cb) == Approx(mu_b * R_cb));
    const double float_eps = std::numeric_limits<float>::epsilon();
    CHECK(worst_s <= 8 * float_eps * max_s);
    CHECK(worst_r <= 8 * float_eps * max_r);
}

TEMPLATE_TEST_CASE("no hydrate: R_tb + R_cb = 0 gives zero resistances, no NaN", "[hydrate][envelope]", float, double) {
    using S = TestType;
    for (const S Fn : {S(-1), S(0), S(1e3)}) {
        const S s = mhbs::bond_shear_resistance<S>(Fn, S(0), S(0), S(0.5), S(2.14), S(0.975));
        const S r = mhbs::bond_rolling_resistance<S>(Fn, S(0), S(0), S(3.8e-3), S(3.054), S(0.761));
        CHECK(s == S(0));
        CHECK(r == S(0));
    }
    // Compression-only strength (R_tb = 0): at Fn_b = 0, x = 0, the resistances vanish.
    CHECK(mhbs::bond_shear_resistance<S>(S(0), S(0), S(1e4), S(0.5), S(2.14), S(0.975)) < S(1e-30));
}

TEST_CASE("l_cr outside [0.6, 1.5] mm is refused", "[hydrate][envelope][validation]") {
    CHECK_INVALID(mhbs::envelope_parameters_from_lcr(5.9e-4), "l_cr");
    CHECK_INVALID(mhbs::envelope_parameters_from_lcr(1.51e-3), "l_cr");
    CHECK_INVALID(mhbs::envelope_parameters_from_lcr(0.0), "l_cr");
    CHECK_INVALID(mhbs::envelope_parameters_from_lcr(std::numeric_limits<double>::infinity()), "l_cr");
    // 0.6 is l_cr in millimetres: the message says so.
    CHECK_INVALID(mhbs::envelope_parameters_from_lcr(0.6), "millimetres");
    // The ends are valid, also when computed with rounding (0.6 / 1000 may miss 6e-4 by an ulp).
    CHECK_NOTHROW(mhbs::envelope_parameters_from_lcr(6e-4));
    CHECK_NOTHROW(mhbs::envelope_parameters_from_lcr(1.5e-3));
    CHECK_NOTHROW(mhbs::envelope_parameters_from_lcr(0.6 / 1000));
    CHECK_NOTHROW(mhbs::envelope_parameters_from_lcr(0.1 * 6e-3));
    CHECK_NOTHROW(mhbs::envelope_parameters_from_lcr(1.5 / 1000));
}

namespace {
// The exact shape x (1 + g (ln 1/x)^f), recovered from Eq. 9c with mu_b R_cb = 1 (R_tb = 0, so
// x = Fn_b / R_cb = Fn_b).
template <class S>
S exact_shape(S x, S g, S f) {
    return mhbs::bond_shear_resistance<S>(x, S(0), S(1), S(1), g, f);
}
}  // namespace

TEST_CASE("the log- and pow-free lower bound of the envelope shape, by hand", "[hydrate][envelope]") {
    // x = 0.5: a = 2 (1 - 0.5) / (1 + 0.5) = 2/3 (ln 2 = 0.6931 above it).
    // f = 0.975 <= 1: a^f >= min(a, 1) = 2/3, so the bound is 0.5 (1 + 2.14 * 2/3) = 1.213333;
    //   the exact shape is 0.5 (1 + 2.14 * 0.6931^0.975) = 0.5 (1 + 2.14 * 0.699528) = 1.248494.
    const double eps64 = 1.0 - 64 * std::numeric_limits<double>::epsilon();
    CHECK(mhbs::envelope_shape_lower_bound(0.5, 2.14, 0.975) == Approx(0.5 * (1 + 2.14 * 2.0 / 3.0) * eps64).epsilon(1e-15));
    CHECK(exact_shape(0.5, 2.14, 0.975) == Approx(1.248494).epsilon(1e-6));
    // f = 1.2 in (1, 2]: a^f >= max(1.2 a - 0.2, min(a, a^2)) = max(0.6, 4/9) = 0.6, so the bound
    //   is 0.5 (1 + 1.5 * 0.6) = 0.95; exact 0.5 (1 + 1.5 * 0.6931^1.2) = 0.5 (1 + 1.5 * 0.644155) = 0.983116.
    CHECK(mhbs::envelope_shape_lower_bound(0.5, 1.5, 1.2) == Approx(0.95 * eps64).epsilon(1e-15));
    CHECK(exact_shape(0.5, 1.5, 1.2) == Approx(0.983116).epsilon(1e-6));
    // f = 1.2, x = 0.9: a = 0.2 / 1.9 = 0.105263; the tangent is negative there, so min(a, a^2) =
    //   0.011080 holds: 0.9 (1 + 1.5 * 0.011080) = 0.914958.
    CHECK(mhbs::envelope_shape_lower_bound(0.9, 1.5, 1.2) == Approx(0.9 * (1 + 1.5 * (0.2 / 1.9) * (0.2 / 1.9)) * eps64).epsilon(1e-15));
    // x = 0.1: a = 1.8 / 1.1 = 1.636 > 1, so min(a, 1) = 1: 0.1 (1 + 2.14) = 0.314 (exact 0.1 (1 + 2.14 * 2.3026^0.975) = 0.5826).
    CHECK(mhbs::envelope_shape_lower_bound(0.1, 2.14, 0.975) == Approx(0.314 * eps64).epsilon(1e-15));
    // At x = 1 both are 1 (less the 64 epsilon margin); outside the shape's domain x is clamped.
    CHECK(mhbs::envelope_shape_lower_bound(1.0, 2.14, 0.975) == Approx(eps64).epsilon(1e-15));
    CHECK(mhbs::envelope_shape_lower_bound(1.7, 2.14, 0.975) == Approx(eps64).epsilon(1e-15));
    CHECK(mhbs::envelope_shape_lower_bound(-0.3, 2.14, 0.975) == 0.0);
    // An f beyond 2 or a negative g: only the trivial bound x.
    CHECK(mhbs::envelope_shape_lower_bound(0.5, 2.14, 2.5) == Approx(0.5 * eps64).epsilon(1e-15));
    CHECK(mhbs::envelope_shape_lower_bound(0.5, -1.0, 0.975) == Approx(0.5 * eps64).epsilon(1e-15));
}

TEMPLATE_TEST_CASE("the lower bound stays below the exact envelope over Eq. 10's whole l_cr range", "[hydrate][envelope]",
                   float, double) {
    using S = TestType;
    double tightest_above_04 = 1.0;
    for (int step = 0; step <= 90; ++step) {
        const auto e = mhbs::envelope_parameters_from_lcr(0.6e-3 + step * 1e-5);
        for (const auto& [g, f] : {std::pair{e.g_s, e.f_s}, std::pair{e.g_r, e.f_r}}) {
            for (int k = 0; k <= 20000; ++k) {
                // x from the smallest normal number to 1, densest near 1 (where bound and exact meet).
                const S x = k == 0 ? std::numeric_limits<S>::min() : S(1) - S(std::pow(1.0 - k / 20000.0, 3.0));
                const S lo = mhbs::envelope_shape_lower_bound(x, S(g), S(f));
                const S ex = exact_shape(x, S(g), S(f));
                REQUIRE(lo <= ex);
                REQUIRE(lo >= S(0.999) * x);  // never below the trivial bound x it replaces
                if (x >= S(0.4)) tightest_above_04 = std::min(tightest_above_04, double(lo) / double(ex));
            }
        }
    }
    // Tight where loaded bonds live (x >= 0.4: from a small tension up to R_cb): the worst case is
    // the rolling shape at l_cr = 0.6 mm (f_r = 0.761), 0.8466 near x = 0.85 (computed on the same grid).
    CHECK(tightest_above_04 > 0.84);
    CHECK(tightest_above_04 < 0.85);
}
