// The biaxial protocol end to end on small specimens (spec sections 7 and 8).
//
// One 300-disc specimen is generated once and shared through a packing file, so every run below
// sees the same discs; runs are short (a few per cent of axial strain at 2 1/s) to keep CI fast.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <numbers>
#include <sstream>
#include <string>

#include <unistd.h>

#include "mhbs/io/packing_file.hpp"
#include "mhbs/protocol/biaxial_output.hpp"
#include "mhbs/protocol/biaxial_protocol.hpp"
#include "mhbs/protocol/rate_check.hpp"
#include "mhbs/specimen/layered_compaction.hpp"

namespace {

namespace fs = std::filesystem;
using mhbs::protocol::biaxial_result;
using mhbs::protocol::biaxial_settings;

const fs::path& work_dir() {
    static const fs::path dir = [] {
        // One folder per process: ctest runs test cases side by side as separate processes.
        fs::path d = fs::temp_directory_path() / ("mhbs_protocol_test_" + std::to_string(::getpid()));
        fs::remove_all(d);
        fs::create_directories(d);
        return d;
    }();
    return dir;
}

const mhbs::specimen::generated_specimen& specimen() {
    static const auto g = [] {
        auto s = mhbs::specimen::generation_settings::for_particles(300);
        s.seed = 7;
        return mhbs::specimen::generate_specimen(s);
    }();
    return g;
}

std::string packing_path() {
    static const std::string path = [] {
        const std::string p = (work_dir() / "specimen.txt").string();
        mhbs::io::write_packing(p, specimen().discs);
        return p;
    }();
    return path;
}

biaxial_settings short_test(double temperature, double water_pressure, bool bonds, double max_strain = 0.03) {
    biaxial_settings s;
    s.packing_file = packing_path();
    s.temperature = temperature;
    s.water_pressure = water_pressure;
    s.bonds = bonds;
    s.strain_rate = 2.0;
    s.max_strain = max_strain;
    s.sample_strain = 2.5e-4;
    s.threads = 1;
    return s;
}

/// Results are cached by their inputs: several test cases compare the same runs.
const biaxial_result& run(double temperature, double water_pressure, bool bonds) {
    static std::map<std::tuple<double, double, bool>, biaxial_result> cache;
    const auto key = std::make_tuple(temperature, water_pressure, bonds);
    auto it = cache.find(key);
    if (it == cache.end())
        it = cache.emplace(key, mhbs::protocol::biaxial_test(short_test(temperature, water_pressure, bonds)).run()).first;
    return it->second;
}

std::vector<std::string> lines_of(const fs::path& file) {
    std::ifstream in(file);
    std::vector<std::string> lines;
    for (std::string line; std::getline(in, line);) lines.push_back(line);
    return lines;
}

}  // namespace

TEST_CASE("generation reaches the target void ratio with even layers and small overlaps", "[protocol][specimen]") {
    // 1,500 discs (the default specimen): 300 per layer. Smaller layers have a sampling spread of
    // their own (60-disc layers of the 300-disc specimen spread over 0.05 in e_p).
    auto s = mhbs::specimen::generation_settings::for_particles(1500);
    const auto g = mhbs::specimen::generate_specimen(s);
    // The disc count and height follow from e_p = W H / A_solid - 1, so the whole specimen meets the
    // target to rounding; the layers must also agree with each other.
    CHECK(std::abs(g.void_ratio - 0.27) / 0.27 < 0.01);
    double lo = 1e9, hi = -1e9;
    for (double e : g.layer_void_ratios) {
        lo = std::min(lo, e);
        hi = std::max(hi, e);
    }
    INFO("layer void ratios from " << lo << " to " << hi);
    // Grown layers (not each compacted against its own lid) keep the sampling noise of 300-disc
    // layers: seeds 1-5 spread 0.009 to 0.021 (0.005 when every interface was a loose wall strip);
    // at 24,000 discs the spread is within the spec's 1 % (tests/generation).
    CHECK(hi - lo < 0.025);
    CHECK(g.max_overlap < 0.025);
    CHECK(specimen().max_overlap < 0.025);
}

