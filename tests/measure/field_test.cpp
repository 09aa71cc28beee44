// Fields on a grid of circles: a hydrostatic lattice gives uniform fields; a lattice sheared along
// an inclined slip line gives a shear-strain band the detector finds at the right angle; CSV and
// pictures are written (kept in $MHBS_KEEP_PICTURES when that is set, to look at them).
#include <unistd.h>  // getpid: one scratch folder per test process (ctest runs them side by side)

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>
#include <vector>

#include "measure/measure_support.hpp"
#include "mhbs/io/png.hpp"
#include "mhbs/measure/field_grid.hpp"
#include "mhbs/measure/field_pictures.hpp"
#include "mhbs/measure/shear_band.hpp"

using namespace measure_test;
namespace m = mhbs::measure;
namespace fs = std::filesystem;

namespace {

struct picture_dir {
    fs::path path;
    bool keep;
    picture_dir() {
        const char* k = std::getenv("MHBS_KEEP_PICTURES");
        keep = k && *k;
        path = keep ? fs::path(k) : fs::temp_directory_path() / ("mhbs_measure_field_test_" + std::to_string(::getpid()));
        fs::create_directories(path);
    }
    ~picture_dir() {
        if (!keep) fs::remove_all(path);
    }
    [[nodiscard]] std::string file(const std::string& n) const { return (path / n).string(); }
};

std::vector<double> column(const mhbs::aligned_vector<double>& v, std::size_t n) { return {v.begin(), v.begin() + std::ptrdiff_t(n)}; }

}  // namespace

TEST_CASE("hydrostatic lattice: uniform void ratio, coordination and isotropic stress on the grid", "[measure][field]") {
    const double r = 0.004, p = 1e6, F = 2 * p * r / std::sqrt(3.0);
    auto hx = hexagonal_lattice(30, r, 0.1);
    auto c = touching_pairs(hx, 2.01 * r);
    set_forces(c, hx, F);
    const auto g = m::grid_layout::covering(-0.15, -0.15, 0.15, 0.15, 0.05, 0.05);
    CHECK(g.nx == 6);
    CHECK(g.ny == 6);
    const auto f = m::measure_fields(g, hx, c);
    const double e_hex = (1 - std::numbers::pi / (2 * std::sqrt(3.0))) / (std::numbers::pi / (2 * std::sqrt(3.0)));
    for (std::size_t k = 0; k < g.size(); ++k) {
        CHECK(f.void_ratio[k] == Approx(e_hex).epsilon(0.05));
        CHECK(f.coordination[k] == Approx(6.0));
        CHECK(f.sigma_xx[k] == Approx(p).epsilon(0.03));
        CHECK(f.sigma_yy[k] == Approx(p).epsilon(0.03));
        CHECK(std::abs(f.sigma_xy[k]) < 0.01 * p);
        CHECK(f.apr[k] == 0.0);
    }
    picture_dir dir;
    m::write_fields_csv(f, dir.file("fields.csv"));
    std::ifstream in(dir.file("fields.csv"));
    std::string header, line;
    std::getline(in, header);
    CHECK(header.rfind("ix,iy,x,y,radius,discs,void_ratio", 0) == 0);
    int rows = 0;
    while (std::getline(in, line)) ++rows;
    CHECK(rows == 36);
}

