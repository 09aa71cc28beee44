// Picture layer: world-to-pixel transform, 1-2-5 ticks, mosaic ids, SVG output and atomic save.
#include <unistd.h>  // getpid: one scratch folder per test process (ctest runs them side by side)

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "mhbs/io/chart.hpp"
#include "mhbs/io/png.hpp"
#include "mhbs/io/specimen_picture.hpp"
#include "mhbs/io/svg_canvas.hpp"
#include "mhbs/protocol/biaxial_pictures.hpp"

namespace {

namespace fs = std::filesystem;

std::string slurp(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::size_t count_of(const std::string& s, const std::string& what) {
    std::size_t n = 0;
    for (std::size_t pos = s.find(what); pos != std::string::npos; pos = s.find(what, pos + what.size())) ++n;
    return n;
}

std::string trimmed(std::string s) {
    while (!s.empty() && (s.back() == '\n' || s.back() == ' ')) s.pop_back();
    return s;
}

// A scratch directory per test, removed afterwards.
struct scratch_dir {
    fs::path path;
    explicit scratch_dir(const std::string& name) : path(fs::temp_directory_path() / ("mhbs_picture_test_" + name + "_" + std::to_string(::getpid()))) {
        fs::remove_all(path);
        fs::create_directories(path);
    }
    ~scratch_dir() { fs::remove_all(path); }
    [[nodiscard]] std::string file(const std::string& name) const { return (path / name).string(); }
};

}  // namespace

TEST_CASE("fit_view maps world corners to pixels, y up, aspect kept", "[io][picture]") {
    using mhbs::io::fit_view;
    // World 0.4 x 0.8 into 400 x 600 px with 10 px margins: the area is 380 x 580, height binds,
    // scale 580 / 0.8 = 725 px/m, width 290 px, centred: x from 10 + 45 = 55 to 345.
    const auto t = fit_view(0.0, 0.0, 0.4, 0.8, 400, 600, mhbs::io::margins{10, 10, 10, 10});
    CHECK(t.sx == Approx(725));
    CHECK(t.sy == Approx(725));
    CHECK(t.px(0.0) == Approx(55));
    CHECK(t.px(0.4) == Approx(345));
    CHECK(t.py(0.8) == Approx(10));   // top of the world is the top margin
    CHECK(t.py(0.0) == Approx(590));  // bottom of the world is the bottom margin
    CHECK(t.length(0.01) == Approx(7.25));

    // Without aspect: each axis fills the area.
    const auto s = fit_view(-1.0, 2.0, 1.0, 3.0, mhbs::io::pixel_rect{50, 20, 800, 500}, false);
    CHECK(s.px(-1.0) == Approx(50));
    CHECK(s.px(1.0) == Approx(850));
    CHECK(s.py(3.0) == Approx(20));
    CHECK(s.py(2.0) == Approx(520));
}

TEST_CASE("nice ticks use 1-2-5 steps and cover the range", "[io][picture]") {
    using mhbs::io::nice_ticks;
    {
        const auto t = nice_ticks(0.0, 0.15);
        CHECK(t.step == 0.05);
        REQUIRE(t.values.size() == 4);
        CHECK(t.values[0] == 0.0);
        CHECK(t.values[1] == 0.05);  // exact doubles, no 0.15000000000000002
        CHECK(t.values[2] == 0.1);
        CHECK(t.values[3] == 0.15);
        CHECK(mhbs::io::tick_label(t.values[3], t) == "0.15");
    }
    {
        const auto t = nice_ticks(0.0, 0.15, 8);
        CHECK(t.step == 0.02);
        CHECK(t.values.front() == 0.0);
        CHECK(t.values.back() == 0.16);
    }
    {
        const auto t = nice_ticks(-0.37, 2.61);  // 2.98 / 5 = 0.6 -> step 1 (at most 5 intervals)
        CHECK(t.step == 1.0);
        CHECK(t.lo == -1.0);
        CHECK(t.hi == 3.0);
        CHECK(t.values.size() == 5);
        CHECK(mhbs::io::tick_label(-1.0, t) == "-1");
        const auto finer = nice_ticks(-0.37, 2.61, 8);  // 2.98 / 8 = 0.37 -> step 0.5
        CHECK(finer.step == 0.5);
        CHECK(finer.lo == -0.5);
        CHECK(finer.values.size() == 8);
        CHECK(mhbs::io::tick_label(-0.5, finer) == "-0.5");
    }
    {
        const auto t = nice_ticks(0.0, 2.6e6);  // large values switch to 3 significant digits
        CHECK(t.step == 1e6);
        CHECK(t.values.size() == 4);
        CHECK(mhbs::io::tick_label(t.values.back(), t) == "3e+06");
    }
    {
        // q at O 3 kPa below zero, and a last row at 15.000001 % strain: no extra step for either.
        const auto q = nice_ticks(-3e3, 2.7e6);
        CHECK(q.lo == 0.0);
        CHECK(q.hi == 3e6);
        const auto x = nice_ticks(0.0, 15.000001);
        CHECK(x.hi == 15.0);
        // 3 % of a step beyond is a step more.
        CHECK(nice_ticks(-3e4, 2.7e6).lo == -1e6);
    }
    {
        const auto t = nice_ticks(5.0, 5.0);  // a flat series still gets an axis
        CHECK(t.lo < 5.0);
        CHECK(t.hi > 5.0);
    }
    // Many ranges: 4-10 ticks, the axis covers the data, steps are 1, 2 or 5 times a power of ten.
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> u(-3, 3);
    for (int k = 0; k < 500; ++k) {
        const double a = u(rng) * std::pow(10.0, u(rng)), b = a + std::abs(u(rng)) * std::pow(10.0, u(rng)) + 1e-6;
        const auto t = nice_ticks(a, b);
        INFO("range " << a << " .. " << b << " step " << t.step);
        CHECK(t.values.size() >= 4);
        CHECK(t.values.size() <= 10);
        CHECK(t.lo <= a + 0.02 * t.step);
        CHECK(t.hi >= b - 0.02 * t.step);
        const double mant = t.step / std::pow(10.0, std::floor(std::log10(t.step) + 1e-12));
        CHECK((mant == Approx(1) || mant == Approx(2) || mant == Approx(5)));
    }
    // Inside a fixed range the axis is kept and ticks stay inside it.
    const auto w = mhbs::io::ticks_within(0.03, 0.97);
    CHECK(w.lo == 0.03);
    CHECK(w.hi == 0.97);
    CHECK(w.values.front() == 0.2);
    CHECK(w.values.back() == 0.8);
}

TEST_CASE("mosaic ids form a checkerboard", "[io][picture]") {
    // One point at the centre of each block of a 4 x 3 mosaic over [0, 4] x [0, 3].
    std::vector<double> x, y;
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 4; ++c) {
            x.push_back(c + 0.5);
            y.push_back(r + 0.5);
        }
    x.push_back(-1.0);  // outside: nearest block (0, 0)
    y.push_back(-1.0);
    const auto id = mhbs::io::mosaic_colours(x, y, 0, 0, 4, 3, 4, 3);
    REQUIRE(id.size() == 13);
    auto at = [&](int c, int r) { return id[static_cast<std::size_t>(r * 4 + c)]; };
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 4; ++c) {
            CHECK(at(c, r) == static_cast<std::uint32_t>(c % 2 + 2 * (r % 2)));
            if (c + 1 < 4) CHECK(at(c, r) != at(c + 1, r));
            if (r + 1 < 3) CHECK(at(c, r) != at(c, r + 1));
            if (c + 1 < 4 && r + 1 < 3) CHECK(at(c, r) != at(c + 1, r + 1));
            // Light (0, 3) and dark (1, 2) alternate like a chess board.
            const bool light = at(c, r) == 0 || at(c, r) == 3;
            CHECK(light == ((c + r) % 2 == 0));
        }
    CHECK(id[12] == 0);
}

