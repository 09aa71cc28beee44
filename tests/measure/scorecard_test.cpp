// The scorecard of spec section 10 (measure/scorecard.hpp) on hand-made runs whose envelopes and
// single-test measures are known.
#include <catch2/catch.hpp>

#include <cmath>
#include <string>
#include <vector>

#include "mhbs/measure/mohr_coulomb.hpp"
#include "mhbs/measure/scorecard.hpp"

namespace m = mhbs::measure;

namespace {

/// Three runs (0.5, 1, 2 MPa) of one seed whose peaks lie on (c, phi) and residuals on (0, phi_r).
void add_envelope(std::vector<m::scored_run>& runs, double t, double w, int seed, double c, double phi, double phi_r) {
    for (double s3 : {0.5e6, 1e6, 2e6}) {
        m::scored_run r;
        r.temperature = t;
        r.water_pressure = w;
        r.seed = seed;
        r.confining = s3;
        r.peak_q = m::failure_sigma_1(c, phi, s3) - s3;
        r.residual_q = m::failure_sigma_1(0, phi_r, s3) - s3;
        runs.push_back(r);
    }
}

const m::finding& row(const std::vector<m::finding>& f, const std::string& start) {
    for (const auto& x : f)
        if (x.source.rfind(start, 0) == 0) return x;
    FAIL("no finding starting with " << start);
    return f.front();
}

}  // namespace

TEST_CASE("the scorecard fits each condition per seed and judges the trends against the seed scatter",
          "[measure][scorecard]") {
    // 274 K / 10 MPa: seeds c = 1.0 and 1.2 MPa, phi 18 and 20 deg -> 1100 +- 100 kPa, 19 +- 1 deg.
    // 283 K / 10 MPa: c = 0.5 and 0.6 MPa -> 550 +- 50; phi 18.1 and 19.1 -> 18.6 +- 0.5.
    // Residual phi 25 everywhere, residual c 0.
    std::vector<m::scored_run> runs;
    add_envelope(runs, 274, 1e7, 1, 1.0e6, 18, 25);
    add_envelope(runs, 274, 1e7, 2, 1.2e6, 20, 25);
    add_envelope(runs, 283, 1e7, 1, 0.5e6, 18.1, 25);
    add_envelope(runs, 283, 1e7, 2, 0.6e6, 19.1, 25);
    const auto envs = m::fit_envelopes(runs);
    REQUIRE(envs.size() == 2);
    CHECK(m::spread(envs[0].c_peak).mean == Approx(1.1e6));
    CHECK(m::spread(envs[0].c_peak).half_range == Approx(1.0e5));
    CHECK(m::spread(envs[1].phi_peak).mean == Approx(18.6));
    CHECK(m::spread(envs[1].c_residual).mean == Approx(0).margin(1e-3));
    const auto f = m::score(runs);
    // c: 1100 (>= 700 at 274 K / 10 MPa) and 550 (in 300-3000): both met.
    CHECK(row(f, "a significant peak cohesion").result == m::verdict::met);
    CHECK(row(f, "a significant peak cohesion").count == "2 of 2");
    CHECK(row(f, "no cohesion at the residual").result == m::verdict::met);
    CHECK(row(f, "a peak friction angle below").result == m::verdict::met);  // 19 and 18.6 < 25
    // c falls by 550 kPa, beyond twice the largest half range (2 x 100): met.
    CHECK(row(f, "the cohesion decreases as the temperature rises").result == m::verdict::met);
    // phi falls by 0.4 deg, within twice the largest half range (2 x 1): within the scatter.
    CHECK(row(f, "the peak friction angle decreases as the temperature rises").result == m::verdict::within_scatter);
    // No condition pair along sigma_w: not measured.
    CHECK(row(f, "the cohesion decreases as the water pressure falls").result == m::verdict::not_measured);
    // Peak q against T at each sigma_3: seed means at 1 MPa are 4 runs' worth of known values, all lower at 283 K.
    CHECK(row(f, "peak strength falls").count == "3 of 3");

    // A 274 K peak cohesion of 650 kPa misses the 700 kPa bar at the reference condition only.
    std::vector<m::scored_run> weak;
    add_envelope(weak, 274, 1e7, 1, 0.65e6, 18, 25);
    add_envelope(weak, 283, 1e7, 1, 0.5e6, 18, 25);
    CHECK(row(m::score(weak), "a significant peak cohesion").result == m::verdict::partly);
}

