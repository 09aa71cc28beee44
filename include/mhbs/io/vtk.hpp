// VTK XML files for ParaView: PolyData (.vtp) of discs as points and of contacts or bonds as lines
// between disc centres, and a collection (.pvd) that indexes a series of them by a time value.
//
// Why ASCII XML: ParaView and VisIt read it natively, any XML parser can check it, and a frame of
// 24,000 discs is a few MB. Binary appended data would save disk at the price of files nobody can
// read by eye. Numbers are written in fmt's shortest round-trip form, so a reader gets the very
// doubles the simulation had.
//
// Crash safety: every file is built in memory and written to `path.tmp`, then renamed
// (write_file_atomically); the .pvd is rewritten whole after each new frame. A crash leaves the
// previous complete index and complete frames, never a half file.
//
// Plain data in (spans), non-template functions: the cold path stays out of the simulation templates.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <iterator>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <fmt/format.h>

#include "mhbs/core/error.hpp"
#include "mhbs/io/svg_canvas.hpp"  // write_file_atomically, detail::xml_escape

namespace mhbs::io {

/// One named array of a PolyData piece: `components` values per point (or per cell). Stored as
/// Float64, or as Int32 when `integer` (the values must then be whole numbers).
struct vtk_array {
    std::string name{};
    std::span<const double> values{};
    int components = 1;
    bool integer = false;
};

/// A PolyData piece: points in the plane (z = 0), optionally one vertex cell per point (so points
/// render and glyph on their own), line cells between point pairs, arrays on points and on cells.
/// Cells are ordered as VTK orders them: the vertices first, then the lines.
struct vtk_polydata {
    std::span<const double> x{}, y{};
    bool vertices = false;
    std::span<const std::array<std::uint32_t, 2>> lines{};
    std::vector<vtk_array> point_data{}, cell_data{};
};

namespace detail {

inline void check_vtk_array(const vtk_array& a, std::size_t count, const char* where) {
    if (a.name.empty() || a.name.find_first_of("<>&\"'") != std::string::npos)
        throw invalid_parameter("vtk array name", fmt::format("'{}' must be non-empty plain text", a.name));
    if (a.components < 1 || a.components > 9)
        throw invalid_parameter(fmt::format("vtk array '{}' components", a.name), double(a.components), "[1, 9]");
    const std::size_t expected = count * std::size_t(a.components);
    if (a.values.size() != expected)
        throw invalid_parameter(fmt::format("vtk {} array '{}' length", where, a.name), double(a.values.size()),
                                fmt::format("exactly {} ({} x {} components)", expected, count, a.components));
    for (std::size_t k = 0; k < a.values.size(); ++k) {
        const double v = a.values[k];
        // ParaView's ASCII reader stops at "nan"; refuse instead of writing a file it cannot read.
        if (!std::isfinite(v))
            throw invalid_parameter(fmt::format("vtk array '{}' value {}", a.name, k), v, "a finite number");
        if (a.integer && (v != std::floor(v) || std::abs(v) > 2147483647.0))
            throw invalid_parameter(fmt::format("vtk array '{}' value {}", a.name, k), v, "a whole number of Int32");
    }
}

inline void append_vtk_array(std::string& s, const vtk_array& a) {
    auto out = std::back_inserter(s);
    fmt::format_to(out, "        <DataArray type=\"{}\" Name=\"{}\"", a.integer ? "Int32" : "Float64", a.name);
    if (a.components > 1) fmt::format_to(out, " NumberOfComponents=\"{}\"", a.components);
    s += " format=\"ascii\">\n";
    // One tuple per line for vectors, eight scalars per line otherwise: readable, diff-able.
    const std::size_t per_line = a.components > 1 ? std::size_t(a.components) : 8;
    for (std::size_t k = 0; k < a.values.size(); ++k) {
        if (k % per_line == 0) s += "          ";
        if (a.integer) fmt::format_to(out, "{}", static_cast<long long>(a.values[k]));
        else fmt::format_to(out, "{}", a.values[k]);
        s += (k + 1) % per_line == 0 || k + 1 == a.values.size() ? '\n' : ' ';
    }
    s += "        </DataArray>\n";
}

inline void append_vtk_cells(std::string& s, const char* element, std::span<const std::uint32_t> connectivity,
                             std::size_t per_cell) {
    auto out = std::back_inserter(s);
    fmt::format_to(out, "      <{}>\n        <DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n", element);
    for (std::size_t k = 0; k < connectivity.size(); ++k) {
        if (k % 8 == 0) s += "          ";
        fmt::format_to(out, "{}", connectivity[k]);
        s += (k + 1) % 8 == 0 || k + 1 == connectivity.size() ? '\n' : ' ';
    }
    s += "        </DataArray>\n        <DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n";
    const std::size_t cells = per_cell ? connectivity.size() / per_cell : 0;
    for (std::size_t k = 0; k < cells; ++k) {
        if (k % 8 == 0) s += "          ";
        fmt::format_to(out, "{}", (k + 1) * per_cell);
        s += (k + 1) % 8 == 0 || k + 1 == cells ? '\n' : ' ';
    }
    fmt::format_to(out, "        </DataArray>\n      </{}>\n", element);
}

}  // namespace detail

/// The .vtp document of `d`. Throws invalid_parameter naming the array or line when a length, an
/// index or a value is wrong.
[[nodiscard]] inline std::string vtk_polydata_xml(const vtk_polydata& d) {
    if (d.x.size() != d.y.size())
        throw invalid_parameter("vtk points y length", double(d.y.size()), fmt::format("exactly {} (as x)", d.x.size()));
    const std::size_t n = d.x.size();
    for (std::size_t k = 0; k < n; ++k)
        if (!std::isfinite(d.x[k]) || !std::isfinite(d.y[k]))
            throw invalid_parameter(fmt::format("vtk point {}", k), std::isfinite(d.x[k]) ? d.y[k] : d.x[k], "a finite number");
    for (std::size_t k = 0; k < d.lines.size(); ++k)
        for (std::uint32_t end : d.lines[k])
            if (end >= n)
                throw invalid_parameter(fmt::format("vtk line {} point index", k), double(end),
                                        fmt::format("[0, {}]", n == 0 ? 0 : n - 1));
    const std::size_t verts = d.vertices ? n : 0, cells = verts + d.lines.size();
    for (const auto& a : d.point_data) detail::check_vtk_array(a, n, "point");
    for (const auto& a : d.cell_data) detail::check_vtk_array(a, cells, "cell");

    std::string s;
    s.reserve(64 * (n + d.lines.size()) + 1024);
    auto out = std::back_inserter(s);
    s += "<?xml version=\"1.0\"?>\n"
         "<VTKFile type=\"PolyData\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
         "  <PolyData>\n";
    fmt::format_to(out,
                   "    <Piece NumberOfPoints=\"{}\" NumberOfVerts=\"{}\" NumberOfLines=\"{}\" NumberOfStrips=\"0\" "
                   "NumberOfPolys=\"0\">\n",
                   n, verts, d.lines.size());
    auto data_block = [&](const char* element, const std::vector<vtk_array>& arrays) {
        if (arrays.empty()) return;
        // The first scalar and the first 3-vector are ParaView's default colouring and glyph arrays.
        std::string scalars, vectors;
        for (const auto& a : arrays) {
            if (scalars.empty() && a.components == 1) scalars = a.name;
            if (vectors.empty() && a.components == 3) vectors = a.name;
        }
        fmt::format_to(out, "      <{}", element);
        if (!scalars.empty()) fmt::format_to(out, " Scalars=\"{}\"", scalars);
        if (!vectors.empty()) fmt::format_to(out, " Vectors=\"{}\"", vectors);
        s += ">\n";
        for (const auto& a : arrays) detail::append_vtk_array(s, a);
        fmt::format_to(out, "      </{}>\n", element);
    };
    data_block("PointData", d.point_data);
    data_block("CellData", d.cell_data);
    s += "      <Points>\n        <DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n";
    for (std::size_t k = 0; k < n; ++k) fmt::format_to(out, "          {} {} 0\n", d.x[k], d.y[k]);
    s += "        </DataArray>\n      </Points>\n";
    if (verts) {
        std::vector<std::uint32_t> ids(n);
        for (std::size_t k = 0; k < n; ++k) ids[k] = std::uint32_t(k);
        detail::append_vtk_cells(s, "Verts", ids, 1);
    }
    if (!d.lines.empty()) {
        std::vector<std::uint32_t> ends;
        ends.reserve(2 * d.lines.size());
        for (const auto& l : d.lines) ends.insert(ends.end(), {l[0], l[1]});
        detail::append_vtk_cells(s, "Lines", ends, 2);
    }
    s += "    </Piece>\n  </PolyData>\n</VTKFile>\n";
    return s;
}

inline void write_vtk_polydata(const std::string& path, const vtk_polydata& d) {
    write_file_atomically(path, vtk_polydata_xml(d));
}

/// Discs as points with radius, velocity (vector, z = 0), spin, accumulated rotation and a colour id
/// (e.g. the mosaic block; empty: not written). Empty velocity/spin/rotation spans are left out.
struct vtk_discs {
    std::span<const double> x{}, y{}, r{}, vx{}, vy{}, w{}, rotation{};
    std::span<const std::uint32_t> colour{};
};

/// The .vtp document of discs `d` (see vtk_discs).
[[nodiscard]] inline std::string vtk_discs_xml(const vtk_discs& d) {
    vtk_polydata p;
    p.x = d.x;
    p.y = d.y;
    p.vertices = true;
    p.point_data.push_back({"radius", d.r});
    std::vector<double> velocity, colour;
    if (!d.vx.empty() || !d.vy.empty()) {
        if (d.vx.size() != d.x.size() || d.vy.size() != d.x.size())
            throw invalid_parameter("vtk disc velocity length", double(std::min(d.vx.size(), d.vy.size())),
                                    fmt::format("exactly {} (one per disc)", d.x.size()));
        velocity.resize(3 * d.x.size());
        for (std::size_t k = 0; k < d.x.size(); ++k) {
            velocity[3 * k] = d.vx[k];
            velocity[3 * k + 1] = d.vy[k];
            velocity[3 * k + 2] = 0.0;
        }
        p.point_data.push_back({"velocity", velocity, 3});
    }
    if (!d.w.empty()) p.point_data.push_back({"spin", d.w});
    if (!d.rotation.empty()) p.point_data.push_back({"rotation", d.rotation});
    if (!d.colour.empty()) {
        colour.assign(d.colour.begin(), d.colour.end());
        p.point_data.push_back({"colour", colour, 1, true});
    }
    return vtk_polydata_xml(p);
}

inline void write_vtk_discs(const std::string& path, const vtk_discs& d) { write_file_atomically(path, vtk_discs_xml(d)); }

/// Lines between disc centres (the points are all disc centres, so point ids are disc ids) with
/// per-line data, e.g. contacts with fn and fs, or bonds with their state and failure mode.
[[nodiscard]] inline std::string vtk_links_xml(std::span<const double> x, std::span<const double> y,
                                               std::span<const std::array<std::uint32_t, 2>> pairs,
                                               std::vector<vtk_array> line_data) {
    vtk_polydata p;
    p.x = x;
    p.y = y;
    p.lines = pairs;
    p.cell_data = std::move(line_data);
    return vtk_polydata_xml(p);
}

inline void write_vtk_links(const std::string& path, std::span<const double> x, std::span<const double> y,
                            std::span<const std::array<std::uint32_t, 2>> pairs, std::vector<vtk_array> line_data) {
    write_file_atomically(path, vtk_links_xml(x, y, pairs, std::move(line_data)));
}

/// A .pvd collection: data files indexed by a time value (ParaView's time slider). Every change
/// rewrites the whole file atomically. File names are relative to the .pvd's folder.
class vtk_collection {
public:
    struct entry {
        double timestep = 0;
        std::string file{};
        template <class Ar>
        void serialize(Ar& ar) {
            ar(timestep)(file);
        }
    };

