// Draws the three kinds of picture mhbs makes, from made-up data, so the picture layer can be seen
// without running a simulation:
//   chart.svg     q and eps_v against eps_a (left and right axes) with states O A B C D E;
//   mohr.svg      Mohr circles, peak points and a Mohr-Coulomb line at equal aspect;
//   specimen.svg  ~2,000 discs in a 0.4 x 0.8 m box with a mosaic sheared along a band, broken
//                 bonds in the band and force chains.
// Each SVG is also converted to PNG when rsvg-convert is installed.
//
// Usage: picture_demo [output directory, default out/picture_demo]
#include <array>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "mhbs/io/chart.hpp"
#include "mhbs/io/png.hpp"
#include "mhbs/io/specimen_picture.hpp"

namespace {

void convert(const std::string& svg) {
    const std::string png = svg.substr(0, svg.size() - 4) + ".png";
    if (mhbs::io::svg_to_png(svg, png)) fmt::print("wrote {} and {}\n", svg, png);
    else fmt::print("wrote {} (no PNG: rsvg-convert missing or failed)\n", svg);
}

// A drained triaxial-like response: hardening to a peak, softening to a residual, contraction then
// dilation. q in MPa, strains in %.
void stress_strain_chart(const std::string& dir) {
    mhbs::io::series q{.name = "deviator stress q", .colour = "#1f77b4"};
    mhbs::io::series ev{.name = "volumetric strain", .colour = "#d62728", .right_axis = true, .dashed = true};
    const double qp = 2.6, qr = 1.8, ep = 2.5;
    auto q_of = [&](double e) { return qr * (1 - std::exp(-e / 0.8)) + (qp - qr) * (e / ep) * std::exp(1 - e / ep); };
    auto ev_of = [](double e) { return 0.6 * (1 - std::exp(-e / 0.6)) - 0.12 * std::max(0.0, e - 1.0); };
    for (int k = 0; k <= 300; ++k) {
        const double e = 15.0 * k / 300;
        q.x.push_back(e);
        q.y.push_back(q_of(e));
        ev.x.push_back(e);
        ev.y.push_back(ev_of(e));
    }
    mhbs::io::chart c{.title = "Biaxial compression, sigma3 = 1 MPa (made-up data)",
                      .x_label = "axial strain eps_a (%)",
                      .y_label = "deviator stress q (MPa)",
                      .y2_label = "volumetric strain eps_v (%)"};
    c.lines = {q, ev};
    const std::array<std::pair<const char*, double>, 6> states{
        {{"O", 0.0}, {"A", 0.6}, {"B", 2.5}, {"C", 5.0}, {"D", 10.0}, {"E", 15.0}}};
    for (const auto& [label, e] : states) c.points.push_back({label, e, q_of(e)});
    mhbs::io::write_chart_svg(c, dir + "/chart.svg");
    convert(dir + "/chart.svg");
}

void mohr_chart(const std::string& dir) {
    const double phi = 30 * std::numbers::pi / 180, coh = 0.4;  // MPa
    mhbs::io::chart c{.title = "Mohr circles at peak (made-up data)",
                      .x_label = "normal stress sigma (MPa)",
                      .y_label = "shear stress tau (MPa)"};
    c.equal_aspect = true;
    mhbs::io::series tangent{.name = "peak states", .colour = "#111", .scatter = true, .width = 3};
    for (double s3 : {1.0, 2.0, 3.0}) {
        // Circle tangent to tau = c + sigma tan(phi): radius R with (centre sin phi + c cos phi) = R.
        const double centre = (s3 + coh * std::cos(phi)) / (1 - std::sin(phi));
        const double radius = centre - s3;
        c.circles.push_back({centre, 0, radius, "", fmt::format("sigma3 = {:.0f} MPa", s3)});
        tangent.x.push_back(centre - radius * std::sin(phi));
        tangent.y.push_back(radius * std::cos(phi));
    }
    mhbs::io::series envelope{.name = "Mohr-Coulomb, c = 0.4 MPa, phi = 30 deg", .colour = "#444", .dashed = true};
    for (double s : {0.0, 14.0}) {
        envelope.x.push_back(s);
        envelope.y.push_back(coh + s * std::tan(phi));
    }
    c.lines = {envelope, tangent};
    c.y_range = mhbs::io::axis_range{0, 7};
    mhbs::io::write_chart_svg(c, dir + "/mohr.svg");
    convert(dir + "/mohr.svg");
}

void specimen(const std::string& dir) {
    // A jittered triangular lattice of spacing d in 0.4 x 0.8 m: each disc (r in [0.36, 0.49] d)
    // moves at most 0.5 d - r from its site, so no two discs can overlap; random yet dense.
    const double w = 0.4, h = 0.8, d = 0.0136;
    std::vector<double> x, y, r;
    std::mt19937_64 rng(42);
    std::uniform_real_distribution<double> u(0, 1);
    const double row_h = d * std::sqrt(3.0) / 2;
    for (int j = 0; (j + 0.5) * row_h < h; ++j)
        for (int i = 0; (i + 0.5 + 0.5 * (j % 2)) * d < w; ++i) {
            const double ri = d * (0.36 + 0.13 * u(rng));
            const double jitter = (0.5 * d - ri) * u(rng), a = 2 * std::numbers::pi * u(rng);
            x.push_back((i + 0.5 + 0.5 * (j % 2)) * d + jitter * std::cos(a));
            y.push_back((j + 0.5) * row_h + jitter * std::sin(a));
            r.push_back(ri);
        }
    const std::vector<std::uint32_t> mosaic = mhbs::io::mosaic_colours(x, y, 0, 0, w, h, 8, 16);

    // Contacts-to-be: pairs with a small gap (before the band moves them).
    struct pair_ij {
        std::size_t i, j;
    };
    std::vector<pair_ij> pairs;
    for (std::size_t i = 0; i < r.size(); ++i)
        for (std::size_t j = i + 1; j < r.size(); ++j)
            if (std::hypot(x[i] - x[j], y[i] - y[j]) < 1.12 * (r[i] + r[j])) pairs.push_back({i, j});

    // A shear band through the centre at 55 degrees: the two sides slide 30 mm past each other.
    const double angle = 55 * std::numbers::pi / 180, tx = std::cos(angle), ty = std::sin(angle);
    const double slip = 0.05, band = 0.012;
    auto across = [&](double px, double py) { return (px - 0.5 * w) * -ty + (py - 0.5 * h) * tx; };
    auto shift = [&](double px, double py) { return 0.5 * slip * std::tanh(across(px, py) / band); };
    std::vector<double> xd(x), yd(y);
    for (std::size_t i = 0; i < r.size(); ++i) {
        const double s = shift(x[i], y[i]);
        xd[i] += s * tx;
        yd[i] += s * ty;
    }

    mhbs::io::specimen_view v;
    v.x = xd;
    v.y = yd;
    v.r = r;
    v.colour_index = mosaic;
    v.title = "Biaxial specimen, mosaic sheared along a band (made-up data)";
    v.segments = {{-0.01, 0.5 * slip * ty * -1, w + 0.01, 0.5 * slip * ty * -1}, {-0.01, h + 0.5 * slip * ty, w + 0.01, h + 0.5 * slip * ty}};
    for (double side : {0.0, w}) {  // membranes follow the displacement field
        std::vector<std::array<double, 2>> chain;
        for (int k = 0; k <= 80; ++k) {
            const double py = h * k / 80, s = shift(side, py);
            chain.push_back({side + s * tx, py + s * ty});
        }
        v.polylines.push_back(chain);
    }
    std::lognormal_distribution<double> magnitude(0, 0.6);
    for (const auto& [i, j] : pairs) {
        const double mx = 0.5 * (xd[i] + xd[j]), my = 0.5 * (yd[i] + yd[j]);
        const double d = std::abs(across(0.5 * (x[i] + x[j]), 0.5 * (y[i] + y[j])));
        if (d < 2 * band && u(rng) < 0.35 * std::exp(-d / band)) {  // bonds broke in the band
            const double p = u(rng);
            v.marks.push_back({mx, my, p < 0.35 ? 1.0 : p < 0.55 ? 2.0 : p < 0.85 ? 3.0 : 4.0});
            continue;
        }
        const double ny_ = std::abs(yd[i] - yd[j]) / std::hypot(xd[i] - xd[j], yd[i] - yd[j]);
        const double f = 500 * magnitude(rng) * (0.15 + ny_ * ny_ * ny_);  // vertical loading: vertical chains
        v.force_lines.push_back({xd[i], yd[i], xd[j], yd[j], u(rng) < 0.08 ? -0.8 * f : f});
    }
    mhbs::io::write_specimen_svg(v, dir + "/specimen.svg");
    fmt::print("specimen: {} discs, {} marks, {} force lines\n", r.size(), v.marks.size(), v.force_lines.size());
    convert(dir + "/specimen.svg");
}

}  // namespace

int main(int argc, char** argv) {
    const std::string dir = argc > 1 ? argv[1] : "out/picture_demo";
    std::filesystem::create_directories(dir);
    stress_strain_chart(dir);
    mohr_chart(dir);
    specimen(dir);
    return 0;
}
