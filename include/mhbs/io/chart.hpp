// Line charts with axes, written as SVG: stress-strain curves (q and eps_v against eps_a, on left
// and right axes), labelled states (O A B C D E), scatter points and Mohr circles.
//
// Why our own: a chart of a triaxial test needs axes, 1-2-5 ticks, a legend and a second y axis;
// that is a few hundred lines, while a plotting dependency would be the heaviest part of the build.
// Everything here is plain data and non-template inline functions (cold path), so any program can
// draw a chart without touching simulation types.
//
// Layout: margins grow with the widest tick label; the legend goes in the plot corner that covers
// the fewest data points; data are clipped to the plot area, markers and labels are not.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "mhbs/io/svg_canvas.hpp"

namespace mhbs::io {

/// One curve. `scatter`: points only, no line (e.g. peak states in a Mohr-Coulomb plot).
struct series {
    std::string name{};
    std::vector<double> x{}, y{};
    std::string colour{};  ///< empty: taken from the default palette
    bool right_axis = false;
    bool dashed = false;
    bool scatter = false;
    double width = 2;  ///< line width or, for scatter, point radius + 1, in pixels
};

/// A labelled point, e.g. a state of a test path.
struct marker {
    std::string label{};
    double x = 0, y = 0;
    std::string colour{};  ///< empty: black
    bool right_axis = false;
};

/// A circle in data units (a Mohr circle). Needs `chart::equal_aspect` to look round.
struct circle_shape {
    double cx = 0, cy = 0, r = 0;
    std::string colour{};  ///< empty: default palette
    std::string name{};    ///< legend entry; empty = none
};

struct axis_range {
    double lo = 0, hi = 1;
};

struct chart {
    std::string title{}, x_label{}, y_label{}, y2_label{};
    std::vector<series> lines{};
    std::vector<marker> points{};
    std::vector<circle_shape> circles{};
    bool equal_aspect = false;  ///< one data unit = same pixels on x and y (left axis)
    std::optional<axis_range> x_range{}, y_range{}, y2_range{};  ///< fixed ranges; otherwise from the data
};

/// Ticks of one axis: the axis spans [lo, hi]; `values` are multiples of `step` inside it.
struct axis_ticks {
    double lo = 0, hi = 1, step = 1;
    std::vector<double> values{};
    int decimals = 0;  ///< decimals that show `step` exactly
};

namespace detail {

/// A step m * 10^e with m in {1, 2, 5}. Tick k is computed as (k m) * 10^e or (k m) / 10^-e, so
/// ticks are the doubles nearest to their decimal values (0.15, not 0.15000000000000002).
struct decimal_step {
    long mantissa = 1;
    int exponent = 0;

