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

#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

#include <fmt/format.h>
#include <fmt/os.h>

#include "mhbs/core/error.hpp"
#include "mhbs/core/packing.hpp"

namespace mhbs::io {

inline void write_packing(const std::string& path, const packing& p) {
    auto out = fmt::output_file(path);
    out.print("# mhbs packing 1\nbox {:.17g} {:.17g} {:.17g} {:.17g}\ndiscs {}\n", p.box_x0, p.box_y0, p.box_x1,
              p.box_y1, p.size());
    for (std::size_t k = 0; k < p.size(); ++k) out.print("{:.17g} {:.17g} {:.17g}\n", p.x[k], p.y[k], p.r[k]);
}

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
        } else if (line.rfind("discs", 0) == 0) {
            std::string word;
            fields >> word >> expected;
            have_count = bool(fields);
        } else {
            double x, y, r;
            if (!(fields >> x >> y >> r))
                throw invalid_parameter("packing file", fmt::format("{}:{}: expected 'x y r', got '{}'", path, line_no, line));
            p.add(x, y, r);
        }
        if (!fields)
            throw invalid_parameter("packing file", fmt::format("{}:{}: bad header line '{}'", path, line_no, line));
    }
    if (!have_box || !have_count)
        throw invalid_parameter("packing file", fmt::format("'{}' lacks the 'box' or 'discs' header line", path));
    if (p.size() != expected)
        throw invalid_parameter("packing file", fmt::format("'{}' declares {} discs but holds {}", path, expected, p.size()));
    return p;
}

}  // namespace mhbs::io