TEST_CASE("canvas writes compact, well-formed SVG and saves atomically", "[io][picture]") {
    const scratch_dir dir("canvas");
    mhbs::io::svg_canvas cv(200, 100);
    cv.circle(10.0, 20.5, 3.25, "#abc");
    cv.line(0, 0, 100.123456, 50, {"red", 2, 0.5, "4 2"});
    cv.text(5, 5, "a < b & c", {12, mhbs::io::text_anchor::middle});
    cv.arrow(0, 0, 50, 0);
    cv.open_group("fill=\"blue\"");  // left open on purpose: str() closes it
    cv.rect(1, 1, 2, 2, "none");
    const std::string path = dir.file("canvas.svg");
    cv.save(path);
    const std::string s = trimmed(slurp(path));
    CHECK(s.rfind("<svg", 0) == 0);
    CHECK(s.size() >= 6);
    CHECK(s.substr(s.size() - 6) == "</svg>");
    CHECK(s.find("<circle cx=\"10\" cy=\"20.5\" r=\"3.25\" fill=\"#abc\"/>") != std::string::npos);
    CHECK(s.find("x2=\"100.12\"") != std::string::npos);
    CHECK(s.find("stroke-dasharray=\"4 2\"") != std::string::npos);
    CHECK(s.find("a &lt; b &amp; c") != std::string::npos);
    CHECK(count_of(s, "<g") == count_of(s, "</g>"));
    CHECK_FALSE(fs::exists(path + ".tmp"));
    CHECK(mhbs::io::detail::compact(-0.001).view() == "0");  // no "-0"
    CHECK(mhbs::io::detail::compact(12.0).view() == "12");
}

