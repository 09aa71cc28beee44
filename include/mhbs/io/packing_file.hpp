// Plain-text packing files, one disc per line, so scenes can be exchanged with other codes:
//
//   # mhbs packing 1
//   box x0 y0 x1 y1
//   discs N
//   x y r
//   ...
//
// Numbers are written with 17 significant digits so a round trip is exact.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <fmt/os.h>

#include "mhbs/core/cell_search.hpp"
#include "mhbs/core/error.hpp"
#include "mhbs/core/packing.hpp"

namespace mhbs::io {

inline void write_packing(const std::string& path, const packing& p) {
    auto out = fmt::output_file(path);
    out.print("# mhbs packing 1\nbox {:.17g} {:.17g} {:.17g} {:.17g}\ndiscs {}\n", p.box_x0, p.box_y0, p.box_x1,
              p.box_y1, p.size());
    for (std::size_t k = 0; k < p.size(); ++k) out.print("{:.17g} {:.17g} {:.17g}\n", p.x[k], p.y[k], p.r[k]);
}

/// The most discs a packing file may hold (the simulation's indices are 32-bit; 1e7 discs is far
/// beyond any run this library is meant for, and keeps a hostile file from exhausting memory).
inline constexpr long long max_discs = 10'000'000;

inline packing read_packing(const std::string& path) {
    std::ifstream in(path);
    if (!in) throw invalid_parameter("packing file", fmt::format("cannot open '{}'", path));
    packing p;
    std::string line;
    std::size_t expected = 0, line_no = 0;
    bool have_box = false, have_count = false;
    while (std::getline(in, line)) {
        ++line_no;
        if (line.empty() || line[0] == '#') continue;
        std::istringstream fields(line);
        if (line.rfind("box", 0) == 0) {
            std::string word;
            fields >> word >> p.box_x0 >> p.box_y0 >> p.box_x1 >> p.box_y1;
            have_box = bool(fields);
            if (have_box && !(std::isfinite(p.box_x0) && std::isfinite(p.box_y0) && std::isfinite(p.box_x1) &&
                              std::isfinite(p.box_y1) && p.box_x1 > p.box_x0 && p.box_y1 > p.box_y0))
                throw invalid_parameter("packing file", fmt::format("{}:{}: the box '{}' is not x0 y0 x1 y1 with x1 > x0 and "
                                                                    "y1 > y0, all finite", path, line_no, line));
        } else if (line.rfind("discs", 0) == 0) {
            std::string word;
            long long count = -1;
            fields >> word >> count;
            have_count = bool(fields);
            if (have_count && (count < 0 || count > max_discs))
                throw invalid_parameter("packing file", fmt::format("{}:{}: the disc count {} is outside [0, {}]", path, line_no,
                                                                    count, max_discs));
            expected = std::size_t(std::max(0LL, count));
        } else {
            double x, y, r;
            if (!(fields >> x >> y >> r))
                throw invalid_parameter("packing file", fmt::format("{}:{}: expected 'x y r', got '{}'", path, line_no, line));
            if (!(std::isfinite(x) && std::isfinite(y) && r > 0 && std::isfinite(r)))
                throw invalid_parameter("packing file", fmt::format("{}:{}: a disc needs finite x, y and a radius > 0, got '{}'",
                                                                    path, line_no, line));
            if (have_box && !(x >= p.box_x0 && x <= p.box_x1 && y >= p.box_y0 && y <= p.box_y1))
                throw invalid_parameter("packing file", fmt::format("{}:{}: the disc centre ({}, {}) lies outside the box",
                                                                    path, line_no, x, y));
            if (p.size() >= max_discs)
                throw invalid_parameter("packing file", fmt::format("'{}' holds more than {} discs", path, max_discs));
            p.add(x, y, r);
        }
        if (!fields)
            throw invalid_parameter("packing file", fmt::format("{}:{}: bad header line '{}'", path, line_no, line));
    }
    if (!have_box || !have_count)
        throw invalid_parameter("packing file", fmt::format("'{}' lacks the 'box' or 'discs' header line", path));
    if (p.size() != expected)
        throw invalid_parameter("packing file", fmt::format("'{}' declares {} discs but holds {}", path, expected, p.size()));
    // Discs that overlap by more than the smaller radius cannot start a simulation (the same rule as
    // simulation's constructor), so the file is refused here, before a run writes anything.
    if (p.size() > 1) {
        double r_max = 0;
        for (double r : p.r) r_max = std::max(r_max, r);
        double x0 = p.x[0], x1 = p.x[0], y0 = p.y[0], y1 = p.y[0];
        for (std::size_t k = 0; k < p.size(); ++k) {
            x0 = std::min(x0, p.x[k]), x1 = std::max(x1, p.x[k]);
            y0 = std::min(y0, p.y[k]), y1 = std::max(y1, p.y[k]);
        }
        auto too_deep = [&](std::size_t a, std::size_t b) {
            const double d = std::hypot(p.x[b] - p.x[a], p.y[b] - p.y[a]);
            return p.r[a] + p.r[b] - d > std::min(p.r[a], p.r[b]);
        };
        std::vector<particle_pair> pairs;
        cell_pairs<false, false>(p.x.data(), p.y.data(), p.size(), cell_grid{x0, y0, x1, y1, 2 * r_max}, too_deep, pairs);
        if (!pairs.empty())
            throw invalid_parameter("packing file", fmt::format("'{}': discs {} and {} overlap by more than the smaller "
                                                                "radius ({} pairs do)", path, pairs[0].i, pairs[0].j,
                                                                pairs.size()));
    }
    return p;
}

}  // namespace mhbs::io
