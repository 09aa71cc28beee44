// The bond kernel in float and double (spec sections 3, 4): the bonded two-disc tension and shear
// paths agree with the analytic values, and with each other, to float precision.
//
// Rig: a bond across a 0.5 mm gap (l_b = 0.5 mm), so kn_b = B E / l_b = 3e-3 * 3e8 / 5e-4 = 1.8e9 N/m,
// ks_b = 1.2e9 N/m; R_tb = 15000 N, R_cb = 18000 N. The gap bond keeps un_b large (8.3 um at -R_tb):
// un_b = u_n - u_n0 is a difference of two centre distances of 6.5 mm, and float resolves a 6.5 mm
// length to 1 ulp = 4.7e-10 m. One rounding of each disc position and of the distance costs at most
// about 4e-10 m, i.e. kn_b * 4e-10 = 0.72 N = 4.8e-5 R_tb; the constant parts (radii, u_n0) are
// the same rounded numbers in u_n and u_n0 and cancel. The tolerance is 1e-4 of the resistance.
// Shear forces are sums of ks_b du_s over ~200 steps: float's 6e-8 relative rounding per step
// stays below 1.2e-5 of the sum.
#include <cmath>
#include <cstdint>
#include <type_traits>
#include <vector>

#include <catch2/catch.hpp>

#include "bond/bond_rig.hpp"

using namespace bond_test;

namespace {

constexpr double gap = 5e-4;

template <class S>
constexpr double tolerance = std::is_same_v<S, float> ? 1e-4 : 1e-9;  // relative to the resistance

struct path_result {
    std::vector<double> fn, fs;
    std::int64_t fail_step = -1;
    bond_failure mode = bond_failure::none;
};

/// Tension: disc 1 moves away by du per step with R_tb / (kn_b du) = 200.5, so the bond breaks at
/// step 201 with a 0.5-step margin (36 N) either side, far above float's 0.7 N.
template <class S>
path_result tension_path() {
    const auto p = round_bond();
    const auto N = numbers(p, gap);
    const double du = N.R_tb / (N.kn * 200.5);
    pair_rig<S> rig(p, gap);
    REQUIRE(rig.formed() == 1);
    path_result out;
    for (int k = 1; k <= 210 && out.fail_step < 0; ++k) {
        rig.step_normal(rig.d0() + k * du, du / fixed_dt);
        out.fn.push_back(rig.fn());
        if (!rig.sim().bonds().events.empty()) {
            out.fail_step = k;
            out.mode = rig.sim().bonds().events[0].mode;
        }
    }
    return out;
}

/// Shear at pre-tension Fn_b = -0.3 R_tb = -4500 N (R_sb = 9857 N): ramp out by 0.3 R_tb / kn_b in 30
/// steps, then orbit with du_s = R_sb / (ks_b 200.5) per step; (b) fails at orbit step 201.
template <class S>
path_result shear_path() {
    const auto p = round_bond();
    const auto N = numbers(p, gap);
    pair_rig<S> rig(p, gap);
    const double extra = 0.3 * N.R_tb / N.kn;
    for (int k = 1; k <= 30; ++k) rig.step_normal(rig.d0() + extra * k / 30);
    const double d = rig.d0() + extra;
    const double dus = N.R_sb(-0.3 * N.R_tb) / (N.ks * 200.5);
    path_result out;
    double phi = 0;
    for (int k = 1; k <= 210 && out.fail_step < 0; ++k) {
        phi += dus / d;
        rig.step_orbit(d, phi, dus);
        out.fn.push_back(rig.fn());
        out.fs.push_back(rig.fs_b());
        if (!rig.sim().bonds().events.empty()) {
            out.fail_step = k;
            out.mode = rig.sim().bonds().events[0].mode;
        }
    }
    return out;
}

}  // namespace

TEMPLATE_TEST_CASE("bonded pair in tension: float and double agree", "[bond][precision]", float, double) {
    const auto N = numbers(round_bond(), gap);
    REQUIRE(N.kn == Approx(1.8e9));
    const double du = N.R_tb / (N.kn * 200.5);
    const auto got = tension_path<TestType>();
    const auto ref = tension_path<double>();
    REQUIRE(got.fail_step == 201);
    CHECK(got.mode == bond_failure::tension);
    REQUIRE(ref.fail_step == got.fail_step);
    for (std::size_t k = 0; k + 1 < got.fn.size(); ++k) {
        CAPTURE(k);
        // Eq. 5a: Fn_b = -kn_b (k + 1) du, no particle part across the gap.
        REQUIRE(std::abs(got.fn[k] - (-N.kn * double(k + 1) * du)) <= tolerance<TestType> * N.R_tb);
        REQUIRE(std::abs(got.fn[k] - ref.fn[k]) <= tolerance<TestType> * N.R_tb);
    }
    CHECK(got.fn.back() == 0.0);  // deleted in the failing step
}

TEMPLATE_TEST_CASE("bonded pair in shear under tension: float and double agree", "[bond][precision]", float,
                   double) {
    const auto N = numbers(round_bond(), gap);
    const double fn_b = -0.3 * N.R_tb, R_sb = N.R_sb(fn_b);
    CHECK(R_sb == Approx(9857.0).epsilon(1e-3));
    const double dus = R_sb / (N.ks * 200.5);
    const auto got = shear_path<TestType>();
    const auto ref = shear_path<double>();
    REQUIRE(got.fail_step == 201);
    CHECK(got.mode == bond_failure::shear_tension);
    REQUIRE(ref.fail_step == got.fail_step);
    for (std::size_t k = 0; k + 1 < got.fs.size(); ++k) {
        CAPTURE(k);
        REQUIRE(std::abs(got.fn[k] - fn_b) <= tolerance<TestType> * N.R_tb);
        REQUIRE(std::abs(got.fs[k] - N.ks * double(k + 1) * dus) <= tolerance<TestType> * R_sb);  // Eq. 5b
        REQUIRE(std::abs(got.fs[k] - ref.fs[k]) <= tolerance<TestType> * R_sb);
    }
    CHECK(got.fn.back() == 0.0);
    CHECK(got.fs.back() == 0.0);
}