TEST_CASE("atomic save replaces an old file and leaves no .tmp", "[io][picture]") {
    const scratch_dir dir("atomic");
    const std::string path = dir.file("pic.svg");
    mhbs::io::write_file_atomically(path, "old");
    mhbs::io::svg_canvas cv(10, 10);
    cv.save(path);
    CHECK(slurp(path).rfind("<svg", 0) == 0);
    CHECK_FALSE(fs::exists(path + ".tmp"));
    std::size_t files = 0;
    for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir.path)) ++files;
    CHECK(files == 1);
    // An unwritable place throws and leaves nothing behind.
    CHECK_THROWS_AS(mhbs::io::write_file_atomically(dir.file("no/such/dir/pic.svg"), "x"), mhbs::error);
}

TEST_CASE("specimen SVG: one <circle per disc, legend, small file", "[io][picture]") {
    const scratch_dir dir("specimen");
    // 24,000 discs on a lattice (the size of a large run) must stay a few MB.
    std::vector<double> x, y, r;
    for (int j = 0; j < 200; ++j)
        for (int i = 0; i < 120; ++i) {
            x.push_back(0.002 + 0.004 * i + 0.0013 * (j % 2));
            y.push_back(0.002 + 0.004 * j);
            r.push_back(0.0018 + 0.0001 * ((i * 7 + j * 3) % 3));
        }
    const auto mosaic = mhbs::io::mosaic_colours(x, y, 0, 0, 0.48, 0.8, 6, 10);
    mhbs::io::specimen_view v;
    v.x = x;
    v.y = y;
    v.r = r;
    v.colour_index = mosaic;
    v.segments = {{0, 0, 0.48, 0}, {0, 0.8, 0.48, 0.8}};
    v.polylines = {{{0, 0}, {0.001, 0.4}, {0, 0.8}}};
    v.marks = {{0.1, 0.1, 1}, {0.2, 0.2, 2}, {0.3, 0.3, 3}, {0.3, 0.35, 3}, {0.4, 0.4, 4}};
    v.force_lines = {{0.1, 0.1, 0.1, 0.104, 100.0}, {0.2, 0.2, 0.204, 0.2, -50.0}};
    v.title = "test specimen";
    const std::string path = dir.file("specimen.svg");
    mhbs::io::write_specimen_svg(v, path, 900);
    const std::string s = trimmed(slurp(path));
    CHECK(s.rfind("<svg", 0) == 0);
    CHECK(s.substr(s.size() - 6) == "</svg>");
    CHECK(count_of(s, "<circle") == x.size());
    CHECK(count_of(s, "<g") == count_of(s, "</g>"));
    CHECK(s.find("shear-tension (2)") != std::string::npos);
    CHECK(s.find("tension (1)") != std::string::npos);
    CHECK(s.find("max |F| = 100 N") != std::string::npos);
    CHECK(s.size() < 3'000'000);
    CHECK_FALSE(fs::exists(path + ".tmp"));
    if (mhbs::io::png_converter_available()) {
        CHECK(mhbs::io::svg_to_png(path, dir.file("specimen.png"), 300));
        CHECK(fs::file_size(dir.file("specimen.png")) > 1000);
        CHECK_FALSE(fs::exists(dir.file("specimen.png.tmp")));
    }
}

