// A small SVG writer: the one place that knows SVG syntax, so charts and specimen pictures only
// think in shapes.
//
// Why SVG written by hand: a picture is a few kinds of element, and a dependency (Cairo, a plotting
// library) would be heavier than this file. The canvas draws in pixel coordinates (y down, as SVG);
// `view_transform` maps world coordinates (y up) into a pixel rectangle, so callers choose per shape
// whether a size is in metres (a disc) or in pixels (a label).
//
// Files stay small because pixel numbers are written with two decimals at most, trailing zeros
// dropped, and because callers group shared attributes (a `<g fill=...>` around 24,000 discs). Text
// goes through fmt into one buffer; `save` writes `path.tmp` and renames it over `path`, so a crash
// mid-write never leaves half a picture where a reader expects a whole one.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <filesystem>
#include <iterator>
#include <span>
#include <string>
#include <string_view>
#include <system_error>

#include <fmt/format.h>

#include "mhbs/core/error.hpp"

namespace mhbs::io {

/// Pixel space margins around a drawing area.
struct margins {
    double left = 0, top = 0, right = 0, bottom = 0;
};

/// A rectangle in pixels (y down): top-left corner and size.
struct pixel_rect {
    double x = 0, y = 0, width = 0, height = 0;
};

/// World (y up) to pixel (y down) map: px = ox + sx x, py = oy - sy y.
struct view_transform {
    double sx = 1, sy = 1, ox = 0, oy = 0;

    [[nodiscard]] double px(double x) const noexcept { return ox + sx * x; }
    [[nodiscard]] double py(double y) const noexcept { return oy - sy * y; }
    /// A world length in pixels; meaningful when the aspect ratio is kept (sx == sy).
    [[nodiscard]] double length(double d) const noexcept { return sx * d; }
};

/// Fits the world rectangle [x0, x1] x [y0, y1] into `area`. With `keep_aspect`, one world unit is
/// the same number of pixels along both axes and the world is centred in the spare direction.
[[nodiscard]] inline view_transform fit_view(double x0, double y0, double x1, double y1, const pixel_rect& area,
                                             bool keep_aspect = true) {
    const double ww = x1 > x0 ? x1 - x0 : 1.0, wh = y1 > y0 ? y1 - y0 : 1.0;
    view_transform t;
    t.sx = area.width / ww;
    t.sy = area.height / wh;
    double pad_x = 0, pad_y = 0;
    if (keep_aspect) {
        const double s = std::min(t.sx, t.sy);
        pad_x = 0.5 * (area.width - s * ww);
        pad_y = 0.5 * (area.height - s * wh);
        t.sx = t.sy = s;
    }
    t.ox = area.x + pad_x - t.sx * x0;
    t.oy = area.y + pad_y + t.sy * y1;
    return t;
}

/// Same, into a `width_px` x `height_px` picture less `m`.
[[nodiscard]] inline view_transform fit_view(double x0, double y0, double x1, double y1, double width_px,
                                             double height_px, const margins& m, bool keep_aspect = true) {
    return fit_view(x0, y0, x1, y1,
                    pixel_rect{m.left, m.top, width_px - m.left - m.right, height_px - m.top - m.bottom},
                    keep_aspect);
}

namespace detail {

/// A number as short text: at most `decimals` decimals, trailing zeros and "-0" removed.
struct compact_number {
    std::array<char, 40> buf{};
    std::size_t size = 0;
    [[nodiscard]] std::string_view view() const noexcept { return {buf.data(), size}; }
};

[[nodiscard]] inline compact_number compact(double v, int decimals = 2) {
    compact_number c;
    if (!std::isfinite(v)) v = 0;  // a NaN pixel would make the whole file unreadable for some viewers
    const auto res = fmt::format_to_n(c.buf.data(), c.buf.size(), "{:.{}f}", v, decimals);
    std::size_t n = std::min(res.size, c.buf.size());
    if (std::string_view(c.buf.data(), n).find('.') != std::string_view::npos) {
        while (n > 0 && c.buf[n - 1] == '0') --n;
        if (n > 0 && c.buf[n - 1] == '.') --n;
    }
    if (n == 2 && c.buf[0] == '-' && c.buf[1] == '0') {
        c.buf[0] = '0';
        n = 1;
    }
    c.size = n;
    return c;
}

/// Escapes the five XML special characters.
[[nodiscard]] inline std::string xml_escape(std::string_view s) {
    std::string out;
    out.reserve(s.size());
    for (char ch : s) {
        switch (ch) {
            case '&': out += "&amp;"; break;
            case '<': out += "&lt;"; break;
            case '>': out += "&gt;"; break;
            case '"': out += "&quot;"; break;
            case '\'': out += "&apos;"; break;
            default: out += ch;
        }
    }
    return out;
}

}  // namespace detail
}  // namespace mhbs::io

