// Pictures of measurement fields, drawn with the SVG canvas of io/: a coloured map of one scalar
// field (void ratio, APR, bond breakage, shear strain), principal stress crosses, velocity arrows,
// each with the detected bands drawn on top when given. Force chains and the mosaic are
// io/specimen_picture.hpp's (`force_lines`, `mosaic_colours`).
//
// Cold path: plain data in, non-template inline functions, one SVG per call.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <span>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "mhbs/io/svg_canvas.hpp"
#include "mhbs/measure/band_membership.hpp"
#include "mhbs/measure/field_grid.hpp"
#include "mhbs/measure/scalar_field.hpp"
#include "mhbs/measure/shear_band.hpp"

namespace mhbs::measure {

enum class colour_scale { sequential, diverging };

/// Discs drawn faintly under a field picture.
struct disc_layer {
    std::span<const double> x{}, y{}, r{};
};

struct field_picture {
    std::string title{}, unit{};
    colour_scale scale = colour_scale::sequential;
    disc_layer discs{};
    std::vector<band> bands{};  // drawn as centre lines with their thickness
    int width_px = 620;
};

namespace detail {

/// Colour at u in [0, 1]: a viridis-like ramp, or blue-white-red.
inline std::string ramp_colour(double u, colour_scale s) {
    static constexpr std::array<std::array<double, 3>, 5> seq{
        {{68, 1, 84}, {59, 82, 139}, {33, 145, 140}, {94, 201, 98}, {253, 231, 37}}};
    static constexpr std::array<std::array<double, 3>, 5> div{
        {{33, 102, 172}, {146, 197, 222}, {247, 247, 247}, {244, 165, 130}, {178, 24, 43}}};
    const auto& st = s == colour_scale::sequential ? seq : div;
    if (!std::isfinite(u)) return "#d9d9d9";
    u = std::clamp(u, 0.0, 1.0) * 4;
    const int k = std::min(3, int(u));
    const double f = u - k;
    int c[3];
    for (int q = 0; q < 3; ++q) c[q] = int(std::lround(st[std::size_t(k)][std::size_t(q)] * (1 - f) + st[std::size_t(k + 1)][std::size_t(q)] * f));
    return fmt::format("#{:02x}{:02x}{:02x}", c[0], c[1], c[2]);
}

struct field_canvas {
    io::svg_canvas canvas;
    io::view_transform t;
    double legend_x;
};

inline field_canvas open_field_canvas(const grid_layout& g, const field_picture& p, double legend_w) {
    const double W = p.width_px, outer = 14, title_h = p.title.empty() ? outer : 40;
    const double area_w = W - 2 * outer - legend_w;
    const double area_h = area_w * (g.y1() - g.y0) / (g.x1() - g.x0);
    const double H = title_h + area_h + outer;
    field_canvas f{io::svg_canvas(W, H), io::fit_view(g.x0, g.y0, g.x1(), g.y1(), io::pixel_rect{outer, title_h, area_w, area_h}),
            W - legend_w};
    if (!p.title.empty()) f.canvas.text(outer, 26, p.title, {16, io::text_anchor::start, "#111", true});
    return f;
}

/// Everything between begin_clip and end_clip is cut to the grid rectangle (discs and band lines
/// beyond the measured region would otherwise spill over the title and legend).
inline void begin_clip(field_canvas& f, const grid_layout& g) {
    f.canvas.clip_rect("grid-area", f.t.px(g.x0), f.t.py(g.y1()), f.t.length(g.x1() - g.x0), f.t.length(g.y1() - g.y0));
    f.canvas.open_group("clip-path=\"url(#grid-area)\"");
}
inline void end_clip(field_canvas& f) { f.canvas.close_group(); }

inline void draw_discs(field_canvas& f, const disc_layer& d, std::string_view fill, double opacity) {
    const std::size_t n = std::min({d.x.size(), d.y.size(), d.r.size()});
    if (n == 0) return;
    f.canvas.open_group(fmt::format("fill=\"{}\" fill-opacity=\"{}\"", fill, opacity));
    for (std::size_t k = 0; k < n; ++k) f.canvas.circle(f.t.px(d.x[k]), f.t.py(d.y[k]), f.t.length(d.r[k]));
    f.canvas.close_group();
}

inline void draw_bands(field_canvas& f, const std::vector<band>& bands) {
    for (const auto& b : bands) {
        const auto o = band_edges(b);
        if (!o) continue;
        auto draw = [&](const band_line& l, const io::stroke_style& style) {
            f.canvas.line(f.t.px(l.x0), f.t.py(l.y0), f.t.px(l.x1), f.t.py(l.y1), style);
        };
        draw(o->lower, io::stroke_style{"#000", 1.2, 0.9, "5 4"});
        draw(o->upper, io::stroke_style{"#000", 1.2, 0.9, "5 4"});
        draw(o->centre, io::stroke_style{"#000", 1.6, 0.9});
        f.canvas.text(f.t.px(b.cx) + 6, f.t.py(b.cy) - 6,
                      fmt::format("{:.1f}\u00b0, {:.1f} D50", b.inclination_deg, b.thickness_d50),
                      {12, io::text_anchor::start, "#000", true});
    }
}

inline void colour_bar(field_canvas& f, double lo, double hi, const field_picture& p, double top) {
    auto& cv = f.canvas;
    const double x = f.legend_x + 10, h = 220, w = 18;
    for (int k = 0; k < 44; ++k) {
        const double u0 = 1 - (k + 1) / 44.0;
        cv.rect(x, top + h * k / 44.0, w, h / 44.0 + 0.5, ramp_colour(u0 + 0.5 / 44, p.scale));
    }
    cv.rect(x, top, w, h, "none", io::stroke_style{"#555", 0.8});
    const io::text_style ts{12, io::text_anchor::start, "#222"};
    for (int k = 0; k <= 4; ++k) {
        const double v = hi - (hi - lo) * k / 4.0;
        cv.text(x + w + 5, top + h * k / 4.0 + 4, fmt::format("{:.3g}", v), ts);
    }
    if (!p.unit.empty()) cv.text(x, top - 8, p.unit, {12, io::text_anchor::start, "#222", true});
}

}  // namespace detail

/// A map of one scalar field: each cell a coloured square; NaN cells grey. Diverging scales are
/// symmetric about zero.
inline void write_field_map_svg(const scalar_field& f, const field_picture& p, const std::string& path) {
    const auto& g = f.grid;
    auto fr = detail::open_field_canvas(g, p, 120);
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (double v : f.value)
        if (std::isfinite(v)) lo = std::min(lo, v), hi = std::max(hi, v);
    if (!(lo <= hi)) lo = 0, hi = 1;
    if (p.scale == colour_scale::diverging) {
        const double m = std::max(std::abs(lo), std::abs(hi));
        lo = -m, hi = m;
    }
    if (hi == lo) hi = lo + 1;
    const double s = fr.t.length(g.spacing);
    detail::begin_clip(fr, g);
    for (std::size_t k = 0; k < g.size(); ++k) {
        const double u = (f.value[k] - lo) / (hi - lo);
        fr.canvas.rect(fr.t.px(g.cx(g.ix(k))) - 0.5 * s, fr.t.py(g.cy(g.iy(k))) - 0.5 * s, s + 0.3, s + 0.3,
                       detail::ramp_colour(u, p.scale));
    }
    detail::draw_discs(fr, p.discs, "#000", 0.08);
    detail::draw_bands(fr, p.bands);
    detail::end_clip(fr);
    fr.canvas.rect(fr.t.px(g.x0), fr.t.py(g.y1()), fr.t.length(g.x1() - g.x0), fr.t.length(g.y1() - g.y0), "none",
                   io::stroke_style{"#333", 1});
    detail::colour_bar(fr, lo, hi, p, 70);
    fr.canvas.save(path);
}

/// Principal stress crosses: at each circle, a bar along sigma_1 (dark red) and one along sigma_3
/// (blue), lengths proportional to the values (compression; tension dashed).
inline void write_stress_crosses_svg(const field_set& f, const field_picture& p, const std::string& path) {
    const auto& g = f.grid;
    auto fr = detail::open_field_canvas(g, p, 150);
    detail::begin_clip(fr, g);
    detail::draw_discs(fr, p.discs, "#9aa386", 0.35);
    double smax = 0;
    for (std::size_t k = 0; k < g.size(); ++k)
        if (std::isfinite(f.sigma_1[k])) smax = std::max({smax, std::abs(f.sigma_1[k]), std::abs(f.sigma_3[k])});
    const double arm = 0.48 * fr.t.length(g.spacing);
    for (std::size_t k = 0; k < g.size(); ++k) {
        if (!std::isfinite(f.sigma_1[k]) || smax <= 0) continue;
        const double x = fr.t.px(g.cx(g.ix(k))), y = fr.t.py(g.cy(g.iy(k)));
        const double a = f.angle_deg[k] * std::numbers::pi / 180;
        const double c = std::cos(a), s = std::sin(a);  // pixel y is down
        for (int which = 0; which < 2; ++which) {
            const double v = which == 0 ? f.sigma_1[k] : f.sigma_3[k];
            const double L = arm * std::abs(v) / smax;
            const double ux = which == 0 ? c : -s, uy = which == 0 ? -s : -c;
            fr.canvas.line(x - L * ux, y - L * uy, x + L * ux, y + L * uy,
                           io::stroke_style{which == 0 ? "#8b0000" : "#0a3cff", 2.0, 1, v < 0 ? "3 2" : ""});
        }
    }
    detail::draw_bands(fr, p.bands);
    detail::end_clip(fr);
    auto& cv = fr.canvas;
    const double lx = fr.legend_x + 8;
    cv.line(lx, 80, lx + 26, 80, io::stroke_style{"#8b0000", 2.5});
    cv.text(lx + 32, 84, "sigma_1", {12});
    cv.line(lx, 102, lx + 26, 102, io::stroke_style{"#0a3cff", 2.5});
    cv.text(lx + 32, 106, "sigma_3", {12});
    cv.text(lx, 130, fmt::format("max {:.3g} MPa", smax / 1e6), {12});
    cv.save(path);
}

/// Velocity arrows: one per circle, length proportional to |v| (the largest spans 0.9 cell).
inline void write_velocity_arrows_svg(const field_set& f, const field_picture& p, const std::string& path) {
    const auto& g = f.grid;
    auto fr = detail::open_field_canvas(g, p, 150);
    detail::begin_clip(fr, g);
    detail::draw_discs(fr, p.discs, "#7f98b0", 0.3);
    double vmax = 0;
    for (std::size_t k = 0; k < g.size(); ++k)
        if (std::isfinite(f.vx[k])) vmax = std::max(vmax, std::hypot(f.vx[k], f.vy[k]));
    const double L = 0.9 * fr.t.length(g.spacing);
    for (std::size_t k = 0; k < g.size(); ++k) {
        if (!std::isfinite(f.vx[k]) || vmax <= 0) continue;
        const double x = fr.t.px(g.cx(g.ix(k))), y = fr.t.py(g.cy(g.iy(k)));
        const double ex = x + L * f.vx[k] / vmax, ey = y - L * f.vy[k] / vmax;
        fr.canvas.arrow(x, y, ex, ey, io::stroke_style{"#111", 1.3}, 6);
    }
    detail::draw_bands(fr, p.bands);
    detail::end_clip(fr);
    fr.canvas.text(fr.legend_x + 8, 84, fmt::format("max |v| = {:.3g}", vmax), {12});
    if (!p.unit.empty()) fr.canvas.text(fr.legend_x + 8, 102, p.unit, {12});
    fr.canvas.save(path);
}

}  // namespace mhbs::measure