TEST_CASE("chart SVG: axes, legend, right axis, circles", "[io][picture]") {
    const scratch_dir dir("chart");
    mhbs::io::chart c{.title = "q & eps_v", .x_label = "eps_a", .y_label = "q", .y2_label = "eps_v"};
    mhbs::io::series q{.name = "q"}, ev{.name = "eps_v", .right_axis = true, .dashed = true};
    for (int k = 0; k <= 15; ++k) {
        q.x.push_back(0.01 * k);
        q.y.push_back(std::sqrt(k));
        ev.x.push_back(0.01 * k);
        ev.y.push_back(-0.001 * k);
    }
    c.lines = {q, ev};
    c.points = {{"A", 0.05, std::sqrt(5.0)}};
    c.circles = {{0.1, 1, 0.03, "", "circle"}};
    const std::string path = dir.file("chart.svg");
    mhbs::io::write_chart_svg(c, path);
    const std::string s = trimmed(slurp(path));
    CHECK(s.rfind("<svg", 0) == 0);
    CHECK(s.substr(s.size() - 6) == "</svg>");
    CHECK(s.find("q &amp; eps_v") != std::string::npos);
    CHECK(s.find("eps_v (right axis)") != std::string::npos);
    CHECK(s.find(">0.15</text>") != std::string::npos);  // last x tick label
    CHECK(s.find("stroke-dasharray") != std::string::npos);
    CHECK(s.find("<ellipse") != std::string::npos);  // circle in data units without equal aspect
    CHECK(count_of(s, "<g") == count_of(s, "</g>"));
}

TEST_CASE("state labels a few pixels apart each sit by their own dot", "[io][picture]") {
    // The 24,000-disc run at 0.015625 1/s: the peak B (2,351 kPa at 0.08 %) at the top of the plot
    // and A (2,215 kPa at 0.10 %) 6 px right and 17 px below it. The old rule put B's label below
    // its dot, beside A's, and A's above its own, beside B's: they read as swapped.
    mhbs::io::chart c{.title = "q", .x_label = "eps_a", .y_label = "q"};
    mhbs::io::series q{.name = "q"};
    for (int k = 0; k <= 200; ++k) {
        const double e = 0.01 * k;
        q.x.push_back(e);
        q.y.push_back(k == 0 ? -4 : e < 0.08 ? 2351 * e / 0.08 : 1500 + 851 * std::exp(-(e - 0.08) / 0.05));
    }
    c.lines = {q};
    c.points = {{"O", 0, -4}, {"B", 0.08, 2351}, {"A", 0.10, 2215}, {"C", 2.0, 1640}};
    const std::string s = mhbs::io::chart_svg(c, 900, 480);  // one panel of stress_strain.png
    const auto attribute = [&](std::size_t at, const std::string& name) {
        const std::size_t p = s.find(name + "=\"", at) + name.size() + 2;
        return std::stod(s.substr(p, s.find('"', p) - p));
    };
    std::vector<std::pair<double, double>> dots;
    for (std::size_t p = s.find("<circle"); p != std::string::npos; p = s.find("<circle", p + 1))
        dots.emplace_back(attribute(p, "cx"), attribute(p, "cy"));
    REQUIRE(dots.size() == 4);
    const char* labels[] = {"O", "B", "A", "C"};
    for (std::size_t k = 0; k < 4; ++k) {
        const std::size_t t = s.rfind("<text", s.find(std::string(">") + labels[k] + "</text>"));
        const bool left = s.substr(t, s.find('>', t) - t).find("text-anchor=\"end\"") != std::string::npos;
        // The label's box: 14 px bold, 0.62 em a character, ascent 0.75 em above the baseline.
        const double x = attribute(t, "x"), y = attribute(t, "y") - 0.375 * 14;
        const double cx = left ? x - 0.31 * 14 : x + 0.31 * 14;
        const auto dist = [&](std::size_t q) { return std::hypot(cx - dots[q].first, y - dots[q].second); };
        for (std::size_t q = 0; q < 4; ++q)
            if (q != k) CHECK(dist(k) < dist(q));
    }
}

