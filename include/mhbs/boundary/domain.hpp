// The rectangle a neighbour search covers.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>

#include <fmt/format.h>

#include "mhbs/core/error.hpp"
#include "mhbs/core/particle_store.hpp"

namespace mhbs::boundary {

struct domain {
    double x0, y0, x1, y1;
};

/// A specimen box must be finite with x1 > x0 and y1 > y0 (a damaged file or state may carry NaN).
inline void check_box(const char* what, double x0, double y0, double x1, double y1) {
    if (!(std::isfinite(x0) && std::isfinite(y0) && std::isfinite(x1) && std::isfinite(y1) && x1 > x0 && y1 > y0))
        throw invalid_parameter(what, fmt::format("box ({}, {}) - ({}, {}) is not finite with x1 > x0 and y1 > y0", x0,
                                                  y0, x1, y1));
}

template <class S>
domain bounding_domain(const particle_store<S>& p) noexcept {
    domain d{std::numeric_limits<double>::max(), std::numeric_limits<double>::max(),
             std::numeric_limits<double>::lowest(), std::numeric_limits<double>::lowest()};
    for (std::size_t k = 0; k < p.size(); ++k) {
        d.x0 = std::min(d.x0, double(p.x[k]));
        d.y0 = std::min(d.y0, double(p.y[k]));
        d.x1 = std::max(d.x1, double(p.x[k]));
        d.y1 = std::max(d.y1, double(p.y[k]));
    }
    if (p.size() == 0) d = {0, 0, 1, 1};
    return d;
}

}  // namespace mhbs::boundary