// Lets compact numbers go straight into format strings without a std::string per number.
template <>
struct fmt::formatter<mhbs::io::detail::compact_number> : fmt::formatter<std::string_view> {
    template <typename FormatContext>
    auto format(const mhbs::io::detail::compact_number& c, FormatContext& ctx) const {
        return fmt::formatter<std::string_view>::format(c.view(), ctx);
    }
};

namespace mhbs::io {

/// Writes `text` to `path.tmp`, then renames it to `path`. Throws mhbs::error on failure and
/// removes the temporary file.
inline void write_file_atomically(const std::string& path, std::string_view text) {
    const std::string tmp = path + ".tmp";
    std::FILE* f = std::fopen(tmp.c_str(), "wb");
    if (!f) throw error(fmt::format("cannot open '{}' for writing", tmp));
    const bool written = std::fwrite(text.data(), 1, text.size(), f) == text.size();
    const bool closed = std::fclose(f) == 0;
    if (!written || !closed) {
        std::remove(tmp.c_str());
        throw error(fmt::format("cannot write '{}' (disk full?)", tmp));
    }
    std::error_code ec;
    std::filesystem::rename(tmp, path, ec);
    if (ec) {
        std::remove(tmp.c_str());
        throw error(fmt::format("cannot rename '{}' to '{}': {}", tmp, path, ec.message()));
    }
}

/// Line drawing attributes. Colours are any SVG colour ("#a0b0c0", "black", "none").
/// The string_views must outlive the call (literals, or strings held by the caller).
struct stroke_style {
    std::string_view colour = "#000";
    double width = 1;
    double opacity = 1;
    std::string_view dash = {};  ///< SVG dash array, e.g. "6 4"; empty = solid
};

enum class text_anchor { start, middle, end };

struct text_style {
    double size = 12;
    text_anchor anchor = text_anchor::start;
    std::string_view colour = "#222";
    bool bold = false;
    double rotate_deg = 0;  ///< rotation about the anchor point, clockwise as SVG
};

/// An SVG document being built in memory. Coordinates are pixels, y down.
class svg_canvas {
public:
    svg_canvas(double width_px, double height_px, std::string_view background = "white")
        : width_(width_px), height_(height_px) {
        fmt::format_to(out(),
                       "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{}\" height=\"{}\" viewBox=\"0 0 {} {}\" "
                       "font-family=\"DejaVu Sans, Helvetica, Arial, sans-serif\">\n",
                       n(width_px), n(height_px), n(width_px), n(height_px));
        if (!background.empty() && background != "none")
            fmt::format_to(out(), "<rect width=\"100%\" height=\"100%\" fill=\"{}\"/>\n", background);
    }

    [[nodiscard]] double width() const noexcept { return width_; }
    [[nodiscard]] double height() const noexcept { return height_; }

    /// A disc. `fill` empty: inherit (from an enclosing group); "none" for an outline only.
    void circle(double cx, double cy, double r, std::string_view fill = {}) {
        fmt::format_to(out(), "<circle cx=\"{}\" cy=\"{}\" r=\"{}\"", n(cx), n(cy), n(r));
        if (!fill.empty()) fmt::format_to(out(), " fill=\"{}\"", fill);
        buf_.append(std::string_view("/>\n"));
    }