    [[nodiscard]] static double pow10(int e) {
        double p = 1;
        for (int k = 0; k < e; ++k) p *= 10;  // exact up to 10^22
        return p;
    }
    [[nodiscard]] double at(long k) const {
        const double units = static_cast<double>(k * mantissa);
        return exponent >= 0 ? units * pow10(exponent) : units / pow10(-exponent);
    }
    [[nodiscard]] double value() const { return at(1); }
};

[[nodiscard]] inline decimal_step nice_decimal_step(double span, int intervals) {
    if (!(span > 0) || !std::isfinite(span)) span = 1;
    const double raw = span / std::max(1, intervals);
    int e = static_cast<int>(std::floor(std::log10(raw)));
    const double norm = raw / (e >= 0 ? decimal_step::pow10(e) : 1 / decimal_step::pow10(-e));
    constexpr double slack = 1e-9;  // 0.2 / 10^-1 may come out as 2.0000000000000004
    long m = 1;
    if (norm <= 1 + slack) m = 1;
    else if (norm <= 2 + slack) m = 2;
    else if (norm <= 5 + slack) m = 5;
    else ++e;
    return {m, e};
}

[[nodiscard]] inline axis_ticks make_ticks(double lo, double hi, const decimal_step& st, bool extend) {
    axis_ticks t;
    t.step = st.value();
    t.decimals = std::max(0, -st.exponent);
    constexpr double slack = 1e-9;
    // A widened axis does not add a whole step for data a hair beyond a tick: q at O a few kPa below
    // zero took the q axis of every stress-strain chart down to -1,000 kPa, and a last row at
    // 15.000001 % took the strain axis to 20 %. Up to 2 % of a step may lie outside (a pixel or two).
    constexpr double overhang = 0.02;
    const long k0 = static_cast<long>(extend ? std::floor(lo / t.step + overhang) : std::ceil(lo / t.step - slack));
    const long k1 = static_cast<long>(extend ? std::ceil(hi / t.step - overhang) : std::floor(hi / t.step + slack));
    for (long k = k0; k <= k1; ++k) t.values.push_back(st.at(k));
    t.lo = extend ? st.at(k0) : lo;
    t.hi = extend ? st.at(k1) : hi;
    return t;
}

/// A degenerate or empty range widened so it can be drawn.
[[nodiscard]] inline axis_range usable_range(double lo, double hi) {
    if (!std::isfinite(lo) || !std::isfinite(hi) || lo > hi) return {0, 1};
    if (hi - lo <= 1e-12 * std::max(std::abs(lo), std::abs(hi))) {
        const double pad = lo != 0 ? 0.1 * std::abs(lo) : 1;
        return {lo - pad, hi + pad};
    }
    return {lo, hi};
}

}  // namespace detail

/// A 1-2-5 step that divides `span` into about `intervals` parts (at most that many).
[[nodiscard]] inline double nice_step(double span, int intervals = 5) {
    return detail::nice_decimal_step(span, intervals).value();
}

/// Ticks covering [lo, hi]: the axis is widened to the enclosing multiples of a 1-2-5 step (data
/// within 2 % of a step beyond a tick stay on that tick).
/// Example: 0..0.15 -> step 0.05, ticks 0, 0.05, 0.1, 0.15.
[[nodiscard]] inline axis_ticks nice_ticks(double lo, double hi, int intervals = 5) {
    const axis_range r = detail::usable_range(lo, hi);
    return detail::make_ticks(r.lo, r.hi, detail::nice_decimal_step(r.hi - r.lo, intervals), true);
}

/// Ticks inside a fixed axis range [lo, hi] (the axis is not widened).
[[nodiscard]] inline axis_ticks ticks_within(double lo, double hi, int intervals = 5) {
    const axis_range r = detail::usable_range(lo, hi);
    return detail::make_ticks(r.lo, r.hi, detail::nice_decimal_step(r.hi - r.lo, intervals), false);
}

/// A tick label: fixed with the step's decimals, or 3 significant digits for huge/tiny values.
[[nodiscard]] inline std::string tick_label(double v, const axis_ticks& t) {
    if (std::abs(v) < 1e-9 * t.step) v = 0;
    const double big = std::max(std::abs(t.lo), std::abs(t.hi));
    if (big >= 1e6 || t.decimals > 5) return fmt::format("{:.3g}", v);
    return fmt::format("{:.{}f}", v, t.decimals);
}

namespace detail {

inline constexpr std::array<const char*, 8> chart_palette{"#1f77b4", "#d62728", "#2ca02c", "#ff7f0e",
                                                          "#9467bd", "#8c564b", "#17becf", "#7f7f7f"};

/// Width of `s` in pixels at `size`, DejaVu Sans metrics on average (digits are 0.64 em).
[[nodiscard]] inline double text_width(const std::string& s, double size) {
    return 0.62 * size * static_cast<double>(s.size());
}

struct data_bounds {
    double x0 = std::numeric_limits<double>::infinity(), x1 = -x0, y0 = x0, y1 = -x0;
    void add(double x, double y) {
        if (!std::isfinite(x) || !std::isfinite(y)) return;
        x0 = std::min(x0, x);
        x1 = std::max(x1, x);
        y0 = std::min(y0, y);
        y1 = std::max(y1, y);
    }
    [[nodiscard]] bool empty() const { return !(x0 <= x1); }
};

struct label_dot {
    double x, y;
    const marker* source;
};
struct label_spot {
    double x, y;  ///< text baseline point
    bool left;    ///< text ends at x (else starts there)
};

/// A spot for each dot's label (14 px bold): the first of up-right, up-left, right, left,
/// down-right, down-left whose box stays inside [x0, x1] x [y0, y1] and keeps 3 px from every
/// other dot and from the labels placed before; if none does, the one with the fewest clashes.
[[nodiscard]] inline std::vector<label_spot> place_labels(const std::vector<label_dot>& dots, double x0, double y0,
                                                          double x1, double y1) {
    struct box {
        double l, t, r, b;
    };
    constexpr double size = 14, ascent = 0.75 * size, descent = 0.25 * size, dot_clear = 4.5 + 3;
    struct offset {
        double dx, dy;
        bool left;
    };
    constexpr offset tries[] = {{7, -8, false}, {-7, -8, true}, {9, 5, false}, {-9, 5, true}, {7, 8 + size, false}, {-7, 8 + size, true}};
    std::vector<box> placed;
    std::vector<label_spot> out;
    for (std::size_t k = 0; k < dots.size(); ++k) {
        const double w = text_width(dots[k].source->label, size);
        int best_clashes = std::numeric_limits<int>::max();
        label_spot best{};
        box best_box{};
        for (const offset& o : tries) {
            const double lx = dots[k].x + o.dx, ly = dots[k].y + o.dy;
            const box b{o.left ? lx - w : lx, ly - ascent, o.left ? lx : lx + w, ly + descent};
            int clashes = (b.l < x0 || b.r > x1 || b.t < y0 || b.b > y1) ? 1 : 0;
            for (std::size_t q = 0; q < dots.size(); ++q) {
                if (q == k) continue;
                const double cx = std::clamp(dots[q].x, b.l, b.r), cy = std::clamp(dots[q].y, b.t, b.b);
                clashes += std::hypot(cx - dots[q].x, cy - dots[q].y) < dot_clear;
            }
            for (const box& p : placed) clashes += b.l < p.r && p.l < b.r && b.t < p.b && p.t < b.b;
            if (clashes < best_clashes) {
                best_clashes = clashes;
                best = {lx, ly, o.left};
                best_box = b;
            }
            if (clashes == 0) break;
        }
        placed.push_back(best_box);
        out.push_back(best);
    }
    return out;
}

}  // namespace detail

/// Writes `c` as an SVG of `width` x `height` pixels to `path` (atomically).
/// The chart as an SVG document.
inline std::string chart_svg(const chart& c, int width = 900, int height = 600) {
    using detail::text_width;
    const double W = width, H = height;
    constexpr double tick_size = 13, label_size = 15, title_size = 17, legend_size = 13;

    // Series colours: explicit, or the palette in order.
    std::vector<std::string> colour(c.lines.size());
    std::size_t next = 0;
    for (std::size_t k = 0; k < c.lines.size(); ++k)
        colour[k] = !c.lines[k].colour.empty() ? c.lines[k].colour
                                               : detail::chart_palette[next++ % detail::chart_palette.size()];
    std::vector<std::string> circle_colour(c.circles.size());
    for (std::size_t k = 0; k < c.circles.size(); ++k)
        circle_colour[k] = !c.circles[k].colour.empty() ? c.circles[k].colour
                                                        : detail::chart_palette[next++ % detail::chart_palette.size()];

    // Data extent per axis.
    detail::data_bounds left, right;
    bool has_right = !c.y2_label.empty();
    for (const series& s : c.lines) {
        const std::size_t n = std::min(s.x.size(), s.y.size());
        for (std::size_t i = 0; i < n; ++i) (s.right_axis ? right : left).add(s.x[i], s.y[i]);
        has_right = has_right || (s.right_axis && n > 0);
    }
    for (const marker& m : c.points) (m.right_axis ? right : left).add(m.x, m.y);
    for (const circle_shape& e : c.circles) {
        left.add(e.cx - e.r, e.cy - e.r);
        left.add(e.cx + e.r, e.cy + e.r);
    }
    const double dx0 = std::min(left.empty() ? 0.0 : left.x0, right.empty() ? left.x0 : right.x0);
    const double dx1 = std::max(left.empty() ? 1.0 : left.x1, right.empty() ? left.x1 : right.x1);

    // Margins depend on tick label widths, which depend on the ticks: estimate, then settle.
    margins m{70, c.title.empty() ? 24.0 : 52.0, has_right ? 70.0 : 28.0, 62};
    axis_ticks xt, yt, y2t;
    for (int pass = 0; pass < 2; ++pass) {
        const double pw = W - m.left - m.right, ph = H - m.top - m.bottom;
        const int nx = std::clamp(static_cast<int>(pw / 110), 3, 10);
        const int ny = std::clamp(static_cast<int>(ph / 70), 3, 10);
        xt = c.x_range ? ticks_within(c.x_range->lo, c.x_range->hi, nx)
                       : nice_ticks(left.empty() && right.empty() ? 0.0 : dx0, left.empty() && right.empty() ? 1.0 : dx1, nx);
        yt = c.y_range ? ticks_within(c.y_range->lo, c.y_range->hi, ny)
                       : nice_ticks(left.empty() ? 0.0 : left.y0, left.empty() ? 1.0 : left.y1, ny);
        if (c.equal_aspect) {
            // Widen one axis so a data unit has the same pixels on both, then re-tick it inside.
            // A fixed range or one starting at zero keeps its lower end (tau >= 0 stays on the floor).
            auto widen = [](const axis_ticks& t, double span, bool keep_lo, int intervals) {
                const double lo = keep_lo ? t.lo : 0.5 * (t.lo + t.hi - span);
                return ticks_within(lo, lo + span, intervals);
            };
            const double sx = pw / (xt.hi - xt.lo), sy = ph / (yt.hi - yt.lo);
            if (sx > sy) xt = widen(xt, pw / sy, c.x_range.has_value() || xt.lo == 0, nx);
            else yt = widen(yt, ph / sx, c.y_range.has_value() || yt.lo == 0, ny);
        }
        if (has_right)
            y2t = c.y2_range ? ticks_within(c.y2_range->lo, c.y2_range->hi, ny)
                             : nice_ticks(right.empty() ? 0.0 : right.y0, right.empty() ? 1.0 : right.y1, ny);
        double wl = 0, wr = 0;
        for (double v : yt.values) wl = std::max(wl, text_width(tick_label(v, yt), tick_size));
        for (double v : y2t.values) wr = std::max(wr, text_width(tick_label(v, y2t), tick_size));
        m.left = 12 + (c.y_label.empty() ? 0 : label_size + 10) + wl + 10;
        if (has_right) m.right = 12 + (c.y2_label.empty() ? 0 : label_size + 10) + wr + 10;
        m.right = std::max(m.right, 0.5 * text_width(tick_label(xt.values.empty() ? 0 : xt.values.back(), xt), tick_size) + 8);
    }
    const pixel_rect plot{m.left, m.top, W - m.left - m.right, H - m.top - m.bottom};
    const view_transform tl = fit_view(xt.lo, yt.lo, xt.hi, yt.hi, plot, false);
    const view_transform tr = has_right ? fit_view(xt.lo, y2t.lo, xt.hi, y2t.hi, plot, false) : tl;

    svg_canvas cv(W, H);
    const stroke_style grid{"#e4e4e4", 1};
    const stroke_style axis{"#333", 1};
    const double right_edge = plot.x + plot.width, bottom = plot.y + plot.height;

    // Grid (left axis and x), a darker line at zero.
    for (double v : xt.values) cv.line(tl.px(v), plot.y, tl.px(v), bottom, v == 0 ? stroke_style{"#b8b8b8", 1} : grid);
    for (double v : yt.values) cv.line(plot.x, tl.py(v), right_edge, tl.py(v), v == 0 ? stroke_style{"#b8b8b8", 1} : grid);

    // Data, clipped to the plot.
    cv.clip_rect("plot-area", plot.x, plot.y, plot.width, plot.height);
    cv.open_group("clip-path=\"url(#plot-area)\"");
    for (std::size_t k = 0; k < c.circles.size(); ++k) {
        const circle_shape& e = c.circles[k];
        const stroke_style st{circle_colour[k], 1.8};
        if (c.equal_aspect) cv.circle(tl.px(e.cx), tl.py(e.cy), tl.length(e.r), "none", st);
        else cv.ellipse(tl.px(e.cx), tl.py(e.cy), tl.sx * e.r, tl.sy * e.r, "none", st);
    }
    for (std::size_t k = 0; k < c.lines.size(); ++k) {
        const series& s = c.lines[k];
        const view_transform& t = s.right_axis ? tr : tl;
        const std::size_t n = std::min(s.x.size(), s.y.size());
        if (s.scatter) {
            cv.open_group(fmt::format("fill=\"{}\" stroke=\"white\" stroke-width=\"0.8\"", colour[k]));
            for (std::size_t i = 0; i < n; ++i)
                if (std::isfinite(s.x[i]) && std::isfinite(s.y[i])) cv.circle(t.px(s.x[i]), t.py(s.y[i]), s.width + 1);
            cv.close_group();
            continue;
        }
        std::vector<std::array<double, 2>> pts;
        pts.reserve(n);
        auto flush = [&] {
            cv.polyline(pts, stroke_style{colour[k], s.width, 1, s.dashed ? "7 4" : ""});
            pts.clear();
        };
        for (std::size_t i = 0; i < n; ++i) {
            if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) {  // a gap in the data breaks the line
                flush();
                continue;
            }
            pts.push_back({t.px(s.x[i]), t.py(s.y[i])});
        }
        flush();
    }
    cv.close_group();