    vtk_collection() = default;
    explicit vtk_collection(std::string path) : path_(std::move(path)) {}

    [[nodiscard]] const std::string& path() const noexcept { return path_; }
    [[nodiscard]] const std::vector<entry>& entries() const noexcept { return entries_; }

    /// The listed entries (the path is the owner's), for checkpoints.
    template <class Ar>
    void serialize(Ar& ar) {
        ar(entries_);
    }

    /// Adds (or, for a file already listed, moves) `file` at `timestep` and rewrites the .pvd.
    void add(double timestep, const std::string& file) {
        if (!std::isfinite(timestep)) throw invalid_parameter(fmt::format("pvd timestep of '{}'", file), timestep, "a finite number");
        std::erase_if(entries_, [&](const entry& e) { return e.file == file; });
        entries_.push_back({timestep, file});
        std::stable_sort(entries_.begin(), entries_.end(),
                         [](const entry& a, const entry& b) { return a.timestep < b.timestep; });
        if (!path_.empty()) write_file_atomically(path_, xml());
    }

    [[nodiscard]] std::string xml() const {
        std::string s = "<?xml version=\"1.0\"?>\n"
                        "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
                        "  <Collection>\n";
        for (const auto& e : entries_)
            fmt::format_to(std::back_inserter(s), "    <DataSet timestep=\"{}\" group=\"\" part=\"0\" file=\"{}\"/>\n",
                           e.timestep, detail::xml_escape(e.file));
        s += "  </Collection>\n</VTKFile>\n";
        return s;
    }

private:
    std::string path_;
    std::vector<entry> entries_;
};

}  // namespace mhbs::io