    /// An outlined circle (a Mohr circle, a ring marker).
    void circle(double cx, double cy, double r, std::string_view fill, const stroke_style& s) {
        fmt::format_to(out(), "<circle cx=\"{}\" cy=\"{}\" r=\"{}\" fill=\"{}\"", n(cx), n(cy), n(r),
                       fill.empty() ? "none" : fill);
        put_stroke(s);
        buf_.append(std::string_view("/>\n"));
    }

    void ellipse(double cx, double cy, double rx, double ry, std::string_view fill, const stroke_style& s) {
        fmt::format_to(out(), "<ellipse cx=\"{}\" cy=\"{}\" rx=\"{}\" ry=\"{}\" fill=\"{}\"", n(cx), n(cy), n(rx),
                       n(ry), fill.empty() ? "none" : fill);
        put_stroke(s);
        buf_.append(std::string_view("/>\n"));
    }

    void line(double x0, double y0, double x1, double y1, const stroke_style& s = {}) {
        fmt::format_to(out(), "<line x1=\"{}\" y1=\"{}\" x2=\"{}\" y2=\"{}\"", n(x0), n(y0), n(x1), n(y1));
        put_stroke(s);
        buf_.append(std::string_view("/>\n"));
    }

    /// A line whose stroke comes from an enclosing group (cheap for thousands of lines).
    void bare_line(double x0, double y0, double x1, double y1, double width) {
        fmt::format_to(out(), "<line x1=\"{}\" y1=\"{}\" x2=\"{}\" y2=\"{}\" stroke-width=\"{}\"/>\n", n(x0), n(y0),
                       n(x1), n(y1), n(width));
    }

    /// An open polyline, or a polygon when `closed` (then `fill` applies).
    void polyline(std::span<const std::array<double, 2>> pts, const stroke_style& s, bool closed = false,
                  std::string_view fill = "none") {
        if (pts.empty()) return;
        fmt::format_to(out(), "<{} points=\"", closed ? "polygon" : "polyline");
        for (std::size_t k = 0; k < pts.size(); ++k)
            fmt::format_to(out(), "{}{},{}", k ? " " : "", n(pts[k][0]), n(pts[k][1]));
        fmt::format_to(out(), "\" fill=\"{}\"", fill.empty() ? "none" : fill);
        put_stroke(s);
        buf_.append(std::string_view("/>\n"));
    }

    void polygon(std::span<const std::array<double, 2>> pts, std::string_view fill, const stroke_style& s) {
        polyline(pts, s, true, fill);
    }

    /// A raw path `d` string (many marks in one element keep files small).
    void path(std::string_view d, std::string_view fill, const stroke_style& s) {
        fmt::format_to(out(), "<path d=\"{}\" fill=\"{}\"", d, fill.empty() ? "none" : fill);
        put_stroke(s);
        buf_.append(std::string_view("/>\n"));
    }

    void rect(double x, double y, double w, double h, std::string_view fill, const stroke_style& s = {"none", 0},
              double fill_opacity = 1) {
        fmt::format_to(out(), "<rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" fill=\"{}\"", n(x), n(y), n(w), n(h),
                       fill.empty() ? "none" : fill);
        if (fill_opacity < 1) fmt::format_to(out(), " fill-opacity=\"{}\"", n(fill_opacity, 3));
        put_stroke(s);
        buf_.append(std::string_view("/>\n"));
    }