TEST_CASE("a single test's measures: softening, breakage before A, where the breakage rate peaks, the main mode",
          "[measure][scorecard]") {
    // Rows (eps_a, q kPa, intact of 1000): (0, 0, 1000), (0.001, 2000, 990), (0.002, 3000, 900),
    // (0.003, 1500, 850), (0.004, 1000, 840). Peak 3000 at 0.002; A at 0.001: 1 - 990/1000 = 0.01.
    // Rates (share per unit strain) at the midpoints 0.0005, 0.0015, 0.0025, 0.0035: 10, 90, 50, 10;
    // the largest at 0.0015, 0.0005 before the peak. q at the midpoints: 1000, 2500, 2250, 1250 kPa;
    // correlation: sxy = 8e7, sxx = 4400, syy = 1.625e12 -> 8e7 / sqrt(4400 x 1.625e12) = 0.9461.
    // Residual 1200 kPa: softening 1 - 1200/3000 = 0.6. Broken 0 / 10 / 100 / 50: shear-tension, 0.625.
    m::scored_run r;
    r.temperature = 274;
    r.water_pressure = 1e7;
    r.confining = 1e6;
    r.bonds_initial = 1000;
    r.peak_q = 3.0e6;
    r.eps_a_at_peak = 0.002;
    r.residual_q = 1.2e6;
    r.final_eps_v = -0.004;
    r.rows = {{0, 0}, {0.001, 2.0e6}, {0.002, 3.0e6}, {0.003, 1.5e6}, {0.004, 1.0e6}};
    r.eps_v = {0, 0.001, 0.0015, 0.0, -0.004};
    r.intact = {1000, 990, 900, 850, 840};
    r.states = "OAB";
    r.states_eps_a = {0, 0.001, 0.002};
    r.broken = {0, 10, 100, 50};
    const auto mr = m::measure_run(r);
    CHECK(mr.softening == Approx(0.6));
    CHECK(mr.dilation_after_peak == Approx(0.0055));  // 0.0015 - (-0.004)
    CHECK(mr.broken_at_a == Approx(0.01));
    CHECK_FALSE(mr.a_after_peak);
    CHECK(mr.rate_peak_eps == Approx(0.0015));
    CHECK(mr.rate_q_correlation == Approx(0.9461).epsilon(1e-4));
    CHECK(mr.dominant_mode == 2);
    CHECK(mr.dominant_share == Approx(0.625));
    const auto f = m::score({r});
    CHECK(row(f, "little bond breakage before initial yield").result == m::verdict::met);
    CHECK(row(f, "the breakage rate dN/d eps_a is largest just before").result == m::verdict::met);
    // 274 K / 10 MPa is shear-tension-dominated, as the source: met for that condition.
    CHECK(row(f, "bonds fail mostly in shear-moment under tension").result == m::verdict::met);
    // No localization read: the band findings are not measured.
    CHECK(row(f, "the great majority of the later breakage").result == m::verdict::not_measured);
    // A found only after the peak is not resolved: not met.
    r.states = "OBA";
    r.states_eps_a = {0, 0.002, 0.003};
    CHECK(row(m::score({r}), "little bond breakage before initial yield").result == m::verdict::not_met);
    // The same run at 2 MPa is no single test at 1 MPa.
    r.confining = 2e6;
    CHECK(row(m::score({r}), "a peak followed by strain softening").result == m::verdict::not_measured);
}

TEST_CASE("the failure modes of the shear split at the peak's row", "[measure][scorecard]") {
    // 1000 bonds; per-mode counts (t, c, st, sc) at eps_a 0, 0.001, 0.002 (the peak), 0.003, 0.004:
    // (0,5,0,0) (0,8,1,1) (0,25,10,5) (0,30,40,20) (0,35,60,30). The 5 of the first row broke before
    // the shear and are left out. To the peak: (0,20,10,5), 35 bonds = 0.035, mix 0 / 20/35 = 0.5714 /
    // 10/35 = 0.2857 / 5/35 = 0.1429. After: (0,10,50,25), 85 = 0.085, mix 0 / 0.1176 / 0.5882 / 0.2941.
    m::scored_run r;
    r.bonds_initial = 1000;
    r.eps_a_at_peak = 0.002;
    r.rows = {{0, 0}, {0.001, 2.0e6}, {0.002, 3.0e6}, {0.003, 1.5e6}, {0.004, 1.0e6}};
    r.broken_rows = {{0, 5, 0, 0}, {0, 8, 1, 1}, {0, 25, 10, 5}, {0, 30, 40, 20}, {0, 35, 60, 30}};
    const auto sp = m::split_modes_at_peak(r);
    CHECK(sp.to_peak == Approx(0.035));
    CHECK(sp.to_peak_mix[0] == Approx(0).margin(1e-12));
    CHECK(sp.to_peak_mix[1] == Approx(20.0 / 35));
    CHECK(sp.to_peak_mix[2] == Approx(10.0 / 35));
    CHECK(sp.to_peak_mix[3] == Approx(5.0 / 35));
    CHECK(sp.after_peak == Approx(0.085));
    CHECK(sp.after_peak_mix[2] == Approx(50.0 / 85));
    CHECK(sp.after_peak_mix[3] == Approx(25.0 / 85));
    // A peak on the last row: nothing broke after it, its mix is unknown, not zero.
    r.eps_a_at_peak = 0.004;
    const auto last = m::split_modes_at_peak(r);
    CHECK(last.to_peak == Approx(0.12));  // (0,30,60,30) = 120 of 1000
    CHECK(last.after_peak == Approx(0).margin(1e-12));
    CHECK(std::isnan(last.after_peak_mix[1]));
    // A history without per-mode counts (or an unbonded run) gives no split.
    r.broken_rows.clear();
    CHECK(std::isnan(m::split_modes_at_peak(r).to_peak));
    r.broken_rows = {{0, 5, 0, 0}, {0, 8, 1, 1}, {0, 25, 10, 5}, {0, 30, 40, 20}, {0, 35, 60, 30}};
    r.bonds_initial = 0;
    CHECK(std::isnan(m::split_modes_at_peak(r).to_peak));
}
