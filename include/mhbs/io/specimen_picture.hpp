// A picture of a specimen: discs coloured by a mosaic, platens and walls, membrane chains, broken
// bonds by failure kind, and force chains.
//
// Why a mosaic: colour discs by the checkerboard block they started in, and any localised shear
// shows as blocks offset along a band, which uniform colours or displacement arrows show poorly.
// The palette is four muted colours laid out so light and dark alternate like a chess board while
// hue changes by row; broken bonds and forces are saturated on top, so they read over the discs.
//
// Plain data in (spans and vectors), so any program can draw a specimen without simulation types.
// Discs of one colour share a `<g fill>` and each disc is one short `<circle>`: 24,000 discs make
// about 1.2 MB of SVG. Marks of one kind are one `<path>`, so the only `<circle>`s are discs.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <iterator>
#include <limits>
#include <span>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "mhbs/io/svg_canvas.hpp"

namespace mhbs::io {

/// Everything a specimen picture shows, in world units (metres, newtons).
struct specimen_view {
    std::span<const double> x{}, y{}, r{};
    std::span<const std::uint32_t> colour_index{};  ///< per disc, e.g. a mosaic block id; empty = one colour
    std::vector<std::array<double, 4>> segments{};  ///< x0, y0, x1, y1: platens, walls
    std::vector<std::vector<std::array<double, 2>>> polylines{};  ///< membrane chains
    /// x, y, kind: broken-bond markers; kind 1 tension, 2 compression, 3 shear-tension,
    /// 4 shear-compression.
    std::vector<std::array<double, 3>> marks{};
    /// x0, y0, x1, y1, signed force: > 0 compression, < 0 tension.
    std::vector<std::array<double, 5>> force_lines{};
    std::string title{};
};

/// Muted mosaic colours. Index = (column % 2) + 2 (row % 2): 0 and 3 light, 1 and 2 dark.
inline constexpr std::array<const char*, 4> mosaic_palette{"#eadfc4", "#7f98b0", "#9aa386", "#d3dde6"};

/// Saturated colours of broken-bond kinds 1..4 (index 0 unused).
inline constexpr std::array<const char*, 5> bond_mark_colours{"#000", "#0096c7", "#ff7b00", "#7b2cbf", "#e0007a"};
inline constexpr std::array<const char*, 5> bond_mark_names{"unknown", "tension", "compression", "shear-tension",
                                                            "shear-compression"};
inline constexpr const char* compression_colour = "#8b0000";
inline constexpr const char* tension_colour = "#0a3cff";

/// Checkerboard block id of each disc from its (initial) position in the rectangle
/// [x0, x1] x [y0, y1] cut into `columns` x `rows` blocks: id = (column % 2) + 2 (row % 2), so
/// neighbouring blocks always differ and light/dark alternate like a chess board. Discs outside
/// the rectangle take the nearest block.
[[nodiscard]] inline std::vector<std::uint32_t> mosaic_colours(std::span<const double> x, std::span<const double> y,
                                                             double x0, double y0, double x1, double y1,
                                                             int columns, int rows) {
    columns = std::max(columns, 1);
    rows = std::max(rows, 1);
    const double bw = (x1 - x0) / columns, bh = (y1 - y0) / rows;
    std::vector<std::uint32_t> id(std::min(x.size(), y.size()));
    for (std::size_t i = 0; i < id.size(); ++i) {
        const int c = bw > 0 ? std::clamp(static_cast<int>(std::floor((x[i] - x0) / bw)), 0, columns - 1) : 0;
        const int r = bh > 0 ? std::clamp(static_cast<int>(std::floor((y[i] - y0) / bh)), 0, rows - 1) : 0;
        id[i] = static_cast<std::uint32_t>(c % 2 + 2 * (r % 2));
    }
    return id;
}

namespace detail {

/// Appends one mark of `kind` centred at (x, y), half-size `s`, to a path string.
inline void append_mark(std::string& d, int kind, double x, double y, double s) {
    using c = svg_canvas;
    switch (kind) {
        case 1:  // x-cross
            fmt::format_to(std::back_inserter(d), "M{} {}l{} {}M{} {}l{} {}", c::n(x - s), c::n(y - s), c::n(2 * s),
                           c::n(2 * s), c::n(x - s), c::n(y + s), c::n(2 * s), c::n(-2 * s));
            break;
        case 3:  // plus
            fmt::format_to(std::back_inserter(d), "M{} {}h{}M{} {}v{}", c::n(x - s), c::n(y), c::n(2 * s), c::n(x),
                           c::n(y - s), c::n(2 * s));
            break;
        case 4:  // diamond
            fmt::format_to(std::back_inserter(d), "M{} {}l{} {}l{} {}l{} {}z", c::n(x), c::n(y - s), c::n(s), c::n(s),
                           c::n(-s), c::n(s), c::n(-s), c::n(-s));
            break;
        default:  // dot (kind 2 and unknown kinds), two arcs
            fmt::format_to(std::back_inserter(d), "M{} {}a{} {} 0 1 0 {} 0a{} {} 0 1 0 {} 0", c::n(x - 0.8 * s), c::n(y),
                           c::n(0.8 * s), c::n(0.8 * s), c::n(1.6 * s), c::n(0.8 * s), c::n(0.8 * s), c::n(-1.6 * s));
    }
}

/// Crosses are stroked, dots and diamonds filled; all get a thin white rim to stand out.
inline void draw_marks(svg_canvas& cv, int kind, const std::string& d, double s) {
    if (d.empty()) return;
    const std::string_view col = bond_mark_colours[static_cast<std::size_t>(std::clamp(kind, 0, 4))];
    const bool stroked = kind == 1 || kind == 3;
    if (stroked) {
        cv.path(d, "none", stroke_style{"white", std::max(1.0, 0.45 * s) + 1.6, 0.85});
        cv.path(d, "none", stroke_style{col, std::max(1.0, 0.45 * s)});
    } else {
        cv.path(d, col, stroke_style{"white", 0.8});
    }
}

}  // namespace detail

/// Writes the specimen as an SVG `width_px` wide (height from the specimen's aspect) to `path`.
inline void write_specimen_svg(const specimen_view& v, const std::string& path, int width_px = 800) {
    const std::size_t n = std::min({v.x.size(), v.y.size(), v.r.size()});

    // World extent: discs, segments, membranes.
    double x0 = std::numeric_limits<double>::infinity(), x1 = -x0, y0 = x0, y1 = -x0;
    auto grow = [&](double x, double y, double pad) {
        if (!std::isfinite(x) || !std::isfinite(y)) return;
        x0 = std::min(x0, x - pad);
        x1 = std::max(x1, x + pad);
        y0 = std::min(y0, y - pad);
        y1 = std::max(y1, y + pad);
    };
    double r_sum = 0;
    for (std::size_t i = 0; i < n; ++i) {
        grow(v.x[i], v.y[i], v.r[i]);
        r_sum += v.r[i];
    }
    for (const auto& s : v.segments) {
        grow(s[0], s[1], 0);
        grow(s[2], s[3], 0);
    }
    for (const auto& pl : v.polylines)
        for (const auto& p : pl) grow(p[0], p[1], 0);
    if (!(x0 < x1 && y0 < y1)) x0 = y0 = 0, x1 = y1 = 1;
    const double pad = 0.01 * std::max(x1 - x0, y1 - y0);
    x0 -= pad, x1 += pad, y0 -= pad, y1 += pad;

    // Legend content first: it sets the minimum height.
    std::array<std::size_t, 5> kind_count{};
    for (const auto& mk : v.marks) ++kind_count[static_cast<std::size_t>(std::clamp(static_cast<int>(mk[2]), 0, 4))];
    double f_max = 0;
    std::size_t n_comp = 0, n_tens = 0;
    for (const auto& f : v.force_lines) {
        f_max = std::max(f_max, std::abs(f[4]));
        (f[4] >= 0 ? n_comp : n_tens) += 1;
    }
    int legend_rows = 2;  // disc count, mosaic swatches
    if (!v.marks.empty()) legend_rows += 2 + static_cast<int>(std::count_if(kind_count.begin(), kind_count.end(), [](std::size_t c) { return c > 0; }));
    if (!v.force_lines.empty()) legend_rows += 4;
    constexpr double row = 22, legend_w = 250, outer = 16;
    const double title_h = v.title.empty() ? outer : 46;

    const double W = std::max(width_px, 400);
    const double area_w = W - outer - legend_w - outer;
    const double area_h = area_w * (y1 - y0) / (x1 - x0);
    const double H = std::max(title_h + area_h + outer, title_h + row * legend_rows + 2 * outer);
    const view_transform t = fit_view(x0, y0, x1, y1, pixel_rect{outer, title_h, area_w, H - title_h - outer}, true);
    const double r_px = n > 0 ? t.length(r_sum / static_cast<double>(n)) : 4;

    svg_canvas cv(W, H);
    if (!v.title.empty()) cv.text(outer, 30, v.title, {18, text_anchor::start, "#111", true});

    // Discs, one group per palette colour.
    const bool coloured = v.colour_index.size() >= n;
    std::vector<std::vector<std::size_t>> by_colour(mosaic_palette.size());
    for (std::size_t i = 0; i < n; ++i)
        by_colour[coloured ? v.colour_index[i] % mosaic_palette.size() : 0].push_back(i);
    const std::string edge = r_px >= 2.5 ? " stroke=\"#4d4d4d\" stroke-width=\"0.4\" stroke-opacity=\"0.7\"" : "";
    for (std::size_t k = 0; k < by_colour.size(); ++k) {
        if (by_colour[k].empty()) continue;
        cv.open_group(fmt::format("fill=\"{}\"{}", mosaic_palette[k], edge));
        for (std::size_t i : by_colour[k])
            if (std::isfinite(v.x[i]) && std::isfinite(v.y[i])) cv.circle(t.px(v.x[i]), t.py(v.y[i]), t.length(v.r[i]));
        cv.close_group();
    }

    // Force chains: width ~ |F| / max |F|; the faintest are dropped (they would be noise).
    const double w_max = std::clamp(0.9 * r_px, 1.5, 7.0);
    for (int sign = 0; sign < 2; ++sign) {
        if ((sign == 0 ? n_comp : n_tens) == 0 || f_max <= 0) continue;
        cv.open_group(fmt::format("stroke=\"{}\" stroke-linecap=\"round\" stroke-opacity=\"0.9\"",
                                  sign == 0 ? compression_colour : tension_colour));
        for (const auto& f : v.force_lines) {
            if ((f[4] >= 0) != (sign == 0)) continue;
            const double w = w_max * std::abs(f[4]) / f_max;
            if (w >= 0.15) cv.bare_line(t.px(f[0]), t.py(f[1]), t.px(f[2]), t.py(f[3]), w);
        }
        cv.close_group();
    }

    // Membranes and rigid boundaries.
    for (const auto& pl : v.polylines) {
        std::vector<std::array<double, 2>> pts;
        pts.reserve(pl.size());
        for (const auto& p : pl) pts.push_back({t.px(p[0]), t.py(p[1])});
        cv.polyline(pts, stroke_style{"#3a3a3a", 1.4, 0.9});
    }
    if (!v.segments.empty()) {
        cv.open_group("stroke=\"#222\" stroke-linecap=\"square\"");
        for (const auto& s : v.segments) cv.bare_line(t.px(s[0]), t.py(s[1]), t.px(s[2]), t.py(s[3]), 3.5);
        cv.close_group();
    }

    // Broken bonds, one path per kind.
    // Marks shrink where they are dense (late in a bonded test nearly every contact has broken), so
    // the mosaic under them stays readable.
    const double density = v.x.empty() ? 0.0 : double(v.marks.size()) / double(v.x.size());
    const double crowding = density > 0.3 ? std::sqrt(0.3 / density) : 1.0;
    const double s = std::clamp(0.8 * r_px * crowding, 1.2, 6.0);
    for (int kind = 0; kind <= 4; ++kind) {
        if (kind_count[static_cast<std::size_t>(kind)] == 0) continue;
        std::string d;
        for (const auto& mk : v.marks)
            if (std::clamp(static_cast<int>(mk[2]), 0, 4) == kind && std::isfinite(mk[0]) && std::isfinite(mk[1]))
                detail::append_mark(d, kind, t.px(mk[0]), t.py(mk[1]), s);
        detail::draw_marks(cv, kind, d, s);
    }

    // Legend panel on the right.
    const double lx = W - legend_w, text_x = lx + 34;
    double ly = title_h + 4;
    const text_style body{13.5, text_anchor::start, "#222"};
    const text_style head{14, text_anchor::start, "#111", true};
    cv.text(lx, ly + 14, fmt::format("{} discs", n), head);
    ly += row;
    for (std::size_t k = 0; k < mosaic_palette.size(); ++k)
        cv.rect(lx + 4 + 22.0 * static_cast<double>(k), ly + 2, 18, 14, mosaic_palette[k], stroke_style{"#777", 0.6});
    cv.text(lx + 4 + 22.0 * mosaic_palette.size() + 6, ly + 14, "mosaic (initial blocks)", {12, text_anchor::start, "#444"});
    ly += row;
    if (!v.marks.empty()) {
        ly += 0.5 * row;
        cv.text(lx, ly + 14, fmt::format("Broken bonds: {}", v.marks.size()), head);
        ly += row;
        for (int kind = 0; kind <= 4; ++kind) {
            const std::size_t cnt = kind_count[static_cast<std::size_t>(kind)];
            if (cnt == 0) continue;
            std::string d;
            const double ls = std::max(s, 4.5);
            detail::append_mark(d, kind, lx + 14, ly + 9, ls);
            detail::draw_marks(cv, kind, d, ls);
            cv.text(text_x, ly + 14, fmt::format("{} ({})", bond_mark_names[static_cast<std::size_t>(kind)], cnt), body);
            ly += row;
        }
    }
    if (!v.force_lines.empty()) {
        ly += 0.5 * row;
        cv.text(lx, ly + 14, "Contact forces", head);
        ly += row;
        cv.line(lx + 2, ly + 9, lx + 26, ly + 9, stroke_style{compression_colour, 4});
        cv.text(text_x, ly + 14, fmt::format("compression ({})", n_comp), body);
        ly += row;
        cv.line(lx + 2, ly + 9, lx + 26, ly + 9, stroke_style{tension_colour, 4});
        cv.text(text_x, ly + 14, fmt::format("tension ({})", n_tens), body);
        ly += row;
        cv.text(lx, ly + 14, fmt::format("width ~ |F|, max |F| = {:.3g} N", f_max), {12, text_anchor::start, "#444"});
    }
    cv.save(path);
}

}  // namespace mhbs::io