    void text(double x, double y, std::string_view str, const text_style& t = {}) {
        constexpr std::array<std::string_view, 3> anchors{"start", "middle", "end"};
        fmt::format_to(out(), "<text x=\"{}\" y=\"{}\" font-size=\"{}\"", n(x), n(y), n(t.size, 1));
        if (t.anchor != text_anchor::start)
            fmt::format_to(out(), " text-anchor=\"{}\"", anchors[static_cast<std::size_t>(t.anchor)]);
        if (t.colour != "#000" && t.colour != "black") fmt::format_to(out(), " fill=\"{}\"", t.colour);
        if (t.bold) buf_.append(std::string_view(" font-weight=\"bold\""));
        if (t.rotate_deg != 0)
            fmt::format_to(out(), " transform=\"rotate({} {} {})\"", n(t.rotate_deg), n(x), n(y));
        fmt::format_to(out(), ">{}</text>\n", detail::xml_escape(str));
    }

    /// A line from (x0, y0) to (x1, y1) with a filled head of length `head_px` at the end.
    void arrow(double x0, double y0, double x1, double y1, const stroke_style& s = {}, double head_px = 8) {
        const double dx = x1 - x0, dy = y1 - y0, len = std::hypot(dx, dy);
        if (len <= 0) return;
        const double ux = dx / len, uy = dy / len, h = std::min(head_px, 0.6 * len), w = 0.4 * h;
        const double bx = x1 - ux * h, by = y1 - uy * h;  // base of the head; the shaft stops there
        line(x0, y0, bx, by, s);
        const std::array<std::array<double, 2>, 3> head{
            {{x1, y1}, {bx - uy * w, by + ux * w}, {bx + uy * w, by - ux * w}}};
        fmt::format_to(out(), "<polygon points=\"{},{} {},{} {},{}\" fill=\"{}\"", n(head[0][0]), n(head[0][1]),
                       n(head[1][0]), n(head[1][1]), n(head[2][0]), n(head[2][1]), s.colour);
        if (s.opacity < 1) fmt::format_to(out(), " fill-opacity=\"{}\"", n(s.opacity, 3));
        buf_.append(std::string_view("/>\n"));
    }

    /// Opens `<g ...>`; `attributes` is raw SVG, e.g. `fill="#ccc" stroke="none"`.
    void open_group(std::string_view attributes = {}) {
        fmt::format_to(out(), "<g{}{}>\n", attributes.empty() ? "" : " ", attributes);
        ++open_groups_;
    }
    void close_group() {
        if (open_groups_ == 0) return;
        buf_.append(std::string_view("</g>\n"));
        --open_groups_;
    }

    /// Declares a rectangular clip path usable as `clip-path="url(#id)"` on a group.
    void clip_rect(std::string_view id, double x, double y, double w, double h) {
        fmt::format_to(out(), "<defs><clipPath id=\"{}\"><rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\"/></clipPath></defs>\n",
                       id, n(x), n(y), n(w), n(h));
    }

    /// Raw SVG for anything not covered above.
    void raw(std::string_view svg) { buf_.append(svg); }

    /// The complete document; still-open groups are closed.
    [[nodiscard]] std::string str() const {
        std::string s = fmt::to_string(buf_);
        for (int k = 0; k < open_groups_; ++k) s += "</g>\n";
        s += "</svg>\n";
        return s;
    }

    /// Writes the document atomically (see write_file_atomically).
    void save(const std::string& path) const { write_file_atomically(path, str()); }

    /// Short pixel text for numbers, exposed for callers that build path strings.
    [[nodiscard]] static detail::compact_number n(double v, int decimals = 2) { return detail::compact(v, decimals); }

private:
    fmt::appender out() { return fmt::appender(buf_); }

    void put_stroke(const stroke_style& s) {
        if (s.width <= 0 || s.colour.empty() || s.colour == "none") {
            buf_.append(std::string_view(" stroke=\"none\""));
            return;
        }
        fmt::format_to(out(), " stroke=\"{}\" stroke-width=\"{}\"", s.colour, n(s.width));
        if (s.opacity < 1) fmt::format_to(out(), " stroke-opacity=\"{}\"", n(s.opacity, 3));
        if (!s.dash.empty()) fmt::format_to(out(), " stroke-dasharray=\"{}\"", s.dash);
    }

    fmt::memory_buffer buf_;
    double width_, height_;
    int open_groups_ = 0;
};

}  // namespace mhbs::io