    // Frame, ticks, tick labels.
    cv.rect(plot.x, plot.y, plot.width, plot.height, "none", axis);
    for (double v : xt.values) {
        cv.line(tl.px(v), bottom, tl.px(v), bottom + 5, axis);
        cv.text(tl.px(v), bottom + 7 + tick_size, tick_label(v, xt), {tick_size, text_anchor::middle});
    }
    for (double v : yt.values) {
        cv.line(plot.x - 5, tl.py(v), plot.x, tl.py(v), axis);
        cv.text(plot.x - 8, tl.py(v) + 0.35 * tick_size, tick_label(v, yt), {tick_size, text_anchor::end});
    }
    if (has_right) {
        for (double v : y2t.values) {
            cv.line(right_edge, tr.py(v), right_edge + 5, tr.py(v), axis);
            cv.text(right_edge + 8, tr.py(v) + 0.35 * tick_size, tick_label(v, y2t), {tick_size, text_anchor::start});
        }
    }

    // Axis labels. With one series per side, the y label takes that series' colour (reads as a key).
    auto side_colour = [&](bool right_side) -> std::string {
        int count = 0;
        std::string col = "#222";
        for (std::size_t k = 0; k < c.lines.size(); ++k)
            if (c.lines[k].right_axis == right_side) {
                ++count;
                col = colour[k];
            }
        return has_right && count == 1 ? col : std::string("#222");
    };
    const std::string left_colour = side_colour(false), right_colour = side_colour(true);
    if (!c.x_label.empty())
        cv.text(plot.x + 0.5 * plot.width, H - 16, c.x_label, {label_size, text_anchor::middle});
    if (!c.y_label.empty())
        cv.text(12 + label_size * 0.8, plot.y + 0.5 * plot.height, c.y_label,
                {label_size, text_anchor::middle, left_colour, false, -90});
    if (has_right && !c.y2_label.empty())
        cv.text(W - 12 - label_size * 0.8, plot.y + 0.5 * plot.height, c.y2_label,
                {label_size, text_anchor::middle, right_colour, false, 90});
    if (!c.title.empty())
        cv.text(plot.x + 0.5 * plot.width, 0.5 * m.top + 0.35 * title_size, c.title,
                {title_size, text_anchor::middle, "#111", true});

