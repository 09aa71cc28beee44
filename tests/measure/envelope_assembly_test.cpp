// Strength envelope assembly (strength_envelope.hpp) from summary numbers, without running biaxial:
// synthetic failure states of known c and phi, the JSON written, and a fit that cannot be made.
#include <unistd.h>  // getpid: one scratch folder per test process (ctest runs them side by side)

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>

#include "mhbs/measure/mohr_coulomb.hpp"
#include "mhbs/measure/result_folder.hpp"
#include "mhbs/measure/strength_envelope.hpp"

namespace m = mhbs::measure;

TEST_CASE("peak and residual envelopes of synthetic tests are recovered and written", "[measure][envelope]") {
    const double c = 1.2e6, phi = 31.0, cr = 0.0, phir = 24.0;
    std::vector<m::envelope_point> pts;
    for (double s3 : {2e6, 0.5e6, 1e6}) {  // unsorted on purpose
        m::envelope_point p;
        p.sigma_3 = s3;
        p.peak_q = m::failure_sigma_1(c, phi, s3) - s3;
        p.residual_q = m::failure_sigma_1(cr, phir, s3) - s3;
        p.source = "sigma3_" + std::to_string(int(s3 / 1e3));
        pts.push_back(p);
    }
    const auto e = m::fit_strength_envelope(pts);
    REQUIRE(e.peak);
    REQUIRE(e.residual);
    CHECK(e.points.front().sigma_3 == 0.5e6);
    CHECK(e.peak->cohesion == Approx(c).epsilon(1e-9));
    CHECK(e.peak->phi_deg == Approx(phi).epsilon(1e-9));
    CHECK(std::abs(e.residual->cohesion) < 1e-6);
    CHECK(e.residual->phi_deg == Approx(phir).epsilon(1e-9));
    CHECK(e.peak->r_squared == Approx(1).epsilon(1e-12));

    const std::string t = m::envelope_json(e).text();
    CHECK(m::json_number(t, "cohesion_peak").value() == Approx(c).epsilon(1e-9));
    CHECK(m::json_number(t, "phi_peak_deg").value() == Approx(phi).epsilon(1e-9));
    CHECK(m::json_number(t, "phi_residual_deg").value() == Approx(phir).epsilon(1e-9));
    CHECK(m::json_number(t, "r2_peak").value() == Approx(1));
    CHECK(m::json_number(t, "r2_residual").value() == Approx(1));
    CHECK(m::json_numbers(t, "points.sigma_3") == std::vector<double>{0.5e6, 1e6, 2e6});

    const auto svg = (std::filesystem::temp_directory_path() / ("mhbs_envelope_test_" + std::to_string(::getpid()) + ".svg")).string();
    m::write_envelope_chart_svg(e, svg, "test");
    CHECK(std::filesystem::file_size(svg) > 1000);
}

TEST_CASE("an envelope that cannot be fitted says why", "[measure][envelope]") {
    std::vector<m::envelope_point> one{{1e6, 5e6, 2e6, "a"}};
    const auto e = m::fit_strength_envelope(one);
    CHECK_FALSE(e.peak);
    CHECK_FALSE(e.residual);
    CHECK_FALSE(e.peak_error.empty());
    const std::string t = m::envelope_json(e).text();
    const auto v = m::json_number(t, "cohesion_peak");
    REQUIRE(v);
    CHECK(std::isnan(*v));
}

TEST_CASE("a biaxial summary gives an envelope point", "[measure][envelope]") {
    const std::string text = R"({
  "peak_q": 6588569.2362876274,
  "residual_q": 2203712.4175237902,
  "states": "OBAC",
  "inputs": {
    "temperature": 274,
    "water_pressure": 10000000,
    "confining": 1000000
  }
})";
    const auto s = m::parse_biaxial_summary(text);
    const m::envelope_point p{s.confining, s.peak_q, s.residual_q, "x"};
    CHECK(p.peak_sigma_1() == 7588569.2362876274);
    CHECK(p.residual_sigma_1() == 3203712.4175237902);
    CHECK(s.temperature == 274);
    CHECK(s.water_pressure == 1e7);
}

TEST_CASE("a summary older than the decided residual is read with the residual of its history", "[measure][envelope]") {
    namespace fs = std::filesystem;
    const fs::path dir = fs::temp_directory_path() / ("mhbs_old_summary_" + std::to_string(::getpid()));
    fs::create_directories(dir);
    auto put = [&](const char* name, const std::string& text) {
        std::FILE* f = std::fopen((dir / name).c_str(), "w");
        REQUIRE(f);
        std::fputs(text.c_str(), f);
        std::fclose(f);
    };
    // Rows at 0, 2, 4, 6, 8, 10 % with q 0, 3000, 1000, 1400, 1000, 1400 kPa. Its summary says 1200
    // (the last 2 %: rows 8 and 10); the second half (5-10 %: rows 6, 8, 10) is 3800 / 3 = 1266.67 kPa.
    put("history.csv",
        "step,time,eps_a,sigma_1,sigma_3,q,eps_v\n0,0,0,0,0,0,0\n1,1,0.02,0,0,3000000,0\n2,2,0.04,0,0,1000000,0\n"
        "3,3,0.06,0,0,1400000,0\n4,4,0.08,0,0,1000000,0\n5,5,0.10,0,0,1400000,0\n");
    put("summary.json", R"({"peak_q": 3000000, "residual_q": 1200000, "inputs": {"confining": 1000000}})");
    CHECK(m::read_biaxial_summary(dir.string()).residual_q == Approx(3.8e6 / 3));
    // A summary of today's program (it has residual_q_std) is taken as written.
    put("summary.json", R"({"peak_q": 3000000, "residual_q": 1266000, "residual_q_std": 188562, "inputs": {"confining": 1000000}})");
    CHECK(m::read_biaxial_summary(dir.string()).residual_q == 1266000);
    fs::remove_all(dir);
}
