// Reading a finished biaxial result folder (protocol/biaxial_output.hpp writes it): the disc files
// particles_<S>.csv (x, y, r, rotation), broken_bonds_<S>.csv (midpoint x, y, mode),
// contacts_<S>.csv (centres of the pair, normal force), and a few numbers of summary.json.
//
// Why a reader of our own files only: the analysis programs (localization, envelope) run after the
// simulation, on its folder, and need no simulation types. The JSON lookup is deliberately tiny: it
// finds `"key":` (a dotted path descends into nested objects, "inputs.confining") in text that
// io/json_object.hpp wrote, and reads the number after it. It is not a JSON parser.
//
// Cold path: plain non-template functions; errors are mhbs::invalid_parameter naming the file.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstddef>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <optional>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include <fmt/format.h>

#include "mhbs/core/error.hpp"
#include "mhbs/measure/residual_strength.hpp"

namespace mhbs::measure {

/// The discs of one named state.
struct disc_state {
    char state = 'O';
    std::vector<double> x, y, r, rotation;
    [[nodiscard]] std::size_t size() const noexcept { return x.size(); }
};

/// A broken bond: midpoint at the snapshot time and failure mode 1-4.
struct broken_bond {
    double x = 0, y = 0;
    int mode = 0;
};

/// A force-carrying contact as saved: the centres of its discs, force on i = -fn n + fs t, n from i
/// to j, t = (-n_y, n_x), and the discs' indices (rows of particles_<S>.csv). Files written before
/// the shear force was saved have no fs column (fs = 0); before the indices were saved, none
/// (has_index false: readers match the discs by their centres).
struct saved_contact_force {
    double xi = 0, yi = 0, xj = 0, yj = 0, fn = 0, fs = 0;
    std::uint32_t i = 0, j = 0;
    bool has_index = false;
};

namespace detail {

[[nodiscard]] inline std::string read_text(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw invalid_parameter("result file", fmt::format("cannot read '{}'", path));
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

[[nodiscard]] inline std::string joined(const std::vector<std::string>& columns) {
    std::string s;
    for (std::size_t k = 0; k < columns.size(); ++k) s += (k ? "," : "") + columns[k];
    return s;
}

/// Whether the header line of `path` starts with `columns` (more columns may follow, as
/// read_numeric_csv allows).
[[nodiscard]] inline bool has_header(const std::string& path, const std::vector<std::string>& columns) {
    std::ifstream in(path);
    std::string line;
    if (!in || !std::getline(in, line)) return false;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const std::string expected = joined(columns);
    return line == expected || line.rfind(expected + ",", 0) == 0;
}

/// Rows of numbers of a CSV file with a header line of `columns` names (checked). Empty lines
/// are skipped; a short or malformed row is an error naming the file and line.
[[nodiscard]] inline std::vector<std::vector<double>> read_numeric_csv(const std::string& path,
                                                                      const std::vector<std::string>& columns) {
    std::ifstream in(path);
    if (!in) throw invalid_parameter("result file", fmt::format("cannot read '{}'", path));
    std::string line;
    if (!std::getline(in, line)) throw invalid_parameter("result file", fmt::format("'{}' is empty", path));
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const std::string expected = joined(columns);
    if (line.rfind(expected, 0) != 0)
        throw invalid_parameter("result file", fmt::format("'{}' has header '{}', expected '{}'", path, line, expected));
    std::vector<std::vector<double>> rows;
    std::size_t number = 1;
    while (std::getline(in, line)) {
        ++number;
        if (!line.empty() && line.back() == '\r') line.pop_back();
        if (line.empty()) continue;
        std::vector<double> row;
        const char* p = line.c_str();
        for (std::size_t k = 0; k < columns.size(); ++k) {
            char* end = nullptr;
            const double v = std::strtod(p, &end);
            if (end == p) throw invalid_parameter("result file", fmt::format("'{}' line {}: bad number", path, number));
            // mhbs writes only finite numbers: inf or nan means the file was damaged or hand-edited.
            if (!std::isfinite(v))
                throw invalid_parameter("result file", fmt::format("'{}' line {}: column '{}' is {}, not a finite number",
                                                                   path, number, columns[k], v));
            row.push_back(v);
            p = end;
            if (k + 1 < columns.size()) {
                if (*p != ',') throw invalid_parameter("result file", fmt::format("'{}' line {}: too few columns", path, number));
                ++p;
            }
        }
        rows.push_back(std::move(row));
    }
    return rows;
}

}  // namespace detail

[[nodiscard]] inline std::string state_file(const std::string& dir, const char* stem, char state) {
    return fmt::format("{}/{}_{}.csv", dir, stem, state);
}

[[nodiscard]] inline bool has_state(const std::string& dir, char state) {
    return std::filesystem::exists(state_file(dir, "particles", state));
}

[[nodiscard]] inline disc_state read_disc_state(const std::string& dir, char state) {
    disc_state d;
    d.state = state;
    for (const auto& row : detail::read_numeric_csv(state_file(dir, "particles", state), {"x", "y", "r", "rotation"})) {
        if (!(row[2] > 0))
            throw invalid_parameter("result file", fmt::format("'{}' disc {}: radius {} is not > 0",
                                                               state_file(dir, "particles", state), d.x.size(), row[2]));
        d.x.push_back(row[0]);
        d.y.push_back(row[1]);
        d.r.push_back(row[2]);
        d.rotation.push_back(row[3]);
    }
    return d;
}

/// Broken bonds of a state (all failures since bonding, in the order they happened); empty when
/// the file is missing (`available` tells which).
[[nodiscard]] inline std::vector<broken_bond> read_broken_bonds(const std::string& dir, char state,
                                                                bool* available = nullptr) {
    const std::string path = state_file(dir, "broken_bonds", state);
    const bool ok = std::filesystem::exists(path);
    if (available) *available = ok;
    std::vector<broken_bond> out;
    if (!ok) return out;
    for (const auto& row : detail::read_numeric_csv(path, {"x", "y", "mode"})) {
        if (!(row[2] == 1 || row[2] == 2 || row[2] == 3 || row[2] == 4))
            throw invalid_parameter("result file", fmt::format("'{}' bond {}: failure mode {} is not 1, 2, 3 or 4", path,
                                                               out.size(), row[2]));
        out.push_back({row[0], row[1], int(row[2])});
    }
    return out;
}

/// Whether a state's contacts file has the shear force column (files written before it was saved
/// have the normal force only); false when the file is missing.
[[nodiscard]] inline bool contact_forces_have_shear(const std::string& dir, char state) {
    return detail::has_header(state_file(dir, "contacts", state), {"x_i", "y_i", "x_j", "y_j", "fn", "fs"});
}

/// Force-carrying contacts at a state; empty when the file is missing. `with_shear` tells whether
/// the file has the shear force column (older result folders have the normal force only).
[[nodiscard]] inline std::vector<saved_contact_force> read_contact_forces(const std::string& dir, char state,
                                                                    bool* available = nullptr,
                                                                    bool* with_shear = nullptr) {
    const std::string path = state_file(dir, "contacts", state);
    const bool ok = std::filesystem::exists(path);
    if (available) *available = ok;
    if (with_shear) *with_shear = false;
    std::vector<saved_contact_force> out;
    if (!ok) return out;
    const bool shear = contact_forces_have_shear(dir, state);
    if (with_shear) *with_shear = shear;
    const bool indexed = detail::has_header(path, {"x_i", "y_i", "x_j", "y_j", "fn", "fs", "i", "j"});
    std::vector<std::string> columns{"x_i", "y_i", "x_j", "y_j", "fn"};
    if (shear) columns.push_back("fs");
    if (indexed) columns.insert(columns.end(), {"i", "j"});
    std::size_t line = 1;
    for (const auto& row : detail::read_numeric_csv(path, columns)) {
        ++line;
        saved_contact_force c{row[0], row[1], row[2], row[3], row[4], shear ? row[5] : 0.0};
        if (indexed) {
            for (const double v : {row[6], row[7]})
                if (!(v >= 0 && v < 4294967296.0 && v == std::floor(v)))
                    throw invalid_parameter(fmt::format("'{}' row {} disc index", path, line), v,
                                            "a whole number >= 0 (a row of particles_<S>.csv)");
            c.i = std::uint32_t(row[6]);
            c.j = std::uint32_t(row[7]);
            c.has_index = true;
        }
        out.push_back(c);
    }
    return out;
}

/// Position of the value of `path` ("a" or "a.b.c") in JSON text: just after the ':' of the last
/// key. npos when absent. Each key is looked up after the previous one, inside its object.
[[nodiscard]] inline std::size_t json_value_position(std::string_view text, std::string_view path) {
    std::size_t from = 0, end = text.size();
    while (true) {
        const std::size_t dot = path.find('.');
        const std::string key = fmt::format("\"{}\"", path.substr(0, dot));
        std::size_t at = from;
        std::size_t found = std::string_view::npos;
        // The key must be followed (after blanks) by ':' and be at depth 0 of [from, end).
        int depth = 0;
        bool in_string = false;
        for (std::size_t k = from; k < end; ++k) {
            const char c = text[k];
            if (in_string) {
                if (c == '\\') ++k;
                else if (c == '"') in_string = false;
                continue;
            }
            if (c == '{' || c == '[') ++depth;
            else if (c == '}' || c == ']') --depth;
            else if (c == '"') {
                if (depth == 1 && text.compare(k, key.size(), key) == 0) {
                    at = k + key.size();
                    while (at < end && (text[at] == ' ' || text[at] == '\t' || text[at] == '\n' || text[at] == '\r')) ++at;
                    if (at < end && text[at] == ':') {
                        found = at + 1;
                        break;
                    }
                }
                in_string = true;
            }
        }
        if (found == std::string_view::npos) return found;
        if (dot == std::string_view::npos) return found;
        // Descend: the value must be an object; search inside it.
        std::size_t k = found;
        while (k < end && text[k] != '{' && (text[k] == ' ' || text[k] == '\n' || text[k] == '\t' || text[k] == '\r')) ++k;
        if (k >= end || text[k] != '{') return std::string_view::npos;
        int d = 0;
        bool s = false;
        std::size_t close = end;
        for (std::size_t q = k; q < end; ++q) {
            const char c = text[q];
            if (s) {
                if (c == '\\') ++q;
                else if (c == '"') s = false;
                continue;
            }
            if (c == '"') s = true;
            else if (c == '{' || c == '[') ++d;
            else if (c == '}' || c == ']') {
                if (--d == 0) {
                    close = q + 1;
                    break;
                }
            }
        }
        from = k;
        end = close;
        path = path.substr(dot + 1);
    }
}

/// The number at `path` in JSON text; NaN for `null`; nullopt when the key is absent or the value
/// is not a number.
[[nodiscard]] inline std::optional<double> json_number(std::string_view text, std::string_view path) {
    const std::size_t at = json_value_position(text, path);
    if (at == std::string_view::npos) return std::nullopt;
    std::size_t k = at;
    while (k < text.size() && (text[k] == ' ' || text[k] == '\t' || text[k] == '\n' || text[k] == '\r')) ++k;
    if (text.compare(k, 4, "null") == 0) return std::numeric_limits<double>::quiet_NaN();
    const std::string tail(text.substr(k, std::min<std::size_t>(64, text.size() - k)));
    char* end = nullptr;
    const double v = std::strtod(tail.c_str(), &end);
    if (end == tail.c_str()) return std::nullopt;
    return v;
}

/// The string at `path` in JSON text (escapes \" and \\ undone); nullopt when absent or not a string.
[[nodiscard]] inline std::optional<std::string> json_string(std::string_view text, std::string_view path) {
    const std::size_t at = json_value_position(text, path);
    if (at == std::string_view::npos) return std::nullopt;
    std::size_t k = at;
    while (k < text.size() && (text[k] == ' ' || text[k] == '\t' || text[k] == '\n' || text[k] == '\r')) ++k;
    if (k >= text.size() || text[k] != '"') return std::nullopt;
    std::string s;
    for (++k; k < text.size() && text[k] != '"'; ++k) {
        if (text[k] == '\\' && k + 1 < text.size()) ++k;
        s += text[k];
    }
    return s;
}

/// The array of numbers at `path` ([] when absent).
[[nodiscard]] inline std::vector<double> json_numbers(std::string_view text, std::string_view path) {
    std::vector<double> out;
    const std::size_t at = json_value_position(text, path);
    if (at == std::string_view::npos) return out;
    const std::size_t open = text.find('[', at), close = text.find(']', at);
    if (open == std::string_view::npos || close == std::string_view::npos || close < open) return out;
    const std::string body(text.substr(open + 1, close - open - 1));
    const char* p = body.c_str();
    while (*p) {
        char* end = nullptr;
        const double v = std::strtod(p, &end);
        if (end == p) {
            ++p;
            continue;
        }
        out.push_back(v);
        p = end;
    }
    return out;
}

/// What the analysis programs read from summary.json.
struct biaxial_summary {
    double peak_q = 0, residual_q = 0, confining = 0, eps_a_at_peak = 0;
    double temperature = 0, water_pressure = 0;
    std::string states{};              // the named states in the order they were reached
    std::vector<double> states_eps_a{}; // axial strain of each
};

/// Parses the summary text; throws invalid_parameter naming `source` when peak_q, residual_q or
/// inputs.confining is missing.
[[nodiscard]] inline biaxial_summary parse_biaxial_summary(std::string_view text, const std::string& source = "summary.json") {
    auto need = [&](std::string_view key) {
        const auto v = json_number(text, key);
        if (!v) throw invalid_parameter("summary", fmt::format("'{}' has no number '{}'", source, key));
        if (!std::isfinite(*v)) throw invalid_parameter("summary", fmt::format("'{}': '{}' is {}, not a finite number", source, key, *v));
        return *v;
    };
    biaxial_summary s;
    s.peak_q = need("peak_q");
    s.residual_q = need("residual_q");
    s.confining = need("inputs.confining");
    s.eps_a_at_peak = json_number(text, "eps_a_at_peak").value_or(std::numeric_limits<double>::quiet_NaN());
    s.temperature = json_number(text, "inputs.temperature").value_or(std::numeric_limits<double>::quiet_NaN());
    s.water_pressure = json_number(text, "inputs.water_pressure").value_or(std::numeric_limits<double>::quiet_NaN());
    s.states = json_string(text, "states").value_or("");
    s.states_eps_a = json_numbers(text, "states_eps_a");
    return s;
}

/// A history row as the residual needs it.
struct strain_and_q {
    double eps_a = 0, q = 0;
};

/// The summary of a folder. A summary older than spec section 9's decided residual (it has no
/// residual_q_std: its residual_q is the mean over the last 2 % of strain) gets the residual
/// recomputed from the folder's history.csv, so old kept runs are read under today's definition.
[[nodiscard]] inline biaxial_summary read_biaxial_summary(const std::string& dir) {
    const std::string path = dir + "/summary.json";
    const std::string text = detail::read_text(path);
    biaxial_summary s = parse_biaxial_summary(text, path);
    const std::string history = dir + "/history.csv";
    if (!json_number(text, "residual_q_std") && std::filesystem::exists(history)) {
        std::vector<strain_and_q> rows;
        for (const auto& row : detail::read_numeric_csv(history, {"step", "time", "eps_a", "sigma_1", "sigma_3", "q"}))
            rows.push_back({row[2], row[5]});
        const double mean = residual_of(rows).mean;
        if (std::isfinite(mean)) s.residual_q = mean;
    }
    return s;
}

}  // namespace mhbs::measure