TEST_CASE("stacked charts: panels one above the other in one SVG", "[io][picture]") {
    const scratch_dir dir("stacked");
    mhbs::io::chart a{.title = "first"}, b{.title = "second"};
    a.lines = {{.name = "a", .x = {0, 1}, .y = {0, 1}}};
    b.lines = {{.name = "b", .x = {0, 1}, .y = {1, 0}}};
    const std::string path = dir.file("stacked.svg");
    mhbs::io::write_stacked_charts_svg({a, b}, path, 900, 480);
    const std::string s = trimmed(slurp(path));
    CHECK(s.find("height=\"960\"") != std::string::npos);  // two panels of 480 px
    CHECK(s.find("<svg x=\"0\" y=\"0\"") != std::string::npos);
    CHECK(s.find("<svg x=\"0\" y=\"480\"") != std::string::npos);
    CHECK(count_of(s, "<svg") == 3);
    CHECK(count_of(s, "</svg>") == 3);
    CHECK(s.find(">first</text>") < s.find(">second</text>"));
}

TEST_CASE("the drawn breakage rate counts broken bonds per % of axial strain over each interval", "[io][picture]") {
    // 25 rows 1e-4 apart; 3 bonds break per row from row 5 on. Intervals of 1e-3 (10 rows):
    // rows 0-10: 3 * 6 = 18 bonds over 0.1 % -> 180 per %; rows 10-20: 30 -> 300 per %;
    // rows 20-24 (the last, shorter interval): 12 over 0.04 % -> 300 per %.
    std::vector<mhbs::protocol::biaxial_sample> h(25);
    for (std::size_t k = 0; k < h.size(); ++k) {
        h[k].eps_a = 1e-4 * double(k);
        h[k].broken[3] = k >= 5 ? std::int64_t(3 * (k - 4)) : 0;
    }
    const auto [x, y] = mhbs::protocol::breakage_rate_steps(h, 1e-3);
    REQUIRE(x.size() == 6);
    CHECK(x[0] == Approx(0.0));
    CHECK(x[1] == Approx(0.1));
    CHECK(y[0] == Approx(180.0));
    CHECK(y[1] == Approx(180.0));
    CHECK(y[2] == Approx(300.0));
    CHECK(x[5] == Approx(0.24));
    CHECK(y[5] == Approx(300.0));
}

TEST_CASE("the breakage-rate panel's axis starts at zero and its interval fits a short test", "[io][picture]") {
    // A test stopped at 0.3 %: 31 rows 1e-4 apart, bonds formed 1000; 50 bonds break per row up to
    // 0.1 %, 2 per row after. Interval: 0.3 % / 20 = 1.5e-4 (between the 1e-4 row and 0.1 %).
    // Each drawn interval spans two rows (2e-4, the first span of at least 1.5e-4). Rates: 50 per
    // 1e-4 of strain = 50 / 0.01 % = 5,000 per %, and 2 per 1e-4 = 200 per %; drawn from the data
    // alone the axis began near 200, where the quiet intervals sat on the floor and looked like none.
    mhbs::protocol::biaxial_result res;
    res.bonds_initial = 1000;
    res.history.resize(31);
    std::int64_t broken = 0;
    for (std::size_t k = 0; k < res.history.size(); ++k) {
        if (k > 0) broken += k <= 10 ? 50 : 2;
        res.history[k].eps_a = 1e-4 * double(k);
        res.history[k].broken[2] = broken;
    }
    CHECK(mhbs::protocol::breakage_rate_interval(res.history) == Approx(1.5e-4));
    const auto panels = mhbs::protocol::stress_strain_charts(res);
    REQUIRE(panels.size() == 2);
    REQUIRE(panels[1].y2_range.has_value());
    CHECK(panels[1].y2_range->lo == 0.0);
    CHECK(panels[1].y2_range->hi == Approx(1.05 * 5000.0));
    CHECK(panels[1].lines[1].name.find("per 0.015 % interval") != std::string::npos);
    // A 15 % test keeps 0.1 % intervals; an unbonded one has no rate panel.
    std::vector<mhbs::protocol::biaxial_sample> long_test(2);
    long_test[1].eps_a = 0.15;
    CHECK(mhbs::protocol::breakage_rate_interval(long_test) == Approx(1e-3));
    res.bonds_initial = 0;
    CHECK(mhbs::protocol::stress_strain_charts(res).size() == 1);
}

TEST_CASE("png conversion fails softly for a missing input", "[io][picture]") {
    const scratch_dir dir("png");
    CHECK_FALSE(mhbs::io::svg_to_png(dir.file("missing 'quoted'.svg"), dir.file("out.png")));
    CHECK_FALSE(fs::exists(dir.file("out.png")));
    CHECK(mhbs::io::detail::shell_quote("it's") == "'it'\\''s'");
}