TEST_CASE("generated layers meet without a loose strip at their interfaces", "[protocol][specimen]") {
    // Solid fraction in 40 bands (1.4 D50 each at 1,500 discs). A layer dropped onto the flat top
    // its lid left packs against it as against a wall: seeds 1-5 had the four bands around each
    // interface 0.043-0.050 looser than the rest of the interior, and single bands down to
    // 0.667-0.675, like the band at a platen (0.65). Measured since (skin re-dropped, layers grown):
    // 0.007-0.028 and at least 0.720. A random packing's own bands at this size scatter by about
    // 0.02, so the bounds sit between the two.
    const int bins = 40, layers = 5;
    for (std::uint64_t seed : {1, 4}) {
        auto s = mhbs::specimen::generation_settings::for_particles(1500);
        s.seed = seed;
        const auto g = mhbs::specimen::generate_specimen(s);
        const auto f = mhbs::specimen::solid_fraction_profile(g.discs, bins);
        REQUIRE(f.size() == std::size_t(bins));
        double near = 0, rest = 0, loosest = 1;
        int n_near = 0, n_rest = 0;
        for (int b = 1; b < bins - 1; ++b) {  // the platens' own loose bands excluded
            bool at_interface = false;
            for (int i = 1; i < layers; ++i) at_interface |= std::abs(b - i * bins / layers + 0.5) < 2;
            if (at_interface) {
                near += f[std::size_t(b)];
                ++n_near;
                loosest = std::min(loosest, f[std::size_t(b)]);
            } else {
                rest += f[std::size_t(b)];
                ++n_rest;
            }
        }
        REQUIRE(n_near == 16);
        INFO("seed " << seed << ": interface bands " << near / n_near << ", others " << rest / n_rest << ", loosest "
                     << loosest);
        CHECK(rest / n_rest - near / n_near < 0.035);
        CHECK(loosest > 0.70);
    }
}

TEST_CASE("the solid fraction profile integrates the discs exactly", "[protocol][specimen]") {
    // One disc of radius 1 centred at height 1 in a 4 x 2 box: the lower band [0, 1] holds half its
    // area, pi / 2, over a band area of 4, so both bands read pi / 8 = 0.392699...
    mhbs::packing p;
    p.add(2.0, 1.0, 1.0);
    p.box_x1 = 4.0;
    p.box_y1 = 2.0;
    const auto f = mhbs::specimen::solid_fraction_profile(p, 2);
    REQUIRE(f.size() == 2);
    CHECK(f[0] == Approx(std::numbers::pi / 8).epsilon(1e-12));
    CHECK(f[1] == Approx(std::numbers::pi / 8).epsilon(1e-12));
    // Four bands: [0, 0.5] holds the cap of height 0.5, acos(0.5) - 0.5 sqrt(0.75) = 0.614185, over 2.
    const auto q = mhbs::specimen::solid_fraction_profile(p, 4);
    CHECK(q[0] == Approx((std::acos(0.5) - 0.5 * std::sqrt(0.75)) / 2.0).epsilon(1e-12));
    CHECK(q[0] + q[1] == Approx(std::numbers::pi / 8 * 2).epsilon(1e-12));
}

TEST_CASE("an unreachable void ratio is refused before any work", "[protocol][specimen]") {
    auto s = mhbs::specimen::generation_settings::for_particles(300, 0.1);
    CHECK_THROWS_WITH(mhbs::specimen::generate_specimen(s), Catch::Matchers::Contains("specimen.void_ratio"));
    auto g = mhbs::specimen::generation_settings::for_particles(300);
    g.drop_scale = 0.3;
    CHECK_THROWS_WITH(g.validate(), Catch::Matchers::Contains("specimen.drop_scale") && Catch::Matchers::Contains("[0.5, 1]"));
    g.drop_scale = 0.65;
    g.skin = -1;
    CHECK_THROWS_WITH(g.validate(), Catch::Matchers::Contains("specimen.skin") && Catch::Matchers::Contains("[0, 3]"));
    g.skin = 1;
    g.growth_stages = -2;
    CHECK_THROWS_WITH(g.validate(), Catch::Matchers::Contains("specimen.growth_stages"));
}

TEST_CASE("loading rates out of range are refused, naming the parameter and its range", "[protocol][errors]") {
    using Catch::Matchers::Contains;
    biaxial_settings s;
    s.validate();
    s.consolidation_rate = 0.5;  // a fixed platen speed limit, the same specimen at every shear rate
    s.validate();
    s.consolidation_rate = -0.1;
    CHECK_THROWS_WITH(s.validate(), Contains("consolidation_rate") && Contains("[0, 100] 1/s"));
    s.consolidation_rate = std::nan("");
    CHECK_THROWS_WITH(s.validate(), Contains("consolidation_rate"));
    s.consolidation_rate = 0;
    s.strain_rate = 0;
    CHECK_THROWS_WITH(s.validate(), Contains("strain_rate"));
}