    // Labelled points: a dot with a white rim, and its label at the first spot around it (up-right
    // first) that stays in the plot and keeps clear of the other dots and the labels placed
    // before. States a few pixels apart (a peak B just before A) otherwise read as swapped.
    std::vector<detail::label_dot> dots;
    for (const marker& p : c.points) {
        const view_transform& t = p.right_axis ? tr : tl;
        const double x = t.px(p.x), y = t.py(p.y);
        if (x < plot.x - 1 || x > right_edge + 1 || y < plot.y - 1 || y > bottom + 1) continue;
        dots.push_back({x, y, &p});
    }
    const auto spots = detail::place_labels(dots, plot.x, plot.y, right_edge, bottom);
    for (std::size_t k = 0; k < dots.size(); ++k) {
        const marker& p = *dots[k].source;
        const std::string col = p.colour.empty() ? "#111" : p.colour;
        cv.circle(dots[k].x, dots[k].y, 4.5, col, stroke_style{"white", 1.5});
        cv.text(spots[k].x, spots[k].y, p.label, {14, spots[k].left ? text_anchor::end : text_anchor::start, col, true});
    }

    // Legend in the corner that hides the fewest data points.
    struct entry {
        std::string text, colour;
        bool dashed, scatter;
    };
    std::vector<entry> entries;
    for (std::size_t k = 0; k < c.lines.size(); ++k)
        if (!c.lines[k].name.empty())
            entries.push_back({c.lines[k].name + (has_right && c.lines[k].right_axis ? " (right axis)" : ""),
                               colour[k], c.lines[k].dashed, c.lines[k].scatter});
    for (std::size_t k = 0; k < c.circles.size(); ++k)
        if (!c.circles[k].name.empty()) entries.push_back({c.circles[k].name, circle_colour[k], false, false});
    if (!entries.empty()) {
        double tw = 0;
        for (const entry& e : entries) tw = std::max(tw, text_width(e.text, legend_size));
        const double lw = 10 + 28 + 8 + tw + 10, row = 20, lh = 8 + row * static_cast<double>(entries.size());
        const double inset = 10;
        const std::array<std::array<double, 2>, 4> corners{{{plot.x + inset, plot.y + inset},
                                                             {right_edge - inset - lw, plot.y + inset},
                                                             {right_edge - inset - lw, bottom - inset - lh},
                                                             {plot.x + inset, bottom - inset - lh}}};
        auto covered = [&](const std::array<double, 2>& corner) {
            long hits = 0;
            auto count = [&](double x, double y) {
                if (x >= corner[0] - 4 && x <= corner[0] + lw + 4 && y >= corner[1] - 4 && y <= corner[1] + lh + 4) ++hits;
            };
            for (const series& s : c.lines) {
                const view_transform& t = s.right_axis ? tr : tl;
                const std::size_t n = std::min(s.x.size(), s.y.size());
                for (std::size_t i = 0; i < n; ++i) {
                    count(t.px(s.x[i]), t.py(s.y[i]));
                    if (i + 1 < n && !s.scatter)  // sample long segments too
                        for (int q = 1; q < 8; ++q) {
                            const double f = q / 8.0;
                            count(t.px(s.x[i] + f * (s.x[i + 1] - s.x[i])), t.py(s.y[i] + f * (s.y[i + 1] - s.y[i])));
                        }
                }
            }
            for (const marker& p : c.points) {
                const view_transform& t = p.right_axis ? tr : tl;
                for (int q = 0; q < 4; ++q) count(t.px(p.x) + 8.0 * q, t.py(p.y) - 4.0 * q);  // dot and label
            }
            for (const circle_shape& e : c.circles)
                for (int q = 0; q < 64; ++q) {
                    const double a = q * (2 * 3.141592653589793 / 64);
                    count(tl.px(e.cx + e.r * std::cos(a)), tl.py(e.cy + e.r * std::sin(a)));
                }
            return hits;
        };
        std::size_t best = 0;
        long best_hits = covered(corners[0]);
        for (std::size_t k = 1; k < corners.size(); ++k) {
            const long h = covered(corners[k]);
            if (h < best_hits) {
                best = k;
                best_hits = h;
            }
        }
        const double lx = corners[best][0], ly = corners[best][1];
        cv.rect(lx, ly, lw, lh, "white", stroke_style{"#bbb", 1}, 0.9);
        for (std::size_t k = 0; k < entries.size(); ++k) {
            const entry& e = entries[k];
            const double yk = ly + 4 + row * (static_cast<double>(k) + 0.5);
            if (e.scatter) cv.circle(lx + 24, yk, 4, e.colour, stroke_style{"white", 0.8});
            else cv.line(lx + 10, yk, lx + 38, yk, stroke_style{e.colour, 2.2, 1, e.dashed ? "7 4" : ""});
            cv.text(lx + 46, yk + 0.35 * legend_size, e.text, {legend_size});
        }
    }
    return cv.str();
}

inline void write_chart_svg(const chart& c, const std::string& path, int width = 900, int height = 600) {
    write_file_atomically(path, chart_svg(c, width, height));
}

/// Charts one above the other in one SVG (panels sharing an x axis, e.g. q with eps_v, then q with
/// the bond breakage rate), each `height` pixels high.
inline void write_stacked_charts_svg(const std::vector<chart>& charts, const std::string& path, int width = 900,
                                     int height = 480) {
    std::string out = fmt::format("<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{0}\" height=\"{1}\" "
                                  "viewBox=\"0 0 {0} {1}\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n",
                                  width, height * int(charts.size()));
    for (std::size_t k = 0; k < charts.size(); ++k) {
        std::string panel = chart_svg(charts[k], width, height);
        // Nested <svg> elements position each panel; only the opening tag needs the offset.
        panel.replace(0, 4, fmt::format("<svg x=\"0\" y=\"{}\"", height * int(k)));
        out += panel;
    }
    out += "</svg>\n";
    write_file_atomically(path, out);
}

}  // namespace mhbs::io
