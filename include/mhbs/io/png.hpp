// SVG -> PNG through the `rsvg-convert` program (Debian package librsvg2-bin).
//
// Why an external program: rasterising SVG (text, anti-aliasing) is a library's worth of work, and
// PNGs are a convenience next to the SVG, not the record. So a missing converter is not an error:
// the functions return false, the SVG stays, and nothing throws.
#pragma once

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <system_error>

#include <fmt/format.h>

namespace mhbs::io {

namespace detail {

/// `s` as one single-quoted shell word ('it'\''s').
[[nodiscard]] inline std::string shell_quote(const std::string& s) {
    std::string q = "'";
    for (char ch : s) {
        if (ch == '\'') q += "'\\''";
        else q += ch;
    }
    q += '\'';
    return q;
}

}  // namespace detail

/// True when `rsvg-convert` is on PATH. Looked up once per process.
[[nodiscard]] inline bool png_converter_available() {
    static const bool available = std::system("command -v rsvg-convert >/dev/null 2>&1") == 0;
    return available;
}

/// Converts `svg` to `png` (width `width_px`, 0 = the SVG's own size). Returns false, leaving the
/// SVG in place, when the converter is missing or fails. The PNG is written to `png.tmp` first
/// and renamed, so an interrupted conversion never leaves a truncated PNG.
inline bool svg_to_png(const std::string& svg, const std::string& png, int width_px = 0) {
    if (!png_converter_available()) return false;
    const std::string tmp = png + ".tmp";
    const std::string width = width_px > 0 ? fmt::format("-w {} ", width_px) : std::string();
    const std::string cmd = fmt::format("rsvg-convert {}-b white -o {} {} 2>/dev/null", width,
                                        detail::shell_quote(tmp), detail::shell_quote(svg));
    if (std::system(cmd.c_str()) != 0) {
        std::remove(tmp.c_str());
        return false;
    }
    std::error_code ec;
    std::filesystem::rename(tmp, png, ec);
    if (ec) std::remove(tmp.c_str());
    return !ec;
}

}  // namespace mhbs::io