TEST_CASE("consolidation brings platens and membranes to sigma_3", "[protocol][consolidation]") {
    const auto& r = run(274, 10e6, true);
    // The servo holds the mean platen stress; the membranes apply sigma_3 by construction (their
    // horizontal forces sum to sigma_3 H). Each platen's load is divided by its own width (between
    // the chain ends on it): the membranes' vertical resultant sigma_3 (W_top - W_bottom) then
    // balances the difference of the two platen loads, so both platens read sigma_3.
    INFO("top " << r.consolidation_error_top << ", bottom " << r.consolidation_error_bottom);
    CHECK(r.consolidation_error < 0.005);
    CHECK(r.consolidation_error_top < 0.005);
    CHECK(r.consolidation_error_bottom < 0.005);
    CHECK(r.consolidation_unbalanced < 1e-4);
    CHECK(std::abs(r.history.front().sigma_3 - 1e6) / 1e6 < 0.005);
}

TEST_CASE("bonded shear peaks earlier and above the unbonded specimen, then dilates", "[protocol][shear]") {
    // 300 discs at 2 1/s: a fast test, so only the ordering is asserted (the calibration study,
    // docs/calibration.md, measures the quasi-static numbers).
    const auto& bonded = run(274, 10e6, true);
    const auto& unbonded = run(274, 10e6, false);
    INFO("bonded peak " << bonded.peak_q << " Pa at " << bonded.eps_a_at_peak << ", unbonded peak " << unbonded.peak_q
                        << " at " << unbonded.eps_a_at_peak);
    CHECK(bonded.bonds_initial > 300);
    CHECK(unbonded.bonds_initial == 0);
    CHECK(bonded.peak_q > 1.1 * unbonded.peak_q);
    CHECK(bonded.eps_a_at_peak < unbonded.eps_a_at_peak);
    CHECK(bonded.history.back().q < bonded.peak_q);
    // Dilation (eps_v is compression positive): the specimen ends looser than its least volume.
    double most_compressed = -1;
    for (const auto& m : bonded.history) most_compressed = std::max(most_compressed, m.eps_v);
    CHECK(bonded.history.back().eps_v < most_compressed);
}

TEST_CASE("peak q falls with temperature and rises with water pressure", "[protocol][shear]") {
    // L(274 K, 10 MPa) = 0.0323 > L(278 K, 10 MPa) = 0.0158: weaker, softer bonds at 278 K.
    CHECK(run(278, 10e6, true).peak_q < run(274, 10e6, true).peak_q);
    // L(274 K, 5 MPa) = 0.0206 < L(274 K, 20 MPa) = 0.0557.
    CHECK(run(274, 5e6, true).peak_q < run(274, 20e6, true).peak_q);
}

TEST_CASE("the four breakage counters add up to the bonds lost at every row", "[protocol][shear]") {
    const auto& r = run(274, 10e6, true);
    REQUIRE(r.history.size() > 10);
    for (const auto& m : r.history) {
        const auto broken = m.broken[0] + m.broken[1] + m.broken[2] + m.broken[3];
        REQUIRE(broken == r.bonds_initial - m.bonds_intact);
    }
}

TEST_CASE("a shorter run writes the same first rows of history.csv, bit for bit", "[protocol][output]") {
    auto write = [](const std::string& name, double max_strain) {
        auto s = short_test(274, 10e6, true, max_strain);
        const std::string dir = (work_dir() / name).string();
        mhbs::protocol::biaxial_output out(dir, s);
        const auto res = mhbs::protocol::biaxial_test(s).run(out.observer());
        out.finish(res);
        return lines_of(fs::path(dir) / "history.csv");
    };
    const auto half = write("half", 0.01);
    const auto full = write("full", 0.02);
    REQUIRE(half.size() > 20);
    REQUIRE(full.size() > half.size());
    for (std::size_t k = 0; k < half.size(); ++k) REQUIRE(half[k] == full[k]);
    // Every row is complete: as many fields as the header.
    const auto fields = [](const std::string& line) { return std::count(line.begin(), line.end(), ',') + 1; };
    for (const auto& line : full) REQUIRE(fields(line) == fields(full.front()));
    CHECK(fs::exists(work_dir() / "full" / "summary.json"));
}

TEST_CASE("rigid servo side walls: both platens and both walls reach sigma_3", "[protocol][consolidation]") {
    // Frictionless rigid walls carry no vertical load, so at rest the two platens must agree; the
    // side walls are stress-controlled bodies, so their loads must equal sigma_3 H.
    auto s = short_test(274, 10e6, true, 0.01);
    s.sides = mhbs::protocol::side_choice::rigid_walls;
    const auto r = mhbs::protocol::rigid_biaxial_test(s).run();
    INFO("top " << r.consolidation_error_top << ", bottom " << r.consolidation_error_bottom);
    CHECK(r.consolidation_error < 0.005);
    CHECK(r.consolidation_error_top < 0.005);
    CHECK(r.consolidation_error_bottom < 0.005);
    CHECK(std::abs(r.history.front().sigma_3 - 1e6) / 1e6 < 0.005);
    CHECK(r.bonds_initial > 300);
    CHECK(r.peak_q > 1e6);
}