TEST_CASE("a lattice slipping along an inclined line shows a shear band at that angle", "[measure][field][band]") {
    // Discs of a 400 x 800 mm specimen (square lattice, r = 3.8 mm) move rigidly on either side of a
    // slip line through the centre at 60 degrees: the upper side slides by 6 mm along the line,
    // spread over a zone of 30 mm (linear ramp). Rotations: the zone spins by the shear angle.
    const double r = 0.0038, angle = 60 * std::numbers::pi / 180, zone = 0.03, slip = 0.006;
    store before, after;
    const double ux = std::cos(angle), uy = std::sin(angle);
    std::vector<double> x0, y0, x1, y1, rot0, rot1, rr;
    for (double y = r; y < 0.8; y += 2 * r)
        for (double x = r; x < 0.4; x += 2 * r) {
            const double d = -(x - 0.2) * uy + (y - 0.4) * ux;  // signed distance to the slip line
            const double s = slip * std::clamp(d / zone + 0.5, 0.0, 1.0);
            x0.push_back(x), y0.push_back(y), x1.push_back(x + s * ux), y1.push_back(y + s * uy);
            rot0.push_back(0);
            rot1.push_back(std::abs(d) < 0.5 * zone ? -slip / zone : 0.0);
            rr.push_back(r);
        }
    const auto g = m::grid_layout::covering(0, 0, 0.4, 0.8, 0.01, 0.012);
    m::field_set f(g);
    m::add_velocity(f, x0, y0, x1, y1, 1.0);
    std::vector<std::array<std::uint32_t, 2>> pairs;
    for (std::uint32_t i = 0; i < x1.size(); ++i)
        for (std::uint32_t j = i + 1; j < x1.size() && j < i + 120; ++j)
            if (std::hypot(x1[j] - x1[i], y1[j] - y1[i]) < 2.05 * r) pairs.push_back({i, j});
    m::add_interval_rotation(f, x0, y0, rot0, x1, y1, rot1, rr, pairs, 1.0);
    const auto gamma = m::shear_strain_field(f);
    m::band_options o;
    o.d50 = 2 * r;
    o.max_bands = 1;
    const auto a = m::detect_bands(gamma, o);
    REQUIRE(a.bands.size() == 1);
    CHECK(a.bands[0].angle_deg == Approx(60).margin(1.0));
    // The measured band is the zone blurred by the circles (radius 12 mm): wider than 30 mm, same order.
    CHECK(a.bands[0].thickness > 0.8 * zone);
    CHECK(a.bands[0].thickness < 2.0 * zone);
    const auto apr = m::detect_bands(m::absolute(f.field(f.apr)), o);
    REQUIRE(apr.bands.size() == 1);
    CHECK(apr.bands[0].angle_deg == Approx(60).margin(1.0));

    picture_dir dir;
    m::field_picture pic;
    pic.discs = {x1, y1, rr};
    pic.bands = a.bands;
    pic.title = "Shear strain, synthetic slip at 60 deg";
    pic.unit = "gamma";
    m::write_field_map_svg(gamma, pic, dir.file("shear_strain.svg"));
    pic.title = "APR (interval), synthetic";
    pic.unit = "rad";
    pic.scale = m::colour_scale::diverging;
    m::write_field_map_svg(f.field(f.apr), pic, dir.file("apr.svg"));
    pic.title = "Displacement arrows";
    pic.unit = "m";
    m::write_velocity_arrows_svg(f, pic, dir.file("velocity.svg"));
    CHECK(fs::file_size(dir.file("shear_strain.svg")) > 1000);
    CHECK(fs::file_size(dir.file("velocity.svg")) > 1000);
    if (dir.keep)
        for (const char* n : {"shear_strain", "apr", "velocity"})
            mhbs::io::svg_to_png(dir.file(std::string(n) + ".svg"), dir.file(std::string(n) + ".png"));
}

TEST_CASE("stress crosses and breakage map are written", "[measure][field]") {
    const double r = 0.004, F = 100;
    auto sq = square_lattice(40, r);
    auto c = touching_pairs(sq, 2.01 * r);
    set_forces(c, sq, F);
    for (std::size_t k = 0; k < c.size(); ++k)  // vertical contacts carry 3x: sigma_1 vertical
        if (std::abs(sq.x[c.j[k]] - sq.x[c.i[k]]) < 1e-9) c.fn[k] *= 3, c.fx[k] *= 3, c.fy[k] *= 3;
    const auto g = m::grid_layout::covering(-0.14, -0.14, 0.14, 0.14, 0.04, 0.03);
    auto f = m::measure_fields(g, sq, c);
    for (std::size_t k = 0; k < g.size(); ++k) {
        CHECK(std::abs(f.angle_deg[k]) == Approx(90).margin(1e-6));
        CHECK(f.sigma_1[k] == Approx(3 * f.sigma_3[k]).epsilon(0.03));
    }
    std::vector<std::array<double, 2>> broken{{0.0, 0.0}, {0.001, 0.002}, {0.1, 0.1}};
    m::add_bond_breakage(f, broken);
    const auto centre = g.index(g.nx / 2, g.ny / 2);
    CHECK(f.breakage_density[centre] > 0);
    picture_dir dir;
    const auto x = column(sq.x, sq.size()), y = column(sq.y, sq.size()), rr = column(sq.r, sq.size());
    m::field_picture pic;
    pic.discs = {x, y, rr};
    pic.title = "Principal stress, square lattice, vertical load 3x";
    m::write_stress_crosses_svg(f, pic, dir.file("crosses.svg"));
    pic.title = "Bond breakage density";
    pic.unit = "1/m^2";
    m::write_field_map_svg(f.field(f.breakage_density), pic, dir.file("breakage.svg"));
    CHECK(fs::exists(dir.file("crosses.svg")));
    if (dir.keep)
        for (const char* n : {"crosses", "breakage"})
            mhbs::io::svg_to_png(dir.file(std::string(n) + ".svg"), dir.file(std::string(n) + ".png"));
}