TEST_CASE("bond_then_consolidate bonds the generated specimen, consolidate_then_bond the consolidated one",
          "[protocol][bonds][policy]") {
    // Bonds form on every pair with a gap below l_cr (spec section 3). Bonded first, they form on
    // the packing as generated: count those pairs directly from the packing file.
    const auto& discs = specimen().discs;
    std::int64_t close_pairs = 0;
    for (std::size_t i = 0; i < discs.size(); ++i)
        for (std::size_t j = i + 1; j < discs.size(); ++j) {
            const double d = std::hypot(discs.x[j] - discs.x[i], discs.y[j] - discs.y[i]);
            if (d - discs.r[i] - discs.r[j] < 6e-4) ++close_pairs;
        }
    auto s = short_test(274, 10e6, true, 0.004);
    s.order = mhbs::protocol::bond_order::bond_then_consolidate;
    const auto first = mhbs::protocol::biaxial_test(s).run();
    CHECK(first.bonds_initial == close_pairs);
    // Bonded under sigma_3 instead, the consolidated specimen has its gaps closed a little: at
    // least as many pairs within l_cr (measured here: more).
    const auto& after = run(274, 10e6, true);
    INFO("bonded first " << first.bonds_initial << ", after consolidation " << after.bonds_initial);
    CHECK(after.bonds_initial >= first.bonds_initial);
    // Bonds broken while consolidating are counted before the shear starts.
    CHECK(first.history.front().bonds_intact + first.history.front().broken[0] + first.history.front().broken[1] +
              first.history.front().broken[2] + first.history.front().broken[3] ==
          first.bonds_initial);
    CHECK(first.consolidation_error < 0.005);
}

TEST_CASE("the halving check compares peak and residual q at a rate and at half of it", "[protocol][rate]") {
    biaxial_result fast, slow;
    fast.peak_q = 2.00e6;
    slow.peak_q = 1.92e6;  // |2.00 - 1.92| / 1.92 = 4.17 % < 5 %
    fast.residual_q = 1.10e6;
    slow.residual_q = 1.00e6;  // 10 % exactly: not under 10 %
    fast.eps_a_at_peak = 0.004;
    slow.eps_a_at_peak = 0.0035;
    auto h = mhbs::protocol::halving_check(fast, slow, 0.0625);
    CHECK(h.peak_change == Approx(0.08 / 1.92));
    CHECK(h.peak_passes());
    CHECK(h.residual_change == Approx(0.1));
    CHECK_FALSE(h.residual_passes());
    CHECK_FALSE(h.passes());
    slow.residual_q = 1.05e6;  // 4.8 %
    h = mhbs::protocol::halving_check(fast, slow, 0.0625);
    CHECK(h.passes());
    CHECK_THAT(h.describe(), Catch::Matchers::Contains("passes") && Catch::Matchers::Contains("4.2 %"));
    // A peak inside the platen's start ramp fails the check whatever the numbers.
    slow.peak_in_ramp = true;
    CHECK_FALSE(mhbs::protocol::halving_check(fast, slow, 0.0625).passes());
    CHECK_THAT(h.to_json().text(), Catch::Matchers::Contains("\"passes\": true"));
}

TEST_CASE("a peak inside the platen's start ramp is flagged and warned about", "[protocol][rate]") {
    // A ramp over all but the last 1e-3 of a 1 % test: the bonded peak (early, section 10) falls in it.
    auto s = short_test(274, 10e6, true, 0.01);
    s.ramp_strain = 0.009;
    std::string warned;
    mhbs::reset_warnings();
    mhbs::scoped_warning_sink sink([&](std::string_view m) { warned = std::string(m); });
    const auto r = mhbs::protocol::biaxial_test(s).run();
    INFO("peak at " << r.eps_a_at_peak);
    REQUIRE(r.eps_a_at_peak <= 0.009);
    CHECK(r.peak_in_ramp);
    CHECK_THAT(warned, Catch::Matchers::Contains("start ramp"));
    // The unbonded specimen at the default ramp (5e-4) peaks far beyond it.
    CHECK_FALSE(run(274, 10e6, false).peak_in_ramp);
}
